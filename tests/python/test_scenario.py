"""load_scenario / run_scenario / audit_scenario: the same documents as `sandbox run --json` and
`sandbox audit --json` for the same scenario, method and steps."""
import json
import os
import tempfile
import unittest

import matrvo
from support import ASSETS, cli_error, require_cli, sandbox_json

# Wall-clock times: the only values two runs of the same scene may disagree on.
TIMINGS = {"mean_step_ms", "max_step_ms"}


def scenario_file(name):
    return os.path.join(ASSETS, "scenarios", name + ".json")


def key_tree(v):
    """The nested key structure of a document (lists by their first element)."""
    if isinstance(v, dict):
        return {k: key_tree(x) for k, x in v.items()}
    if isinstance(v, list):
        return [key_tree(v[0])] if v else []
    return None


class Run(unittest.TestCase):
    def setUp(self):
        require_cli(self)

    def assert_same_run(self, mine, cli):
        self.assertEqual(key_tree(mine), key_tree(cli))
        for k in TIMINGS:
            self.assertIsInstance(mine[k], float)
            self.assertGreaterEqual(mine[k], 0.0)
        strip = lambda d: {k: v for k, v in d.items() if k not in TIMINGS}
        self.assertEqual(strip(mine), strip(cli))

    def test_capped_run_matches_the_cli(self):
        f = scenario_file("hallway")
        cli = sandbox_json("run", f, "--json", "--steps", "80")
        mine = matrvo.run_scenario(f, steps=80)
        self.assertEqual(mine["steps"], 80)
        self.assertEqual(len(mine["liveness_agents"]), mine["agents"])
        self.assert_same_run(mine, cli)

    def test_full_run_matches_the_cli(self):
        # Until both agents are home (README: 2/2 at 20.4 s with matrvo).
        f = scenario_file("hallway")
        cli = sandbox_json("run", f, "--json", "--method", "matrvo")
        mine = matrvo.run_scenario(matrvo.load_scenario(f), method="matrvo")
        self.assertEqual(mine["reached_goal"], 2)
        self.assertIsNotNone(mine["completion_time"])
        self.assertEqual(mine["exact_collision_ticks"], 0)
        self.assert_same_run(mine, cli)

    def test_overrides_match_the_cli_options(self):
        f = scenario_file("antipodal_bicycle")
        cli = sandbox_json("run", f, "--json", "--steps", "30", "--method", "orca",
                           "--liveness", "off", "--seed", "7", "--threads", "2")
        sc = matrvo.load_scenario(f, seed=7, liveness=False)
        self.assertEqual(sc.seed, 7)
        self.assertFalse(sc.params.liveness.enabled)
        mine = matrvo.run_scenario(sc, method="orca", steps=30, threads=2)
        self.assertEqual((mine["method"], mine["liveness_layer"], mine["threads"]),
                         ("orca", False, 2))
        self.assert_same_run(mine, cli)

    def test_bad_arguments(self):
        f = scenario_file("hallway")
        with self.assertRaisesRegex(ValueError, r"^steps: 0 is out of range \(1\.\.10000000\)$"):
            matrvo.run_scenario(f, steps=0)
        with self.assertRaisesRegex(ValueError, "threads: 0 is out of range"):
            matrvo.run_scenario(f, threads=0)
        with self.assertRaisesRegex(ValueError, "unknown method 'rvo'"):
            matrvo.run_scenario(f, method="rvo")


class Audit(unittest.TestCase):
    def test_audit_matches_the_cli(self):
        require_cli(self)
        f = scenario_file("antipodal_bicycle")
        cli = sandbox_json("audit", f, "--json", "--steps", "15", "--methods", "orca,matrvo")
        mine = matrvo.audit_scenario(f, methods=["orca", "matrvo"], steps=15)
        self.assertEqual(key_tree(mine), key_tree(cli))
        self.assertEqual(mine, cli)
        # One row per method and representation; the exact outlines never disagree with
        # themselves.
        self.assertEqual(len(mine["rows"]), 2 * 4)
        for row in mine["rows"]:
            if row["representation"] == "exact":
                self.assertEqual(row["false_positives"], 0)
                self.assertEqual(row["false_negatives"], 0)
        self.assertEqual([r["steps"] for r in mine["runs"]], [15, 15])

    def test_bad_methods(self):
        with self.assertRaisesRegex(ValueError, "methods: unknown method 'disc'"):
            matrvo.audit_scenario(scenario_file("hallway"), methods=["disc"], steps=1)
        with self.assertRaisesRegex(ValueError, "methods: empty list"):
            matrvo.audit_scenario(scenario_file("hallway"), methods=[], steps=1)


class Load(unittest.TestCase):
    def test_contents(self):
        require_cli(self)
        f = scenario_file("antipodal_bicycle")
        sc = matrvo.load_scenario(f)
        cli = sandbox_json("run", f, "--json", "--steps", "1")
        self.assertEqual(sc.name, cli["scenario"])
        self.assertEqual(len(sc), cli["agents"])
        self.assertEqual(len(sc.agents), len(sc))
        with open(f) as fh:
            raw = json.load(fh)
        self.assertAlmostEqual(sc.steps * sc.time_step, raw["duration"], delta=sc.time_step)
        names = {a["shape"] for a in sc.agents}
        self.assertEqual(set(sc.shapes), names)
        for s in sc.shapes.values():
            self.assertIsInstance(s, matrvo.Shape)

    def test_bad_file_has_the_cli_message(self):
        require_cli(self)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.json")
            with open(path, "w") as fh:
                json.dump({"name": "bad", "agents": [{"shape": "sedan", "position": [0, "x"]}]}, fh)
            msg = cli_error("run", path)
            with self.assertRaises(matrvo.InputError) as cm:
                matrvo.load_scenario(path)
            self.assertEqual(str(cm.exception), msg)
            self.assertEqual(cm.exception.file, path)
            self.assertTrue(cm.exception.field.startswith("/agents/0/position"), cm.exception.field)
            with self.assertRaises(matrvo.InputError) as cm:
                matrvo.load_scenario(os.path.join(d, "missing.json"))
            self.assertEqual(str(cm.exception), cli_error("run", os.path.join(d, "missing.json")))


if __name__ == "__main__":
    unittest.main()
