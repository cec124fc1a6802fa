"""The Python module: the book's numbers, the curves, the sweep against single solves, the errors."""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import ascent
from support import EXAMPLES_DIR, report, run


class Examples(unittest.TestCase):
    def test_lists_the_three_examples_of_the_book(self):
        ids = [i for i, _ in ascent.examples()]
        self.assertEqual(ids, ["4.1", "4.2", "4.3"])
        for i, title in ascent.examples():
            self.assertTrue(title.startswith("Example " + i), title)

    def test_the_writers_files_follow_the_schema(self):
        # ascent.example() is the scenario file the program writes (ScenarioFile::serialize).
        import jsonschema
        from support import SCHEMA_DIR

        with open(os.path.join(SCHEMA_DIR, "scenario.schema.json"), encoding="utf-8") as f:
            schema = json.load(f)
        for i, _ in ascent.examples():
            with self.subTest(example=i):
                jsonschema.Draft202012Validator(schema).validate(ascent.example(i))

    def test_unknown_example_is_a_value_error(self):
        with self.assertRaises(ValueError):
            ascent.example("4.9")

    def test_the_books_printed_values(self):
        # reference.md: Example 4.1 t_f 78 s, V_f 1052.035 m/s, h_f 23795.2 m, h_max 80225 m (4.109);
        # Example 4.2 V_f2 5373.34 m/s, h_f2 130786.85 m; Example 4.3 two stages 6412.67 m/s, one 4597.43.
        r = ascent.solve(ascent.example("4.1"))
        self.assertAlmostEqual(r["burnout_time"], 78.0, places=9)
        self.assertAlmostEqual(r["burnout_velocity"], 1052.0345792, places=6)
        self.assertAlmostEqual(r["burnout_altitude"], 23795.19856, places=4)
        self.assertAlmostEqual(r["apogee_altitude"], 80225.10866, places=4)
        r = ascent.solve(ascent.example("4.2"))
        self.assertAlmostEqual(r["burnout_velocity"], 5373.3433825, places=6)
        self.assertAlmostEqual(r["burnout_altitude"], 130786.84823, places=4)
        r = ascent.solve(ascent.example("4.3"))
        self.assertAlmostEqual(r["ideal_velocity"], 6412.6651, places=3)
        self.assertAlmostEqual(r["single_stage_equivalent"]["ideal_velocity"], 4597.4306, places=3)

    def test_the_same_report_as_the_command_line(self):
        for path in (os.path.join(EXAMPLES_DIR, "example-4.2.ascent.json"),
                     os.path.join(EXAMPLES_DIR, "gravity-turn.ascent.json")):
            with self.subTest(path=path):
                r = ascent.solve(path)
                del r["curves"]
                self.assertEqual(r, report("--scenario", path))


class Curves(unittest.TestCase):
    def test_curves_are_arrays_of_the_export_data_columns(self):
        r = ascent.solve(ascent.example("4.2"))
        self.assertEqual(set(r["curves"]), {"numerical", "closed_form"})
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "flight.json")
            run("--example", "4.2", "--export-data", path)
            with open(path, encoding="utf-8") as f:
                data = json.load(f)
        for model, curves in r["curves"].items():
            rows = [s for s in data["samples"] if s["model"] == model]
            for key in data["columns"][1:]:
                a = curves[key]
                self.assertIsInstance(a, np.ndarray)
                self.assertEqual(a.shape, (len(rows),), key)
                expected = np.array([math.nan if s[key] is None else s[key] for s in rows], dtype=float)
                np.testing.assert_array_equal(a, expected, err_msg=model + " " + key)

    def test_closed_form_velocity_follows_tsiolkovsky_less_gravity(self):
        # V = Σ Isp ln(m0_i/m) − g t while the stages burn (4.8, 4.100): the mass column against the velocity.
        scenario = ascent.example("4.1")
        r = ascent.solve(scenario)
        c = r["curves"]["closed_form"]
        burning = c["stage"] == 1
        isp = r["stages"][0]["isp"]
        v = isp * np.log(r["launch_mass"] / c["mass_kg"][burning]) - r["g0"] * c["time_s"][burning]
        np.testing.assert_allclose(c["velocity_m_s"][burning], v, rtol=1e-12, atol=1e-9)

    def test_numerical_burnout_matches_the_report(self):
        r = ascent.solve(os.path.join(EXAMPLES_DIR, "gravity-turn.ascent.json"))
        n = r["curves"]["numerical"]
        self.assertTrue(np.all(np.diff(n["time_s"]) >= 0))
        k = int(np.argmin(np.abs(n["time_s"] - r["burnout_time"])))
        self.assertAlmostEqual(n["velocity_m_s"][k], r["burnout_velocity"], places=6)


