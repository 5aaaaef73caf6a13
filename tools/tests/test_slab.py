"""3D slab builder: layers, thickness, Archimedes on sphere caps, bonds (also across the periodic
boundary), files LAMMPS reads; a floating slab's draft and heave period in LAMMPS."""

import contextlib
import io
import math
import os
import pathlib
import re
import tempfile
import unittest

import numpy as np

from seaice import slab
from seaice.__main__ import main
from tests.lammps_run import run_deck

SIN60 = math.sqrt(3) / 2
LAYER = math.sqrt(2 / 3)


def pairs_closer_than(s, dist):
    """All pairs (a < b) of centres closer than dist, brute force, minimum image in y when
    the scene is periodic."""
    dx = s.x[:, None] - s.x[None, :]
    dy = s.y[:, None] - s.y[None, :]
    dz = s.z[:, None] - s.z[None, :]
    if s.periodic:
        dy -= s.width * np.round(dy / s.width)
    return {tuple(p) for p in np.argwhere(np.triu(np.sqrt(dx**2 + dy**2 + dz**2) < dist, 1))}


class TestSlab(unittest.TestCase):
    def test_layers_and_thickness(self):
        d = 0.1
        for n in (1, 2, 3, 4, 5, 8):
            h = d + (n - 1) * d * LAYER
            s = slab.slab_floes([(0.0, 2.0, h * 1.03)], 0.8, diameter=d)
            f = s.floes[0]
            self.assertEqual(f["layers"], n)
            self.assertAlmostEqual(f["h"], h, places=12)
            self.assertAlmostEqual(np.ptp(s.z) + d, h, places=12)  # the vertical extent
            self.assertEqual(len(np.unique(np.round(s.z, 9))), n)
            self.assertEqual(f["particles"], n * f["rows"] * f["cols"])
        s = slab.slab_floes([(0, 3, 1.0), (3.2, 3, 0.4)], 1.0, rows=4)
        self.assertAlmostEqual(s.diameter, 0.4 / (1 + 3 * LAYER), places=12)
        self.assertEqual(s.floes[1]["layers"], 4)

    def test_width_and_rows(self):
        d = 0.1
        s = slab.slab_floes([(0, 1, 0.3)], 1.0, diameter=d)
        self.assertEqual(s.floes[0]["rows"], 12)  # even, nearest 1.0 / (d sin60) = 11.5
        self.assertAlmostEqual(s.width, 12 * d * SIN60, places=12)
        self.assertEqual((s.box[2], s.box[3]), (0.0, s.width))
        self.assertTrue(np.all((s.y > 0) & (s.y < s.width)))
        self.assertEqual(slab.slab_floes([(0, 1, 0.3)], 0.1, diameter=d).floes[0]["rows"], 4)
        free = slab.slab_floes([(0, 1, 0.3)], 1.0, diameter=d, periodic=False)
        self.assertEqual(free.floes[0]["rows"], 11)  # extent d + 10 d sin60 (+ 2 d sin60/3)
        self.assertAlmostEqual(free.width, np.ptp(free.y) + d, places=12)
        self.assertTrue(free.box[2] < free.y.min() - d and free.box[3] > free.y.max() + d)

    def test_bonds_are_the_lattice_neighbours(self):
        for periodic in (True, False):
            s = slab.slab_floes([(0, 1.5, 0.35)], 0.7, diameter=0.1, periodic=periodic)
            self.assertEqual(pairs_closer_than(s, 1.01 * s.diameter),
                             {tuple(p) for p in s.bonds})
            self.assertEqual(pairs_closer_than(s, 0.99 * s.diameter), set())
            self.assertEqual(len(s.bonds), len({tuple(p) for p in s.bonds}))

    def test_bond_count_closed_form(self):
        # periodic, n layers of ny rows of m: ny (3m - 2) bonds in each layer (ny (m-1) along
        # rows, 2m - 1 between each of the ny pairs of neighbouring rows, as in 2d); between
        # two layers 3m - 1 per row (3 below each sphere, but 2 at one end of the row and 1 at
        # the other); every interior sphere has the 12 neighbours of a close packing
        for n, ny, m in ((1, 4, 5), (2, 4, 7), (3, 6, 9), (5, 8, 12)):
            x, y, z, pairs = slab.slab_lattice(m, ny, n, 1.0, True)
            layer = z[pairs[:, 0]] == z[pairs[:, 1]]
            self.assertEqual(int(layer.sum()), n * ny * (3 * m - 2), (n, ny, m))
            self.assertEqual(int((~layer).sum()), (n - 1) * ny * (3 * m - 1), (n, ny, m))
            nb = np.bincount(pairs.ravel(), minlength=len(x))
            inner = (x > 2.1) & (x < m - 2.1) & (z > 0.6) & (z < 0.5 + (n - 1) * LAYER - 0.1)
            self.assertTrue(np.all(nb[inner] == 12))

    def test_bonds_across_the_periodic_boundary(self):
        s = slab.slab_floes([(0, 1.5, 0.3)], 0.7, diameter=0.1)
        a, b = s.bonds.T
        raw = np.abs(s.y[a] - s.y[b])
        across = raw > s.width / 2
        self.assertGreater(across.sum(), 0)
        dy = raw[across] - s.width
        dist = np.sqrt((s.x[a] - s.x[b])[across] ** 2 + dy**2 + (s.z[a] - s.z[b])[across] ** 2)
        np.testing.assert_allclose(dist, s.diameter, rtol=1e-12)
        # every sphere then has as many bonds as its copy at the same x, z in another row pair
        nb = np.bincount(s.bonds.ravel(), minlength=len(s.x))
        key = np.round(np.stack([s.x, s.z], 1), 9)
        for k in np.unique(key, axis=0)[:20]:
            sel = np.all(key == k, axis=1)
            self.assertEqual(len(np.unique(nb[sel])), 1)
        free = slab.slab_floes([(0, 1.5, 0.3)], 0.7, diameter=0.1, periodic=False)
        fa, fb = free.bonds.T
        self.assertLess(np.max(np.abs(free.y[fa] - free.y[fb])), 1.01 * free.diameter)

    def test_archimedes_on_sphere_caps(self):
        for poly in (0.0, 0.2):
            s = slab.slab_floes([(0, 1.2, 0.4), (1.3, 1.2, 0.25)], 0.6, diameter=0.08,
                                poly=poly, seed=3, rho_ice=900, rho_water=1020)
            for k, f in enumerate(s.floes, start=1):
                sel = s.floe == k
                r, z = s.radius[sel], s.z[sel]
                depth = np.clip(r - z, 0, 2 * r)  # cap height below z = 0
                cap = np.pi * depth**2 * (3 * r - depth) / 3
                self.assertAlmostEqual(1020 * cap.sum() / (900 * np.sum(4 / 3 * np.pi * r**3)),
                                       1.0, places=9)
                self.assertAlmostEqual(f["draft"], -np.min(z - r), places=12)
                self.assertAlmostEqual(f["mass"], 900 * np.sum(4 / 3 * np.pi * r**3) / f["width"],
                                       places=6)
            if poly:
                self.assertGreater(np.ptp(s.radius), 0.1 * s.diameter)

    def test_gap_to_the_floe_before(self):
        """'+G': the closest two particles of neighbouring floes are G apart (surface to
        surface, across the periodic boundary too), though the staggered ends interleave"""
        for periodic in (True, False):
            s = slab.slab_floes([(0, 2, 0.5), ("+0.002", 2, 0.25)], 0.8, rows=3,
                                periodic=periodic)
            a, b = s.floe == 1, s.floe == 2
            dy = s.y[b][None, :] - s.y[a][:, None]
            if periodic:
                dy -= s.width * np.round(dy / s.width)
            dist = np.sqrt((s.x[b][None, :] - s.x[a][:, None]) ** 2 + dy**2
                           + (s.z[b][None, :] - s.z[a][:, None]) ** 2)
            gap = dist - s.radius[a][:, None] - s.radius[b][None, :]
            self.assertAlmostEqual(gap.min(), 0.002, places=12)
            self.assertLess(s.floes[1]["xlo"], s.floes[0]["xhi"])

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "width must be > 0"):
            slab.slab_floes([(0, 1, 0.3)], 0.0, diameter=0.1)
        with self.assertRaisesRegex(ValueError, "overlap"):
            slab.slab_floes([(0, 1, 0.3), (0.5, 1, 0.3)], 1.0, diameter=0.1)
        with self.assertRaisesRegex(ValueError, "outside the box"):
            slab.slab_floes([(0, 1, 0.3)], 1.0, diameter=0.1, box=(0.1, 2, -1, 1))
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = main(["build", "floes", "--floe", "0,1,0.3", "--diameter", "0.1",
                       "--free-edges", "-o", os.devnull])
        self.assertEqual(rc, 1)
        self.assertIn("--free-edges: only with --width", err.getvalue())


