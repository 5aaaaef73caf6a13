"""Tests of the plan-view field generator (seaice.field, `seaice build field`)."""

import contextlib
import io
import os
import pathlib
import re
import tempfile
import unittest

import numpy as np

from seaice import field
from seaice.__main__ import main
from tests.lammps_run import run_deck


def brute_overlaps(f):
    """Largest r_i + r_j - |x_j - x_i + image| over all pairs and all 9 periodic images."""
    worst = -np.inf
    for sx in ((-1, 0, 1) if f.periodic[0] else (0,)):
        for sy in ((-1, 0, 1) if f.periodic[1] else (0,)):
            dx = f.x[None, :] + sx * f.box[0] - f.x[:, None]
            dy = f.y[None, :] + sy * f.box[1] - f.y[:, None]
            ov = f.r[None, :] + f.r[:, None] - np.hypot(dx, dy)
            if sx == 0 and sy == 0:
                np.fill_diagonal(ov, -np.inf)
            worst = max(worst, float(ov.max()))
    return worst


class Diameters(unittest.TestCase):
    def test_uniform(self):
        d = field.diameters(200000, 40, 200, rng=1)
        self.assertGreaterEqual(d.min(), 40)
        self.assertLessEqual(d.max(), 200)
        self.assertAlmostEqual(d.mean(), 120, delta=0.5)

    def test_powerlaw_mean(self):
        # p(D) = c D^-3 on [a, b]: mean = 2 a b / (a + b)
        d = field.diameters(400000, 40, 200, "powerlaw", 3.0, rng=2)
        self.assertGreaterEqual(d.min(), 40)
        self.assertLessEqual(d.max(), 200)
        self.assertAlmostEqual(d.mean(), 2 * 40 * 200 / 240, delta=0.3)
        # alpha = 1: log-uniform, mean (b - a) / ln(b / a)
        d = field.diameters(400000, 40, 200, "powerlaw", 1.0, rng=3)
        self.assertAlmostEqual(d.mean(), 160 / np.log(5), delta=0.3)

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "dmin <= dmax"):
            field.diameters(3, 200, 40)
        with self.assertRaisesRegex(ValueError, "use uniform or powerlaw"):
            field.diameters(3, 40, 200, "lognormal")


class Pairs(unittest.TestCase):
    def test_against_brute_force(self):
        rng = np.random.default_rng(4)
        for periodic in ((False, False), (True, False), (False, True), (True, True)):
            box = (1000.0, 700.0)
            x, y = rng.random(400) * box[0], rng.random(400) * box[1]
            i, j = field.pairs_within(x, y, 90.0, box, periodic)
            got = set(zip(i.tolist(), j.tolist()))
            dx = x[None, :] - x[:, None]
            dy = y[None, :] - y[:, None]
            if periodic[0]:
                dx -= box[0] * np.round(dx / box[0])
            if periodic[1]:
                dy -= box[1] * np.round(dy / box[1])
            a, b = np.nonzero(np.triu(np.hypot(dx, dy) < 90.0, 1))
            self.assertEqual(got, set(zip(a.tolist(), b.tolist())), periodic)


