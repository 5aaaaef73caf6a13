"""Plots get written from synthetic input."""

import contextlib
import io
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice.__main__ import main

PNG = b"\x89PNG\r\n\x1a\n"


class TestPlot(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def run_main(self, argv):
        with contextlib.redirect_stdout(io.StringIO()):
            return main(argv)

    def assert_png(self, path):
        with open(path, "rb") as f:
            data = f.read()
        self.assertTrue(data.startswith(PNG))
        self.assertGreater(len(data), 5000)

    def test_stress(self):
        files = []
        for k, h in enumerate((0.5, 1.0)):
            path = os.path.join(self.dir, f"s{k}.txt")
            s = np.linspace(0, 1, 50)
            np.savetxt(path, np.c_[np.arange(50), s, 1e5 * h * (1 + s)],
                       header="Time-averaged data\nTimeStep v_strain v_stress")
            files.append(path)
        out = os.path.join(self.dir, "stress.png")
        rc = self.run_main(["plot", "stress", *files, "--x", "v_strain", "--y", "v_stress",
                            "--label", "h = 0.5 m", "--label", "h = 1 m", "--logy",
                            "--xlabel", "strain (-)", "--ylabel", "stress (Pa)", "-o", out])
        self.assertEqual(rc, 0)
        self.assert_png(out)

    def test_fit(self):
        path = os.path.join(self.dir, "results.csv")
        with open(path, "w") as f:
            f.write("case,hmin,peak\n")
            f.writelines(f"c{h},{h},{3 * h**1.5 * (1 + 0.01 * k)}\n"
                         for k, h in enumerate((0.25, 0.5, 1.0, 2.0)))
        out = os.path.join(self.dir, "fit.png")
        self.assertEqual(self.run_main(["plot", "fit", path, "--x", "hmin", "--y", "peak",
                                        "-o", out]), 0)
        self.assert_png(out)

    def test_runtime(self):
        path = os.path.join(self.dir, "timestep.csv")
        with open(path, "w") as f:
            f.write("case,dt,status,cpu_s,err\n")
            f.write("a,1e-3,ok,1.0,1e-6\nb,2e-3,ok,0.5,4e-6\nc,4e-3,exit 1,0.2,\n")
        out = os.path.join(self.dir, "rt.png")
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            rc = main(["plot", "runtime", path, "--y", "err", "--label", "dt", "-o", out])
        self.assertEqual(rc, 0)
        self.assert_png(out)
        # the finished cases, in the order of the label; the failed one left out
        self.assertIn("0.001: 1 s, 1e-06, 0.002: 0.5 s, 4e-06\n", buf.getvalue())
        # one --label per table
        with contextlib.redirect_stderr(io.StringIO()) as err:
            rc = main(["plot", "runtime", path, path, "--y", "err", "--label", "dt", "-o", out])
        self.assertNotEqual(rc, 0)
        self.assertIn("1 --label columns for 2 tables", err.getvalue())


if __name__ == "__main__":
    unittest.main()
