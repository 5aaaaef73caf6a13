"""Floe builder: lattice, thickness, Archimedes, bond counts, files LAMMPS reads."""

import contextlib
import io
import math
import os
import pathlib
import re
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import build
from seaice.__main__ import main
from tests.lammps_run import run_deck

SIN60 = math.sqrt(3) / 2


def disk_draft(r, ratio):
    """Draft of one floating disk of density ratio rho_i/rho_w, from the segment angle:
    theta - sin(theta) = 2 pi ratio, draft = r (1 - cos(theta/2)) (Newton's method)."""
    theta = math.pi
    for _ in range(100):
        theta -= (theta - math.sin(theta) - 2 * math.pi * ratio) / (1 - math.cos(theta))
    return r * (1 - math.cos(theta / 2))


class TestFloe(unittest.TestCase):
    def test_rows_and_thickness(self):
        d = 0.2
        for rows in (1, 2, 3, 7):
            h = d + (rows - 1) * d * SIN60
            s = build.side_floes([(0.0, 10.0, h * 1.02)], diameter=d, ends="lattice")
            f = s.floes[0]
            self.assertEqual(f["rows"], rows)
            self.assertAlmostEqual(f["h"], h, places=12)
            # the real thickness is the vertical extent of the particles
            self.assertAlmostEqual(np.ptp(s.y) + d, h, places=12)
            self.assertEqual(len(np.unique(np.round(s.y, 9))), rows)
            self.assertEqual(f["particles"], rows * f["cols"])

    def test_rows_option_sets_diameter_from_thinnest(self):
        s = build.side_floes([(0, 5, 1.0), (6, 5, 0.5)], rows=4)
        self.assertAlmostEqual(s.diameter, 0.5 / (1 + 3 * SIN60), places=12)
        self.assertEqual(s.floes[1]["rows"], 4)
        self.assertAlmostEqual(s.floes[1]["h"], 0.5, places=12)

    def test_lattice_spacing(self):
        d = 0.3
        s = build.side_floes([(1.0, 6.0, 1.0)], diameter=d, ends="lattice")
        a, b = s.bonds.T
        dist = np.hypot(s.x[a] - s.x[b], s.y[a] - s.y[b])
        np.testing.assert_allclose(dist, d, rtol=1e-12)
        # every pair of centres closer than 1.01 d is bonded, no other
        dx = s.x[:, None] - s.x[None, :]
        dy = s.y[:, None] - s.y[None, :]
        close = np.argwhere(np.triu(np.hypot(dx, dy) < 1.01 * d, 1))
        self.assertEqual({tuple(p) for p in close}, {tuple(sorted(p)) for p in s.bonds})
        self.assertAlmostEqual(s.floes[0]["xlo"], 1.0, places=12)

    def test_bond_count_closed_form(self):
        # n rows of m: n(m-1) bonds along rows, 2m-1 between each pair of adjacent rows
        for n, m in ((1, 1), (1, 5), (2, 1), (2, 4), (3, 3), (6, 11)):
            x, y, pairs = build.hex_floe(n, m, 1.0)
            self.assertEqual(len(pairs), 3 * m * n - 2 * m - 2 * n + 1, (n, m))
            self.assertEqual(len({tuple(sorted(p)) for p in pairs}), len(pairs))

    def test_no_bonds_between_floes(self):
        for ends, extra in (("lattice", lambda n: 0), ("flat", lambda n: 3 * n - 2)):
            s = build.side_floes([(0, 4, 0.6), (4.3, 4, 0.6), (9, 3, 1.0)], diameter=0.2,
                                 ends=ends)
            self.assertTrue(np.all(s.floe[s.bonds[:, 0]] == s.floe[s.bonds[:, 1]]))
            total = sum(3 * f["rows"] * f["cols"] - 2 * f["rows"] - 2 * f["cols"] + 1
                        + extra(f["rows"]) for f in s.floes)
            self.assertEqual(len(s.bonds), total)

    def test_flat_ends(self):
        """every row reaches both end lines; end disks of radius d/4 touch their row neighbour,
        overlap nothing, and are bonded (type 2) to it and to the rows above and below"""
        for rows, d in ((2, 0.2), (3, 0.183), (5, 0.112), (8, 0.071)):
            h = d + (rows - 1) * d * SIN60
            s = build.side_floes([(0.0, 5.0, h)], diameter=d)
            f = s.floes[0]
            self.assertEqual(f["particles"], rows * f["cols"] + rows)
            rounded = np.round(s.y, 9)
            for y in np.unique(rounded):
                row = rounded == y
                self.assertAlmostEqual(np.min(s.x[row] - s.radius[row]), f["xlo"], places=12)
                self.assertAlmostEqual(np.max(s.x[row] + s.radius[row]), f["xhi"], places=12)
            gap = np.hypot(s.x[:, None] - s.x[None, :], s.y[:, None] - s.y[None, :]) \
                - s.radius[:, None] - s.radius[None, :]
            np.fill_diagonal(gap, np.inf)
            self.assertGreater(gap.min(), -1e-12)
            small = np.flatnonzero(s.radius < 0.3 * d)
            self.assertEqual(len(small), rows)
            np.testing.assert_allclose(s.radius[small], d / 4)
            self.assertTrue(np.all(np.sort(gap[small], axis=1)[:, 0] < 1e-12))  # touching
            two = s.bonds[s.bond_types == 2]
            self.assertEqual(len(two), 3 * rows - 2)
            self.assertTrue(np.all(np.isin(two, small).any(axis=1)))
            self.assertFalse(np.any(np.isin(s.bonds[s.bond_types == 1], small)))
            lattice = build.side_floes([(0.0, 5.0, h)], diameter=d, ends="lattice")
            self.assertTrue(np.all(lattice.bond_types == 1))
            self.assertTrue(np.all(lattice.radius == d / 2))
        with self.assertRaisesRegex(ValueError, "ends must be 'flat' or 'lattice'"):
            build.side_floes([(0, 1, 1)], diameter=0.2, ends="round")

    def test_floe_after_previous(self):
        """x0 = '+G' puts a floe's left end G beyond the right end of the floe before it"""
        s = build.side_floes([(0, 4.1, 1.0), ("+0.05", 3, 0.5)], diameter=0.2)
        self.assertAlmostEqual(s.floes[1]["xlo"] - s.floes[0]["xhi"], 0.05, places=12)
        with self.assertRaisesRegex(ValueError, "floe 1"):
            build.side_floes([("+0.1", 4, 1.0)], diameter=0.2)
        with self.assertRaisesRegex(ValueError, "G >= 0"):
            build.side_floes([(0, 4, 1.0), ("+-0.1", 4, 1.0)], diameter=0.2)

    def test_archimedes(self):
        rho_i, rho_w = 917.0, 1025.0
        for poly in (0.0, 0.2):
            s = build.side_floes([(0, 5, 0.8), (6, 3, 0.4)], diameter=0.17, poly=poly, seed=3,
                                 rho_ice=rho_i, rho_water=rho_w)
            for k, f in enumerate(s.floes, start=1):
                sel = s.floe == k
                r, y = s.radius[sel], s.y[sel]
                # segment area below y = 0 from the chord, independently of submerged_area
                s_depth = np.clip(r - y, 0, 2 * r)
                half = np.arccos(np.clip((r - s_depth) / r, -1, 1))
                seg = r * r * (half - np.sin(half) * np.cos(half))
                weight = rho_i * np.sum(np.pi * r * r)
                self.assertAlmostEqual(rho_w * np.sum(seg) / weight, 1.0, delta=1e-9)
                self.assertAlmostEqual(f["mass"], weight, places=6)
                self.assertAlmostEqual(f["draft"], -np.min(y - r), places=12)
                self.assertAlmostEqual(f["freeboard"], np.max(y + r), places=12)

    def test_single_disk_draft(self):
        r = 0.35
        for rho_i in (200.0, 512.5, 917.0):
            s = build.side_floes([(0, 0.1, 0.1)], diameter=2 * r, rho_ice=rho_i)
            self.assertEqual(len(s.x), 1)
            self.assertAlmostEqual(s.floes[0]["draft"], disk_draft(r, rho_i / 1025.0), places=9)
        self.assertAlmostEqual(disk_draft(r, 0.5), r, places=12)  # half density: half under

    def test_polydispersity(self):
        d, p = 0.2, 0.25
        s = build.side_floes([(0, 8, 1.0)], diameter=d, poly=p, seed=1, ends="lattice")
        self.assertTrue(np.all(s.radius >= d / 2 * (1 - p)) and np.all(s.radius <= d / 2 * (1 + p)))
        self.assertGreater(np.ptp(s.radius), d / 2 * p)
        again = build.side_floes([(0, 8, 1.0)], diameter=d, poly=p, seed=1, ends="lattice")
        np.testing.assert_array_equal(s.radius, again.radius)

    def test_edges(self):
        s = build.side_floes([(0, 4, 1.0), (5, 4, 1.0)], diameter=0.25)
        n = s.floes[0]["rows"]
        left, right = s.edge("left"), s.edge("right")
        self.assertEqual(len(left), n)
        self.assertEqual(len(right), n)
        self.assertTrue(np.all(s.floe[left] == 1) and np.all(s.floe[right] == 2))
        self.assertEqual(len(np.unique(np.round(s.y[left], 9))), n)  # one per row

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "sinks"):
            build.side_floes([(0, 1, 1)], diameter=0.2, rho_ice=1100)
        with self.assertRaisesRegex(ValueError, "either"):
            build.side_floes([(0, 1, 1)])
        with self.assertRaisesRegex(ValueError, "floes 1 and 2 overlap"):
            build.side_floes([(0, 4, 1), (3.5, 4, 1)], diameter=0.2)
        with self.assertRaisesRegex(ValueError, "outside the box"):
            build.side_floes([(0, 1, 1)], diameter=0.2, box=(0.5, 2, -1, 1))


