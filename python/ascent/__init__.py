"""Ascent's model of rocket flight from Python.

    import ascent
    report = ascent.solve(ascent.example("4.2"))
    report["burnout_velocity"]                       # m/s, as in `ascent --report json`
    t = report["curves"]["numerical"]["time_s"]      # NumPy arrays, one per column of --export-data

A scenario is a dict in the scenario file's format (docs/scenario-format.md) or the path of a scenario
file. An invalid one raises ValueError with the message the command line prints.
"""

import json
import os
import warnings

from . import _ascent

__version__ = _ascent.__version__
report_version = _ascent.report_version

__all__ = ["solve", "examples", "example", "sweep", "report_version"]


def _source(scenario):
    """(text, is_path) for the native part."""
    if isinstance(scenario, dict):
        return json.dumps(scenario), False
    if isinstance(scenario, (str, os.PathLike)):
        path = os.fspath(scenario)
        if not os.path.exists(path) and path in (i for i, _ in _ascent.examples()):
            raise ValueError(f"{path}: no such file; for the book's example use ascent.example({path!r})")
        return path, True
    raise TypeError("a scenario is a dict in the scenario file's format or a file's path, not "
                    + type(scenario).__name__)


def solve(scenario):
    """The report of `ascent --report json` as a dict, plus "curves": for each model of the flight that
    was solved ("numerical", "closed_form"), a dict of NumPy arrays by the columns of --export-data
    (time_s, mass_kg, velocity_m_s, altitude_m, ...), NaN where a value does not exist."""
    text, is_path = _source(scenario)
    report, curves = _ascent.solve(text, is_path)
    result = json.loads(report)
    for warning in result.get("warnings", []):  # unknown keys, a pitch-over not flown: as the command line
        warnings.warn(warning, stacklevel=2)
    result["curves"] = curves
    return result


def examples():
    """The built-in examples of the textbook as (id, title) pairs: ("4.1", "Example 4.1: ..."), ..."""
    return list(_ascent.examples())


def example(example_id):
    """One built-in example as a scenario dict, ready for solve() or to be changed first."""
    return json.loads(_ascent.example(str(example_id)))


def sweep(scenario, path, values):
    """The scenario solved for each value of one numeric field, as `ascent --sweep` reports it:
    {"parameter": path, "values": [...], "results": [{"ideal_velocity", "burnout_velocity",
    "burnout_altitude", "burnout_time", "apogee_altitude", "apogee_time", "losses"} or {"error"}, ...]}.
    `path` is the field's path in the scenario file ("payload_mass", "stages[0].structural_ratio",
    "pitch_over.time"). An invalid variant has "error" and does not stop the others."""
    text, is_path = _source(scenario)
    return json.loads(_ascent.sweep(text, is_path, str(path), [float(v) for v in values]))