class Sweep(unittest.TestCase):
    def test_each_value_as_its_own_solve(self):
        base = ascent.example("4.2")
        values = [4000.0, 5500.0, 7000.0]
        s = ascent.sweep(base, "stages[0].propellant_mass", values)
        self.assertEqual(s["parameter"], "stages[0].propellant_mass")
        self.assertEqual(s["values"], values)
        for value, result in zip(values, s["results"]):
            variant = json.loads(json.dumps(base))
            variant["stages"][0]["propellant_mass"] = value
            single = ascent.solve(variant)
            for key in ("ideal_velocity", "burnout_velocity", "burnout_altitude", "burnout_time",
                        "apogee_altitude", "apogee_time", "losses"):
                self.assertEqual(result[key], single[key], key)

    def test_an_invalid_variant_has_its_error_and_the_rest_go_on(self):
        s = ascent.sweep(ascent.example("4.1"), "stages[0].mass_flow", [1.0, 40.0])
        self.assertIn("does not lift off", s["results"][0]["error"])
        self.assertAlmostEqual(s["results"][1]["burnout_velocity"], 1052.0345792, places=6)

    def test_same_as_the_command_line(self):
        r = report("--example", "4.2", "--sweep", "stages[0].propellant_mass=4000:9000:6")
        s = ascent.sweep(ascent.example("4.2"), "stages[0].propellant_mass", r["sweep"]["values"])
        self.assertEqual(s, r["sweep"])

    def test_a_path_that_is_not_a_number(self):
        for path in ("nothing", "title", "stages[7].isp"):
            with self.subTest(path=path), self.assertRaises(ValueError):
                ascent.sweep(ascent.example("4.2"), path, [1.0, 2.0])


class Errors(unittest.TestCase):
    def test_the_message_of_the_command_line(self):
        scenario = ascent.example("4.1")
        scenario["stages"][0]["mass_flow"] = 1.0
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "bad.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(scenario, f)
            cli = run("--scenario", path, "--report", "json", check=False)
            self.assertEqual(cli.returncode, 2)
            with self.assertRaises(ValueError) as raised:
                ascent.solve(path)
            self.assertEqual("ascent: " + str(raised.exception), cli.stderr.strip())
        with self.assertRaises(ValueError) as raised:
            ascent.solve(scenario)
        self.assertIn("does not lift off", str(raised.exception))

    def test_unknown_keys_are_warned_of_as_the_command_line_does(self):
        scenario = ascent.example("4.2")
        scenario["stages"][0]["structual_ratio"] = 0.2  # a typo
        with self.assertWarnsRegex(UserWarning, r"stages\[0\]\.structual_ratio: unknown key"):
            ascent.solve(scenario)

    def test_an_example_id_for_a_path_says_what_to_call(self):
        with self.assertRaisesRegex(ValueError, r"ascent\.example\('4\.2'\)"):
            ascent.solve("4.2")

    def test_a_file_that_is_not_there(self):
        with self.assertRaises(ValueError):
            ascent.solve(os.path.join(EXAMPLES_DIR, "no-such-file.json"))

    def test_not_a_scenario(self):
        with self.assertRaises(TypeError):
            ascent.solve(42)
        with self.assertRaises(ValueError):
            ascent.solve({"stages": "none"})


if __name__ == "__main__":
    unittest.main()