class FieldGeometry(unittest.TestCase):
    def test_no_overlaps_sizes_fraction(self):
        for periodic, walls in (((False, True), (True, True, False, False)),
                                ((True, True), (False, False, False, False)),
                                ((False, False), (True, True, True, True))):
            f = field.field(fraction=0.75, number=600, periodic=periodic, walls=walls, seed=5)
            self.assertLess(brute_overlaps(f), 0.0, periodic)
            self.assertAlmostEqual(f.fraction, 0.75, places=10)
            self.assertGreaterEqual(2 * f.r.min(), 40.0)
            self.assertLessEqual(2 * f.r.max(), 200.0)
            for k in (0, 1):  # closed directions: every disk inside the box
                if not periodic[k]:
                    c = f.x if k == 0 else f.y
                    self.assertTrue(np.all(c - f.r >= 0) and np.all(c + f.r <= f.box[k]))
                else:  # centres wrapped into the box, and disks across its edges exist
                    c = f.x if k == 0 else f.y
                    self.assertTrue(np.all((c >= 0) & (c < f.box[k])))
                    self.assertTrue(np.any(c < f.r) and np.any(c > f.box[k] - f.r))

    def test_gap(self):
        f = field.field(fraction=0.7, number=300, gap=0.01, seed=6)
        i, j = field.pairs_within(f.x, f.y, 2 * f.r.max() * 1.1, f.box, f.periodic)
        dx, dy = field._separation(f.x, f.y, i, j, f.box, f.periodic)
        self.assertTrue(np.all(np.hypot(dx, dy) >= (1 + 0.005) * (f.r[i] + f.r[j]) - 1e-9))

    def test_fraction_080_and_powerlaw(self):
        f = field.field(fraction=0.8, number=800, dist="powerlaw", seed=7)
        self.assertLess(brute_overlaps(f), 0.0)
        self.assertAlmostEqual(f.fraction, 0.8, places=10)

    def test_box_filled(self):
        f = field.field(fraction=0.7, box=(3000, 2000), seed=8)
        self.assertEqual(f.box, (3000.0, 2000.0))
        a = np.pi * f.r ** 2
        # the first floes whose area reaches 0.7 of the box (in drawing order, before sorting)
        self.assertGreaterEqual(f.fraction, 0.7)
        self.assertLess(f.fraction - a.max() / 6e6, 0.7)
        self.assertLess(brute_overlaps(f), 0.0)

    def test_thickness_and_walls(self):
        f = field.field(fraction=0.7, number=500, thickness=(0.5, 2.0), wall_width=150,
                        seed=9)
        self.assertTrue(np.all((f.h >= 0.5) & (f.h <= 2.0)))
        self.assertGreater(f.h.std(), 0.3)
        lo, hi, inner = f.wall == 1, f.wall == 2, f.wall == 0
        self.assertTrue(np.all(f.x[lo] - f.r[lo] < 150))
        self.assertTrue(np.all(f.x[hi] + f.r[hi] > f.box[0] - 150))
        self.assertTrue(np.all((f.x[inner] - f.r[inner] >= 150)
                               & (f.x[inner] + f.r[inner] <= f.box[0] - 150)))
        self.assertTrue(np.all(np.diff(f.wall) >= 0))  # field, then wall_xlo, then wall_xhi
        np.testing.assert_allclose(f.mass, 917 * np.pi * f.r ** 2 * f.h)

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "below jamming"):
            field.field(fraction=0.9, number=10)
        with self.assertRaisesRegex(ValueError, "wall at xlo: the x direction is periodic"):
            field.field(number=100, periodic=(True, True))
        with self.assertRaisesRegex(ValueError, "too small"):
            field.field(box=(150, 3000))
        with self.assertRaisesRegex(ValueError, "either a number of floes or a box"):
            field.field()


