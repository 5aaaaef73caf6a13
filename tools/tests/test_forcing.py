"""seaice forcing cyclone: the vortex against its definition, and the NetCDF file it writes
read back by the NetCDF library's own ncdump."""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import __main__ as cli  # noqa: E402
from seaice import forcing, netcdf  # noqa: E402


class TestCyclone(unittest.TestCase):
    def test_vortex(self):
        c = forcing.Cyclone((1000.0, -500.0), (0.0, 0.0), rmax=2000.0, vmax=30.0, inflow=0.0)
        # calm at the centre; vmax at rmax, anticlockwise: east of the centre the wind blows
        # north; vmax (1/2)^0.6 at twice rmax
        u, v = c.wind(np.array([1000.0, 3000.0, 1000.0, 5000.0]),
                      np.array([-500.0, -500.0, 1500.0, -500.0]), 0.0)
        np.testing.assert_allclose(u, [0.0, 0.0, -30.0, 0.0], atol=1e-12)
        np.testing.assert_allclose(v, [0.0, 30.0, 0.0, 30.0 * 0.5**0.6], atol=1e-12)
        # inflow turns the wind towards the centre; the translation adds, weighted by v/vmax
        c = forcing.Cyclone((0.0, 0.0), (10.0, 0.0), rmax=2000.0, vmax=30.0, inflow=20.0,
                            hemisphere="south")
        u, v = c.wind(np.array([2000.0 + 50 * 10.0]), np.array([0.0]), 50.0)
        a = math.radians(20.0)
        self.assertAlmostEqual(float(u[0]), -30.0 * math.sin(a) + 10.0)
        self.assertAlmostEqual(float(v[0]), -30.0 * math.cos(a))   # clockwise in the south

    @unittest.skipUnless(shutil.which("ncdump"), "ncdump not installed (netcdf-bin)")
    def test_file_read_by_the_netcdf_library(self):
        tmp = tempfile.mkdtemp()
        try:
            path = os.path.join(tmp, "storm.nc")
            self.assertEqual(cli.main(["forcing", "cyclone", "--grid", "-1000,1000,5,0,500,3",
                                       "--times", "0,60,3", "--start", "0,0", "--velocity",
                                       "5,0", "--rmax", "300", "--vmax", "20", "-o", path]), 0)
            out = subprocess.run(["ncdump", "-v", "x,time,u10", path], capture_output=True,
                                 text=True, check=True).stdout
            self.assertIn("u10(time, y, x)", out)
            self.assertIn('u10:units = "m s-1"', out)
            self.assertIn('time:units = "seconds since 2000-01-01 00:00:00"', out)
            self.assertIn("x = -1000, -500, 0, 500, 1000 ;", out)
            self.assertIn("time = 0, 30, 60 ;", out)
            values = out.split("u10 =")[1].split(";")[0].replace(",", " ").split()
            c = forcing.Cyclone((0, 0), (5, 0), 300, 20)
            X, Y = np.meshgrid(np.linspace(-1000, 1000, 5), np.linspace(0, 500, 3))
            expect = np.concatenate([c.wind(X, Y, t)[0].ravel() for t in (0, 30, 60)])
            np.testing.assert_allclose(np.array(values, float), expect, rtol=1e-6, atol=1e-6)
            with self.assertRaisesRegex(ValueError, "has shape"):
                netcdf.write(path, {"x": 2}, [("a", ("x",), np.zeros(3), {})])
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