class TestSlabFiles(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.data = os.path.join(self.tmp.name, "slab.data")

    def tearDown(self):
        self.tmp.cleanup()

    def build_cli(self, *extra):
        args = ["--floe", "0,1.2,0.3", "--floe", "+0.01,1.2,0.2", "--diameter", "0.07",
                "--width", "0.6", *extra]
        with contextlib.redirect_stdout(io.StringIO()):
            self.assertEqual(main(["build", "floes", *args, "-o", self.data]), 0)
        return slab.slab_floes([(0, 1.2, 0.3), ("+0.01", 1.2, 0.2)], 0.6, diameter=0.07,
                               periodic="--free-edges" not in extra)

    def test_data_and_include(self):
        s = self.build_cli()
        text = pathlib.Path(self.data).read_text()
        self.assertIn(f"{len(s.x)} atoms\n{len(s.bonds)} bonds\n2 atom types", text)
        self.assertIn(f"0 {s.width:.15g} ylo yhi", text)
        inc = pathlib.Path(self.data + ".in").read_text()
        self.assertNotIn("density/disc", inc)
        self.assertIn("variable periodic_y equal 1", inc)
        edge = sum(len(line.split()) - 3 for line in inc.splitlines()
                   if line.startswith("group edge_left"))
        f = s.floes[0]
        self.assertEqual(edge, f["layers"] * f["rows"])  # one per row of every layer

    @unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
    def test_lammps_floats_it(self):
        """read by LAMMPS in 3d with the bonds across the boundary; fix buoyancy/drag's
        buoyancy balances each floe's weight where the builder put it"""
        for free in (False, True):
            s = self.build_cli(*(["--free-edges"] if free else []))
            run, log = run_deck(self.tmp.name, f"""variable plugin index no
if "${{plugin}} == yes" then "plugin load ${{so}}"
units si
atom_style hybrid sphere bond
boundary f {"f" if free else "p"} f
read_data slab.data
include slab.data.in
bond_style zero
bond_coeff 1 {s.diameter}
compute bl all bond/local dist
variable local index ""
if "${{plugin}} == yes" then "variable local delete" "variable local string 'inputs local'"
compute dmax all reduce max c_bl ${{local}}
compute dmin all reduce min c_bl ${{local}}
thermo_style custom step c_dmin c_dmax
thermo_modify format float %.15g
print "MASS1 $(mass(floe1)) M1 $(v_m1*v_slab_width)"
fix g all gravity 9.81 vector 0 0 -1
fix water all buoyancy/drag side rho_water ${{rho_water}}
run 0
print "FZ1 $(fcm(floe1,z)) FZ2 $(fcm(floe2,z))"
""")
            self.assertEqual(run.returncode, 0, run.stdout[-2000:] + run.stderr[-2000:])
            self.assertRegex(log, rf"\n\s*{len(s.bonds)} bonds\n")
            # every bond, also those across y = 0 / W, is one diameter long in LAMMPS
            m = re.search(r"\n\s*0\s+(\S+)\s+(\S+)\s*\n", log)
            self.assertAlmostEqual(float(m.group(1)) / s.diameter, 1, places=9)
            self.assertAlmostEqual(float(m.group(2)) / s.diameter, 1, places=9)
            m = re.search(r"MASS1 ([-+.e0-9]+) M1 ([-+.e0-9]+)", log)
            self.assertAlmostEqual(float(m.group(1)) / float(m.group(2)), 1.0, places=6)
            m = re.search(r"FZ1 ([-+.e0-9]+) FZ2 ([-+.e0-9]+)", log)
            for k in (0, 1):
                weight = 9.81 * s.floes[k]["mass"] * s.floes[k]["width"]
                self.assertLess(abs(float(m.group(k + 1))), 1e-6 * weight)

    @unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
    def test_lammps_heave_period(self):
        """a slab lifted 1 mm and let go heaves about its draft with the period
        2 pi sqrt(M / (rho_w g A_w)), A_w the spheres' waterplane area (no drag: undamped).
        One rigid body without rotation (a slab periodic in y cannot roll; as a free rigid
        body it rolls at 0.09 rad/s and its period is 2% off)"""
        if os.environ.get("SEAICE_PLUGIN"):
            self.skipTest("fix rigid/nve: the 4Feb2025 build has no RIGID package")
        s = self.build_cli()
        sel = s.floe == 1
        k = slab.heave_stiffness(s.z[sel], s.radius[sel], s.rho_water)
        mass = s.floes[0]["mass"] * s.floes[0]["width"]
        period = 2 * math.pi * math.sqrt(mass / k)
        dt = period / 400
        run, log = run_deck(self.tmp.name, f"""variable plugin index no
if "${{plugin}} == yes" then "plugin load ${{so}}"
units si
atom_style hybrid sphere bond
boundary f p f
read_data slab.data
include slab.data.in
bond_style zero
bond_coeff 1 {s.diameter}
delete_atoms group floe2 bond yes
displace_atoms all move 0 0 0.001 units box
fix g all gravity 9.81 vector 0 0 -1
fix water all buoyancy/drag side rho_water ${{rho_water}} drag 0
fix body all rigid/nve single torque * off off off
variable z equal xcm(all,z)
thermo_style custom step v_z
fix zt all print 1 "Z ${{z}}" screen no file z.txt
timestep {dt}
run 1200
""")
        self.assertEqual(run.returncode, 0, run.stdout[-2000:] + run.stderr[-2000:])
        z = np.loadtxt(os.path.join(self.tmp.name, "z.txt"), comments="#", usecols=1)
        z -= 0.5 * (z.max() + z.min())
        up = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
        t = (up + z[up] / (z[up] - z[up + 1])) * dt  # upward zero crossings, interpolated
        measured = np.mean(np.diff(t))
        self.assertGreaterEqual(len(t), 2)
        self.assertAlmostEqual(measured / period, 1.0, delta=2e-3)
        # the continuum slab's 2 pi sqrt(rho_i h / (rho_w g)) holds to the packing: reported
        h = s.floes[0]["h"]
        continuum = 2 * math.pi * math.sqrt(s.rho_ice * h / (s.rho_water * 9.81))
        print(f"\nheave period {measured:.5f} s, discrete closed form {period:.5f} s, "
              f"continuum slab {continuum:.5f} s")


if __name__ == "__main__":
    unittest.main()