class Files(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.data = os.path.join(self.tmp.name, "field.data")

    def tearDown(self):
        self.tmp.cleanup()

    def build(self, *extra):
        args = ["build", "field", "--number", "400", "--seed", "3", "-o", self.data, *extra]
        with contextlib.redirect_stdout(io.StringIO()) as out:
            rc = main(args)
        self.assertEqual(rc, 0)
        return out.getvalue()

    def test_data_and_include(self):
        out = self.build("--thickness", "0.5,1.5")
        self.assertIn("400 floes", out)
        text = pathlib.Path(self.data).read_text()
        atoms = text.split("Atoms # sphere\n\n")[1].split("\n\nThickness")[0].splitlines()
        a = np.array([line.split() for line in atoms], dtype=float)
        h = np.array([line.split() for line in
                      text.split("Thickness\n\n")[1].strip().splitlines()], dtype=float)
        np.testing.assert_array_equal(h[:, 0], np.arange(1, 401))
        r = a[:, 2] / 2
        # read_data's mass 4/3 pi r^3 density is the floe's rho_i pi r^2 h
        np.testing.assert_allclose(4 / 3 * np.pi * r ** 3 * a[:, 3], 917 * np.pi * r * r * h[:, 1])
        zlo, zhi = map(float, re.search(r"(\S+) (\S+) zlo zhi", text).groups())
        self.assertGreaterEqual(zhi - zlo, 2 * a[:, 2].max())
        inc = pathlib.Path(self.data + ".in").read_text()
        self.assertIn("group walls union wall_xlo wall_xhi", inc)
        self.assertIn("variable field_n equal 400", inc)
        nwall = int(np.sum(a[:, 1] == 2))
        first = 401 - nwall
        self.assertIn(f"group field id 1:{first - 1}\n", inc)

    def test_cli_errors(self):
        for args, msg in ((["--periodic", "z"], "--periodic: x, y, xy or none"),
                          (["--walls", "left"], "--walls: sides are xlo, xhi, ylo, yhi"),
                          (["--thickness", "1,2,3"], "--thickness: H or LO,HI"),
                          (["--walls", "ylo"], "wall at ylo: the y direction is periodic")):
            err = io.StringIO()
            with contextlib.redirect_stderr(err):
                rc = main(["build", "field", "--number", "50", "-o", self.data, *args])
            self.assertEqual(rc, 1)
            self.assertIn(msg, err.getvalue())

    @unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
    def test_lammps_reads_it(self):
        """LAMMPS reads the file with pair ridge and 200 m floes (z extent), finds no contact
        (no overlap, also across the periodic y boundary), the masses rho_i pi r^2 h and the
        thicknesses of the file; neighbor bins with a large skin work (29Sep2021 bins z)."""
        self.build("--thickness", "0.5,1.5")
        run, log = run_deck(self.tmp.name, """variable plugin index no
if "${plugin} == yes" then "plugin load ${so}"
units si
dimension 2
atom_style sphere
boundary f p p
comm_modify vel yes
neighbor 50.0 bin
fix h all property/atom d_thickness
read_data field.data fix h NULL Thickness
include field.data.in
pair_style ridge
pair_coeff * * 2.0e7 0.185 0.4 1.285e6
compute r all pair ridge
compute p all property/atom radius d_thickness
variable mass atom mass
variable mfloe atom 917*PI*c_p[1]^2*c_p[2]
compute m all reduce sum v_mass v_mfloe c_p[2]
thermo_style custom step c_r[4] c_m[1] c_m[2] c_m[3]
run 0
print "NFIELD $(count(field)) NWALL $(count(walls)) CONTACTS $(c_r[4]) MASS $(c_m[1]:%.15g) FLOE $(c_m[2]:%.15g) H $(c_m[3]:%.15g)"
""")
        self.assertEqual(run.returncode, 0, run.stdout[-2000:] + run.stderr[-2000:])
        self.assertNotIn("ERROR", log)
        f = re.search(r"NFIELD (\d+) NWALL (\d+) CONTACTS (\S+) MASS (\S+) FLOE (\S+) H (\S+)",
                      log)
        text = pathlib.Path(self.data).read_text()
        h = np.array([line.split() for line in
                      text.split("Thickness\n\n")[1].strip().splitlines()], dtype=float)
        self.assertEqual(int(f.group(1)) + int(f.group(2)), 400)
        self.assertGreater(int(f.group(2)), 0)
        self.assertEqual(float(f.group(3)), 0.0)
        self.assertAlmostEqual(float(f.group(4)) / float(f.group(5)), 1.0, places=12)
        self.assertAlmostEqual(float(f.group(6)), float(h[:, 1].sum()), places=6)


if __name__ == "__main__":
    unittest.main()
