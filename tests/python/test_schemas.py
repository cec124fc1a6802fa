"""The JSON Schemas against what the program reads and writes: every shipped example, every report and
export-data file they give, and the bad inputs the program refuses."""

import copy
import csv
import json
import math
import os
import tempfile
import unittest

import jsonschema

from support import SCHEMA_DIR, report, run, shipped_examples


def validator(name):
    with open(os.path.join(SCHEMA_DIR, name), encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


SCENARIO = validator("scenario.schema.json")
REPORT = validator("report.schema.json")
EXPORT_DATA = validator("export-data.schema.json")


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def errors(v, instance):
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in v.iter_errors(instance)]


class ShippedFiles(unittest.TestCase):
    def test_every_example_is_a_valid_scenario(self):
        for path in shipped_examples():
            with self.subTest(path=os.path.basename(path)):
                self.assertEqual(errors(SCENARIO, load(path)), [])

    def test_every_report_is_valid(self):
        for path in shipped_examples():
            with self.subTest(path=os.path.basename(path)):
                self.assertEqual(errors(REPORT, report("--scenario", path)), [])
        for example in ("4.1", "4.2", "4.3"):
            with self.subTest(example=example):
                self.assertEqual(errors(REPORT, report("--example", example)), [])

    def test_a_comparison_report_is_valid(self):
        r = report("--example", "4.1", "--compare", "4.3", os.path.join(os.path.dirname(shipped_examples()[0]),
                                                                       "gravity-turn.ascent.json"))
        self.assertEqual(len(r["comparison"]), 3)
        self.assertEqual(errors(REPORT, r), [])

    def test_a_scenario_with_pinned_runs_is_valid_and_read(self):
        e41 = load(os.path.join(os.path.dirname(shipped_examples()[0]), "example-4.1.ascent.json"))
        document = load(os.path.join(os.path.dirname(shipped_examples()[0]), "example-4.2.ascent.json"))
        document["pinned_runs"] = [{"name": "one stage", "scenario": e41},
                                   {"name": "hidden", "visible": False, "scenario": e41}]
        self.assertEqual(errors(SCENARIO, document), [])
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "pinned.ascent.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(document, f)
            result = run("--scenario", path, "--report", "json", check=False)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(result.stderr, "")  # no warning: every key is known

    def test_a_sweep_report_is_valid(self):
        # The first values do not lift off: their results are errors.
        r = report("--example", "4.1", "--sweep", "stages[0].mass_flow=1:40:4")
        self.assertIn("error", r["sweep"]["results"][0])
        self.assertEqual(errors(REPORT, r), [])

    def test_every_export_data_file_is_valid_and_its_csv_the_same(self):
        with tempfile.TemporaryDirectory() as folder:
            for path in shipped_examples():
                with self.subTest(path=os.path.basename(path)):
                    as_json, as_csv = os.path.join(folder, "d.json"), os.path.join(folder, "d.csv")
                    run("--scenario", path, "--export-data", as_json)
                    run("--scenario", path, "--export-data", as_csv)
                    data = load(as_json)
                    self.assertEqual(errors(EXPORT_DATA, data), [])
                    with open(as_csv, newline="", encoding="utf-8") as f:
                        rows = list(csv.DictReader(f))
                    self.assertEqual(len(rows), len(data["samples"]))
                    for row, sample in zip(rows, data["samples"]):
                        for key in data["columns"]:
                            value = sample[key]
                            if value is None:
                                self.assertEqual(row[key], "", key)
                            elif isinstance(value, str):
                                self.assertEqual(row[key], value)
                            else:
                                self.assertEqual(float(row[key]), value, key)

    def test_the_readmes_pandas_line_reads_the_export_data(self):
        import pandas  # Debian's python3-pandas, which the set-up scripts install

        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "flight.csv")
            run("--example", "4.2", "--export-data", path)
            df = pandas.read_csv(path)  # the README's line
        self.assertEqual(list(df.columns)[:3], ["model", "stage", "time_s"])
        self.assertEqual(set(df["model"]), {"numerical", "closed_form"})
        self.assertEqual(str(df["velocity_m_s"].dtype), "float64")
        self.assertTrue(df["mach"].isna().all())  # no air in Example 4.2
        numerical = df[df["model"] == "numerical"]
        self.assertAlmostEqual(numerical["velocity_m_s"].max(), report("--example", "4.2")["burnout_velocity"], 6)

    def test_reports_with_unknown_keys_are_refused(self):
        # The report schema lists every key: one the documentation does not know fails.
        r = report("--example", "4.2")
        r["burnout_speed"] = 1.0
        self.assertNotEqual(errors(REPORT, r), [])


class SchemaKey(unittest.TestCase):
    def test_a_scenario_may_name_its_schema(self):
        scenario = load(os.path.join(os.path.dirname(shipped_examples()[0]), "example-4.2.ascent.json"))
        scenario["$schema"] = "https://example.org/ascent/schema/scenario.schema.json"
        self.assertEqual(errors(SCENARIO, scenario), [])
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "named.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(scenario, f)
            result = run("--scenario", path, "--report", "json")
            self.assertEqual(result.stderr, "")  # not an unknown key


def example(name):
    return load(os.path.join(os.path.dirname(shipped_examples()[0]), name))


def with_stage(name, **changes):
    s = example(name)
    s["stages"][0].update(changes)
    return s


