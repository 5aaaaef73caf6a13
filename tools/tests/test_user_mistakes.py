"""The example decks run with the mistakes a new user makes: each must stop within seconds with
the package's error naming the cause (the timestep's ratio to the critical one, or the speed of
a prescribed motion), not end in a message about the geometry, nor crawl on while the box grows
(a side-view timestep 20x too large used to warn at setup and then run on for hours)."""

import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
TIMEOUT = 300  # s: each case stops in a few seconds (a hang fails here instead of in CI's 90 min)


@unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
class TestUserMistakes(unittest.TestCase):
    def run_deck(self, scene, deck, args, edit=None):
        """Runs examples/SCENE/DECK (its short variant) in a copy of its folder with ARGS; EDIT
        (old, new) changes one line of the deck first.  Returns (exit code, the ERROR line)."""
        with tempfile.TemporaryDirectory() as tmp:
            work = pathlib.Path(tmp, scene)
            shutil.copytree(EXAMPLES / scene, work, ignore=shutil.ignore_patterns("*.png", "*.csv"))
            if edit:
                text = (work / deck).read_text()
                self.assertEqual(text.count(edit[0]), 1, edit[0])
                (work / deck).write_text(text.replace(*edit))
            cmd = [os.environ["SEAICE_LMP"], "-in", deck, "-log", "none", "-var", "short", "1",
                   "-var", "seaice", str(ROOT / "tools/bin/seaice"), "-var", "examples",
                   str(EXAMPLES), *args]
            if os.environ.get("SEAICE_PLUGIN"):
                cmd += ["-var", "plugin", "yes", "-var", "so", os.environ["SEAICE_PLUGIN"]]
            run = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=TIMEOUT)
        errors = [l for l in (run.stdout + run.stderr).splitlines() if l.startswith("ERROR")]
        return run.returncode, errors[0] if errors else ""

    def assert_ratio(self, error, low):
        """The error names the timestep's ratio to a style's critical timestep, at least LOW."""
        m = re.search(r"the timestep \S+ s is (\S+) times the critical timestep", error)
        self.assertTrue(m, error)
        self.assertGreaterEqual(float(m.group(1)), low, error)
        self.assertIn("use a timestep below", error)

    def test_plan_view_timestep_100x(self):
        # examples/uniaxial (pair ridge, plane view): dt 0.05 s -> 5 s
        code, error = self.run_deck("uniaxial", "in.uniaxial", ["-var", "dt", "5"])
        self.assertNotEqual(code, 0)
        self.assertIn("the run has blown up", error)
        self.assertNotIn("same position", error)
        self.assert_ratio(error, 10.0)

    def test_side_view_timestep_20x(self):
        # examples/two_floe (bonds, contacts, buoyancy): dtfrac 0.15 -> 3.0
        code, error = self.run_deck("two_floe", "in.two_floe", ["-var", "dtfrac", "3.0"])
        self.assertNotEqual(code, 0)
        self.assertIn("the run has blown up", error)
        self.assert_ratio(error, 5.0)

    def test_fix_move_without_units_box(self):
        # examples/compression: the moving wall's fix move in lattice units (40.5 m): 20 m/s
        code, error = self.run_deck(
            "compression", "in.compression", [],
            ("fix             wr right move linear -0.2 0 0 units box",
             "fix             wr right move linear -0.5 0 0"))
        self.assertNotEqual(code, 0)
        m = re.search(r"the fastest prescribed motion here: fix wr \(move\) moves atom \d+ at "
                      r"(\S+) m/s", error)
        self.assertTrue(m, error)
        self.assertAlmostEqual(float(m.group(1)), 0.5 * 40.5, delta=0.01)
        self.assertIn("fix move without 'units box' moves in lattice units", error)


if __name__ == "__main__":
    unittest.main()