def _read_data(path):
    text = pathlib.Path(path).read_text()
    atoms = re.search(r"Atoms # hybrid\n\n(.*?)\n\n", text, re.S).group(1).splitlines()
    bonds = re.search(r"Bonds\n\n(.*)", text, re.S).group(1).split("\n")
    return text, [l.split() for l in atoms], [l.split() for l in bonds if l]


class TestFiles(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.data = os.path.join(self.tmp.name, "scene.data")

    def tearDown(self):
        self.tmp.cleanup()

    def build_cli(self):
        with contextlib.redirect_stdout(io.StringIO()):
            rc = main(["build", "floes", "--floe", "-4,3.9,0.6", "--floe", "0.1,3.9,0.4",
                       "--diameter", "0.2", "-o", self.data])
        self.assertEqual(rc, 0)
        return build.side_floes([(-4, 3.9, 0.6), (0.1, 3.9, 0.4)], diameter=0.2)

    def test_data_file(self):
        s = self.build_cli()
        text, atoms, bonds = _read_data(self.data)
        self.assertIn(f"{len(s.x)} atoms\n{len(s.bonds)} bonds\n2 atom types\n2 bond types", text)
        self.assertEqual(len(atoms), len(s.x))
        self.assertEqual(len(bonds), len(s.bonds))
        np.testing.assert_array_equal(np.array(bonds, dtype=int)[:, 1], s.bond_types)
        a = np.array(atoms, dtype=float)
        np.testing.assert_allclose(a[:, 2], s.x)
        np.testing.assert_allclose(a[:, 5], 2 * s.radius)
        np.testing.assert_array_equal(a[:, 7], s.floe)   # molecule = floe
        np.testing.assert_array_equal(a[:, 1], s.floe)   # type = floe
        self.assertTrue(np.all(a[:, 6] == 917))

    def test_include_file(self):
        self.build_cli()
        inc = pathlib.Path(self.data + ".in").read_text()
        self.assertIn("set group all density/disc 917", inc)
        self.assertIn("group floe2 molecule 2", inc)
        h1 = float(re.search(r"variable h1 equal (\S+)", inc).group(1))
        self.assertAlmostEqual(h1, 0.2 + 2 * 0.2 * SIN60, places=12)
        ids = re.search(r"group edge_left id (.*)", inc).group(1).split()
        self.assertEqual(len(ids), 3)  # one per row, not contiguous
        self.assertEqual(build._group_lines("g", [1, 2, 3, 7, 9, 10]), ["group g id 1:3 7 9:10"])
        back = build.read_include(self.data + ".in")
        self.assertEqual(back["h1"], h1)
        self.assertEqual(back["nfloes"], 2)
        self.assertEqual(back["nbondtypes"], 2)

    def test_cli_errors(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = main(["build", "floes", "--floe", "-4,3.9", "--diameter", "0.2",
                       "-o", self.data])
        self.assertEqual(rc, 1)
        self.assertIn("--floe X0,LENGTH,H: expected 3 comma-separated numbers, got '-4,3.9'",
                      err.getvalue())

    @unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
    def test_lammps_reads_and_floats_it(self):
        s = self.build_cli()
        run, log = run_deck(self.tmp.name, """variable plugin index no
if "${plugin} == yes" then "plugin load ${so}"
units si
dimension 2
atom_style hybrid sphere bond
boundary f f p
read_data scene.data
include scene.data.in
bond_style zero
bond_coeff *
print "NLEFT $(count(edge_left)) NRIGHT $(count(edge_right))"
print "MASS1 $(mass(floe1)) M1 ${m1}"
fix g all gravity 9.81 vector 0 -1 0
fix water all buoyancy/drag side rho_water ${rho_water}
run 0
print "FY1 $(fcm(floe1,y)) FY2 $(fcm(floe2,y))"
""")
        self.assertEqual(run.returncode, 0, run.stdout[-2000:] + run.stderr[-2000:])
        self.assertNotIn("ERROR", log)
        self.assertRegex(log, rf"\n\s*{len(s.x)} atoms\n")
        self.assertRegex(log, rf"\n\s*{len(s.bonds)} bonds\n")
        m = re.search(r"NLEFT (\d+) NRIGHT (\d+)", log)
        self.assertEqual((int(m.group(1)), int(m.group(2))), (3, 2))
        m = re.search(r"MASS1 ([-+.e0-9]+) M1", log)
        self.assertAlmostEqual(float(m.group(1)) / s.floes[0]["mass"], 1.0, places=5)
        # the SEAICE buoyancy of each floe balances its weight where the builder put it
        m = re.search(r"FY1 ([-+.e0-9]+) FY2 ([-+.e0-9]+)", log)
        for k in (0, 1):
            self.assertLess(abs(float(m.group(k + 1))), 1e-6 * 9.81 * s.floes[k]["mass"])


if __name__ == "__main__":
    unittest.main()
