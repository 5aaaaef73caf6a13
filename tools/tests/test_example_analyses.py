"""The examples' analyses take their parameters from the run they read (the deck's params file),
not from constants that disagree with a -var override: a run with other values than the
defaults must pass its own plot.py --check (beam: the load and the length; two_floe_plan: K_Ic,
the slope and the friction), and uniaxial's --same must tell records apart."""

import importlib.util
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def run_example(scene, deck, work, args):
    cmd = [os.environ["SEAICE_LMP"], "-in", deck, "-log", "log.lammps", *args]
    if os.environ.get("SEAICE_PLUGIN"):
        cmd += ["-var", "plugin", "yes", "-var", "so", os.environ["SEAICE_PLUGIN"]]
    shutil.copy(EXAMPLES / scene / deck, work)
    return subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=600)


def check(scene, work, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / scene / "plot.py"), *args], cwd=work,
                          capture_output=True, text=True, timeout=600)


@unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
class TestRunParameters(unittest.TestCase):
    def test_beam_takes_the_runs_load_and_length(self):
        # 21 disks (20 m) under 300 N: the defaults' curve (30 m, 200 N) is 3.3x off at the tip
        with tempfile.TemporaryDirectory() as work:
            run = run_example("beam", "in.cantilever", work,
                              ["-var", "n", "21", "-var", "load", "300", "-var", "time", "10"])
            self.assertEqual(run.returncode, 0, run.stdout[-2000:])
            out = check("beam", work, "--check")
            self.assertEqual(out.returncode, 0, out.stdout + out.stderr)

    def test_two_floe_plan_takes_the_runs_toughness(self):
        # K_Ic 8e5 against the deck's 5.92e5: the peak 35% above the default's law
        with tempfile.TemporaryDirectory() as work:
            run = run_example("two_floe_plan", "in.two_floe_plan", work,
                              ["-var", "kic", "8.0e5", "-var", "mu", "0.3"])
            self.assertEqual(run.returncode, 0, run.stdout[-2000:])
            out = check("two_floe_plan", work, "--check")
            self.assertEqual(out.returncode, 0, out.stdout + out.stderr)