def with_top(name, **changes):
    s = example(name)
    s.update(changes)
    return s


def without(name, *keys):
    s = example(name)
    for key in keys:
        s["stages"][0].pop(key)
    return s


# Inputs the program refuses (exit status 2) and the schema must refuse too. Rules across values that a
# schema cannot state are the program's alone (thrust against weight, launch mass against payload).
def bad_inputs():
    e42 = "example-4.2.ascent.json"
    e41 = "example-4.1.ascent.json"
    yield "structural ratio 1.2", with_stage(e41, structural_ratio=1.2)
    yield "structural ratio 0", with_stage(e41, structural_ratio=0)
    yield "negative propellant", with_stage(e42, propellant_mass=-5)
    yield "a string for a number", with_stage(e42, empty_mass="1568")
    yield "two mass forms", with_stage(e42, stage_mass=7840)
    yield "no mass", without(e42, "empty_mass", "propellant_mass")
    yield "two propulsions", with_stage(e42, isp=3000)
    yield "no propulsion", without(e42, "thrust")
    yield "thrust without mass flow", without(e42, "mass_flow")
    yield "isp far too high", with_stage(e41, isp=2e5)
    yield "drag coefficient over 100", with_stage(e42, drag_coefficient=101, reference_area=1)
    yield "empty Mach table", with_stage(e42, drag_coefficient=[], reference_area=1)
    yield "a Mach row of three", with_stage(e42, drag_coefficient=[[0, 0.3, 1]], reference_area=1)
    yield "lift without drag", with_stage(e42, induced_drag_factor=0.1)
    yield "k and C_L* both", with_stage(e42, drag_coefficient=0.3, reference_area=1, induced_drag_factor=0.1,
                                        optimal_lift_coefficient=0.5)
    yield "A without B", with_stage(e42, drag_coefficient=0.3, reference_area=1, hypersonic_lift_constant=1)
    s = example(e42)
    s.pop("payload_mass")
    yield "no payload", s
    yield "no stages", with_top(e42, stages=[])
    yield "nine stages", with_top(e42, stages=[copy.deepcopy(example(e42)["stages"][0]) for _ in range(9)])
    yield "unknown gravity", with_top(e42, gravity="lunar")
    yield "g0 zero", with_top(e42, g0=0)
    yield "a newer format", with_top(e42, format_version=2)
    yield "one sample", with_top(e42, samples=1)
    yield "samples not whole", with_top(e42, samples=2.5)
    yield "pitch-over without angle", with_top(e42, pitch_over={"time": 5})
    yield "pitch-over at rest", with_top(e42, pitch_over={"time": 0, "flight_path_angle_deg": 80})
    yield "angle of attack 95", with_top(e42, angle_of_attack_deg=95)
    yield "launch mass with two stages", with_top(e42, launch_mass=20000)
    yield "a title without a language", with_top(e42, titles={"": "x"})
    yield "a number for the title", with_top(e42, title=4.2)
    yield "curvature as a word", with_top(e42, earth_curvature="yes")
    yield "a launch site without azimuth", with_top(e42, launch_site={"latitude_deg": 28.5})
    yield "latitude 95", with_top(e42, launch_site={"latitude_deg": 95, "azimuth_deg": 90})
    yield "azimuth 400", with_top(e42, launch_site={"latitude_deg": 0, "azimuth_deg": 400})
    yield "a coast before the first stage", with_stage(e42, coast_before=5)
    s = example(e42)
    s["stages"][1]["coast_before"] = -1
    yield "a negative coast", s
    yield "thrust and vacuum thrust", with_stage(e42, vacuum_thrust=600000)
    s = without(e42, "thrust", "mass_flow")
    s["stages"][0]["vacuum_thrust"] = 600000
    yield "vacuum thrust without mass flow", s
    s = without(e42, "thrust")
    s["stages"][0]["isp_vacuum"] = 0
    yield "isp in vacuum of 0", s
    run = {"name": "Run 1", "scenario": example(e41)}
    yield "nine pinned runs", with_top(e42, pinned_runs=[run] * 9)
    yield "a pinned run without a name", with_top(e42, pinned_runs=[{"scenario": example(e41)}])
    yield "a pinned run shown 'yes'", with_top(e42, pinned_runs=[dict(run, visible="yes")])
    yield "a pinned run with runs of its own", with_top(
        e42, pinned_runs=[{"name": "a", "scenario": with_top(e41, pinned_runs=[run])}])
    yield "a pinned run with a string for a number", with_top(
        e42, pinned_runs=[{"name": "a", "scenario": with_stage(e42, empty_mass="1568")}])
    yield "a pitch-over of no duration", with_top(e42, pitch_over={"time": 5, "flight_path_angle_deg": 80,
                                                                   "duration": 0})


class BadInputs(unittest.TestCase):
    def test_the_schema_refuses_what_the_program_refuses(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "bad.json")
            for name, scenario in bad_inputs():
                with self.subTest(name):
                    with open(path, "w", encoding="utf-8") as f:
                        json.dump(scenario, f, allow_nan=False)
                    result = run("--scenario", path, "--report", "json", check=False)
                    self.assertEqual(result.returncode, 2, f"the program accepts it: {result.stdout[:200]}")
                    self.assertNotEqual(errors(SCENARIO, scenario), [], "the schema accepts it")


if __name__ == "__main__":
    unittest.main()
