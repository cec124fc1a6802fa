"""examples/notebook.ipynb: a valid notebook whose code runs, cell after cell, and draws its figures."""

import os
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402

from support import EXAMPLES_DIR  # noqa: E402


class Notebook(unittest.TestCase):
    def test_its_code_runs_and_draws(self):
        notebook = nbformat.read(os.path.join(EXAMPLES_DIR, "notebook.ipynb"), as_version=4)
        nbformat.validate(notebook)
        code = [cell.source for cell in notebook.cells if cell.cell_type == "code"]
        self.assertGreaterEqual(len(code), 3)
        figures = []
        shown = plt.show
        plt.show = lambda *args, **kwargs: figures.append(plt.gcf())
        try:
            namespace = {"__name__": "__main__"}
            for source in code:
                exec(compile(source, "notebook.ipynb", "exec"), namespace)
        finally:
            plt.show = shown
        self.assertEqual(len(figures), 2)
        for figure in figures:
            lines = [line for axes in figure.axes for line in axes.get_lines()]
            self.assertTrue(any(len(line.get_xdata()) > 10 for line in lines))
        # The sweep's burnout velocity grows with the first stage's propellant.
        burnout = namespace["burnout"]
        self.assertEqual(burnout, sorted(burnout))
        self.assertAlmostEqual(namespace["report"]["burnout_velocity"], 5373.3433825, places=6)


if __name__ == "__main__":
    unittest.main()