class TestUniaxialSame(unittest.TestCase):
    def write(self, folder, stresses):
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "stress_k1.285e6.dat"), "w") as f:
            f.write("# Time-averaged data for fix out\n"
                    "# TimeStep v_strain v_stress c_rp[3] c_rp[4] c_rp[5]\n")
            for k, s in enumerate(stresses):
                f.write(f"{100 * k} {0.01 * k} {s} {k} {10 + k} {2 * k}\n")

    def test_same_and_different(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b, c = (os.path.join(tmp, n) for n in "abc")
            self.write(a, [0.0, 1.0e5, 2.0e5])
            self.write(b, [0.0, 1.0e5, 2.0e5])
            self.write(c, [0.0, 1.0e5, 2.0001e5])  # 5e-5 of the range
            self.assertEqual(check("uniaxial", tmp, "--same", a, b).returncode, 0)
            self.assertEqual(check("uniaxial", tmp, "--same", a, c).returncode, 1)


class TestRidgeEnsemble(unittest.TestCase):
    """two_floe's plot.py --ridge-ensemble: realisations grouped into cells by h_thin, mu and v,
    failed runs left out, the spread pooled over the cells relative to each cell's mean"""

    def test_cells_and_spread(self):
        cols = ("h_thin", "mu", "v", "status", "incremental", "incremental_quiet",
                "keel_over_sail", "sail", "keel", "porosity", "drag_share")
        rows = [(2.0, 0.4, 0.05, "ok", 2.0, 2.0, 4.0, 1.0, 4.0, 0.2, 0.1),
                (2.0, 0.4, 0.05, "ok", 3.0, 3.0, 6.0, 1.0, 6.0, 0.2, 0.1),
                (2.0, 0.4, 0.05, "ok", 4.0, 4.0, 5.0, 1.0, 5.0, 0.2, 0.1),
                (2.0, 0.4, 0.05, "exit 1", 99.0, 99.0, 99.0, 9.0, 99.0, 0.9, 0.9),
                (1.0, 0.4, 0.05, "ok", 1.0, 1.0, 8.0, 0.5, 4.0, 0.2, 0.1),
                (1.0, 0.4, 0.05, "ok", 3.0, 3.0, 8.0, 0.5, 4.0, 0.2, 0.1),
                (2.0, 0.4, 0.025, "ok", 7.0, 7.0, 7.0, 1.0, 7.0, 0.2, 0.1),
                (2.0, 0.4, 0.025, "ok", 9.0, 9.0, 9.0, 1.0, 9.0, 0.2, 0.1)]
        spec = importlib.util.spec_from_file_location("two_floe_plot",
                                                      EXAMPLES / "two_floe" / "plot.py")
        plot = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(plot)
        rows = [dict(zip(cols, r)) for r in rows]
        cells, spreads = plot.ridge_ensemble(rows)
        self.assertEqual(sorted(cells), [(1.0, 0.4, 0.05), (2.0, 0.4, 0.025), (2.0, 0.4, 0.05)])
        w = cells[(2.0, 0.4, 0.05)]["incremental"]  # 2, 3, 4 (the failed 99 left out)
        self.assertEqual((w["n"], w["mean"], w["std"]), (3, 3.0, 1.0))
        self.assertAlmostEqual(w["hi"] - 3.0, 4.303 / 3 ** 0.5, places=3)  # t_{0.975, 2}
        # relative to the means 3, 2 and 8: (1/9 + 0 + 1/9) + (1/4 + 1/4) + (1/64 + 1/64) over
        # 2 + 1 + 1 dof; at 0.05 m/s only, without the last
        s, dof, t = spreads["incremental"]
        self.assertAlmostEqual(s, ((2 / 9 + 0.5 + 1 / 32) / 4) ** 0.5, places=12)
        self.assertEqual(dof, 4)
        self.assertAlmostEqual(t, 2.776, places=3)
        self.assertEqual(spreads["sail"][0], 0.0)
        s, dof, t = plot.ridge_ensemble(rows, speeds={0.05})[1]["incremental"]
        self.assertAlmostEqual(s, ((2 / 9 + 0.5) / 3) ** 0.5, places=12)
        self.assertEqual(dof, 3)
        self.assertAlmostEqual(t, 3.182, places=3)

    def test_speed_limit(self):
        # h = 2 m at two speeds on the line 3 - 20 v plus -+0.5 at each (the mean over the
        # speeds 3 - 20 x 0.0375); a failed run and a cell at one speed left out
        spec = importlib.util.spec_from_file_location("two_floe_plot",
                                                      EXAMPLES / "two_floe" / "plot.py")
        plot = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(plot)
        rows = [dict(h_thin=2.0, mu=0.4, v=v, status="ok", incremental=3.0 - 20 * v + d)
                for v in (0.025, 0.05) for d in (-0.5, 0.5)]
        rows += [dict(h_thin=2.0, mu=0.4, v=0.0125, status="exit 1", incremental=99.0),
                 dict(h_thin=1.0, mu=0.4, v=0.05, status="ok", incremental=4.0),
                 dict(h_thin=1.0, mu=0.4, v=0.05, status="ok", incremental=5.0)]
        limits = plot.ridge_speed_limit(rows)
        self.assertEqual(list(limits), [(2.0, 0.4)])
        e = limits[(2.0, 0.4)]
        self.assertEqual(e["speeds"], [0.025, 0.05])
        self.assertAlmostEqual(e["line"]["y0"], 3.0, places=10)
        self.assertAlmostEqual(e["line"]["b"], -20.0, places=8)
        self.assertEqual(e["line"]["n"], 4)
        # residuals -+0.5: s^2 = 1 / 2 on 2 dof; at v = 0 the half width t s sqrt(1/4 + 0.0375^2
        # / (4 x 0.0125^2))
        half = 4.303 * 0.5 ** 0.5 * (0.25 + 0.0375**2 / (4 * 0.0125**2)) ** 0.5
        self.assertAlmostEqual(e["line"]["hi"] - 3.0, half, places=2)
        self.assertAlmostEqual(e["flat"]["mean"], 3.0 - 20 * 0.0375, places=10)


if __name__ == "__main__":
    unittest.main()
