"""Localisation measures on velocity fields made by hand, where the answer is known."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import analysis, localisation as loc


def lattice(lx, ly, spacing):
    """Points on a square lattice filling [0, lx) x [0, ly), each of area spacing^2."""
    x, y = np.meshgrid(np.arange(0.5, lx / spacing) * spacing,
                       np.arange(0.5, ly / spacing) * spacing)
    x, y = x.ravel(), y.ravel()
    return x, y, np.full(x.shape, spacing * spacing)


class TestStrainRate(unittest.TestCase):
    def test_uniform_simple_shear_is_exact_and_spread_evenly(self):
        # u = rate * y, periodic in x: eps_II = rate, no divergence; every cell carries the same
        rate = 1e-5
        x, y, a = lattice(4000.0, 4000.0, 25.0)
        fld, figs = loc.localisation(x, y, rate * y, 0 * y, a, (4000.0, 4000.0),
                                     periodic=(True, False), cell=100.0)
        # (away from the open edges, where the kernel is cut: 6 kernel widths)
        inner = fld["ice"] & (fld["yc"] > 600) & (fld["yc"] < 3400)
        self.assertTrue(np.allclose(fld["shear"][inner], rate, rtol=1e-6))
        self.assertTrue(np.allclose(fld["div"][inner], 0.0, atol=1e-6 * rate))
        self.assertAlmostEqual(figs["half_share"], 0.5, delta=0.02)

    def test_a_wave_along_the_periodic_axis(self):
        # v = A sin(k x), periodic in x: the Gaussian kernel (s = cell) and the central
        # difference over the cells (dx) give dv/dx = A k cos(k x) exp(-k^2 s^2 / 2)
        # sin(k dx) / (k dx) at the nodes
        lx, ly, cell, amp = 4000.0, 2000.0, 100.0, 1e-3
        k = 2 * math.pi / lx * 2
        x, y, a = lattice(lx, ly, 20.0)
        fld = loc.strain_rate_field(x, y, 0 * x, amp * np.sin(k * x), a, (lx, ly),
                                    periodic=(True, False), cell=cell)
        inner = fld["ice"] & (fld["yc"] > 600) & (fld["yc"] < 1400)
        want = (amp * k * np.cos(k * fld["xc"]) * math.exp(-0.5 * (k * cell) ** 2)
                * math.sin(k * fld["dx"]) / (k * fld["dx"]))
        self.assertTrue(np.allclose(fld["dvdx"][inner], want[inner], atol=1e-3 * amp * k))
        self.assertTrue(np.allclose(fld["dudx"][inner], 0.0, atol=1e-9 * amp * k))

    def test_uniform_compression_is_divergence(self):
        rate = 2e-5
        x, y, a = lattice(3000.0, 3000.0, 25.0)
        fld = loc.strain_rate_field(x, y, -rate * x, 0 * x, a, (3000.0, 3000.0), cell=100.0)
        inner = (fld["xc"] > 600) & (fld["xc"] < 2400) & (fld["yc"] > 600) & (fld["yc"] < 2400)
        self.assertTrue(np.allclose(fld["div"][inner], -rate, rtol=1e-6))
        self.assertTrue(np.allclose(fld["shear"][inner], rate, rtol=1e-6))
        self.assertTrue(np.allclose(fld["total"][inner], math.sqrt(2) * rate, rtol=1e-6))

    def test_a_shear_band_by_hand(self):
        # a band of width w at angle theta through the middle of an open square: across it the
        # velocity along the band rises linearly by du, outside it is uniform (rigid blocks).
        # Half the deformation is in half the band: share f / 2 of the ice (f: the band's share
        # of the area); the band's direction; its width w (1 - f) (the measure's definition)
        lx = ly = 6000.0
        w, du = 400.0, 1.0
        x, y, a = lattice(lx, ly, 20.0)
        for theta in (30.0, -60.0, 0.0):
            t = math.radians(theta)
            tx, ty, nx, ny = math.cos(t), math.sin(t), -math.sin(t), math.cos(t)
            s = (x - lx / 2) * nx + (y - ly / 2) * ny
            along = du * np.clip(s / w, -0.5, 0.5)
            fld, figs = loc.localisation(x, y, along * tx, along * ty, a, (lx, ly), cell=50.0,
                                         width=25.0)
            inband = fld["ice"] & (np.abs((fld["xc"] - lx / 2) * nx
                                          + (fld["yc"] - ly / 2) * ny) < w / 2)
            f = inband.sum() / fld["ice"].sum()
            self.assertAlmostEqual(figs["half_share"], f / 2, delta=0.15 * f / 2, msg=theta)
            self.assertAlmostEqual(figs["band_angle"], theta, delta=2.0, msg=theta)
            self.assertGreater(figs["band_anisotropy"], 0.8, msg=theta)
            self.assertAlmostEqual(figs["band_width"], w * (1 - f), delta=0.15 * w, msg=theta)
            # inside the band the shear rate is du / w
            core = fld["ice"] & (np.abs((fld["xc"] - lx / 2) * nx
                                        + (fld["yc"] - ly / 2) * ny) < w / 4)
            self.assertAlmostEqual(float(np.median(fld["shear"][core])), du / w,
                                   delta=0.03 * du / w, msg=theta)

    def test_a_periodic_band_along_the_periodic_axis(self):
        # a band along x in a field periodic in x
        lx, ly, w = 4000.0, 4000.0, 300.0
        x, y, a = lattice(lx, ly, 20.0)
        along = np.clip((y - 1000.0) / w, -0.5, 0.5)
        fld, figs = loc.localisation(x, y, along, 0 * y, a, (lx, ly), periodic=(True, False),
                                     cell=50.0, width=25.0)
        self.assertAlmostEqual(abs(figs["band_angle"]), 0.0, delta=1.0)
        f = w / ly
        self.assertAlmostEqual(figs["band_width"], w * (1 - f), delta=0.15 * w)

    def test_no_ice_where_no_floes(self):
        x, y, a = lattice(2000.0, 1000.0, 20.0)
        fld = loc.strain_rate_field(x, y, 0 * x, 0 * x, a, (4000.0, 1000.0), cell=100.0)
        self.assertFalse(fld["ice"][:, fld["xc"][0] > 2300].any())
        self.assertTrue(fld["ice"][:, fld["xc"][0] < 1700].all())


class TestFloeStrainRate(unittest.TestCase):
    def test_uniform_fields_are_exact_for_every_floe(self):
        # a linear velocity field is fitted exactly by each floe's neighbours, at the open
        # edges too: simple shear u = rate y (periodic in x) and a pure compression
        rate = 1e-5
        x, y, a = lattice(1000.0, 1000.0, 25.0)
        r = np.sqrt(a / np.pi)
        f = loc.floe_strain_rate(x, y, rate * y, 0 * y, r, (1000.0, 1000.0), (True, False))
        self.assertTrue(np.allclose(f["shear"], rate, rtol=1e-9))
        self.assertTrue(np.allclose(f["div"], 0.0, atol=1e-9 * rate))
        # rims within 10 m: the 8 around a floe, 5 at the open edges
        self.assertEqual(int(f["neighbours"].min()), 5)
        self.assertEqual(int(f["neighbours"].max()), 8)
        f = loc.floe_strain_rate(x, y, -rate * x, -rate * y, r, (1000.0, 1000.0))
        self.assertTrue(np.allclose(f["div"], -2 * rate, rtol=1e-9))
        self.assertTrue(np.allclose(f["shear"], 0.0, atol=1e-9 * rate))

    def test_a_floe_with_fewer_than_three_neighbours_has_no_rate(self):
        # floe 0 alone; floe 1 has three neighbours (a fit: u = x, v = y gives div 2); floes 2,
        # 3, 4 each see only floe 1; with floe 4 gone, floe 1 has two and no rate either
        x = np.array([0.0, 500.0, 530.0, 500.0, 470.0])
        y = np.array([0.0, 500.0, 500.0, 530.0, 500.0])
        f = loc.floe_strain_rate(x, y, x, y, np.full(5, 12.0), (1000.0, 1000.0), gap=10.0)
        self.assertEqual(list(f["neighbours"]), [0, 3, 1, 1, 1])
        self.assertAlmostEqual(f["div"][1], 2.0)
        self.assertTrue(np.isnan(f["total"][[0, 2, 3, 4]]).all())
        f = loc.floe_strain_rate(x[:4], y[:4], x[:4], y[:4], np.full(4, 12.0), (1000.0, 1000.0))
        self.assertTrue(np.isnan(f["total"]).all())

    def test_half_share_over_floes_of_unequal_area(self):
        # rates 3, 1, 1 on areas 1, 1, 2: rate times area 3 + 1 + 2, half of it on the first
        # floe, a quarter of the area
        self.assertAlmostEqual(loc.half_share([3.0, 1.0, 1.0], [True] * 3, [1.0, 1.0, 2.0]), 0.25)
        self.assertAlmostEqual(loc.half_share([1.0, 1.0], [True, True], [1.0, 3.0]), 0.5)

    def test_a_band_narrower_than_the_grid_cells_is_resolved(self):
        # a shear band of w = 120 m in a field of 20 m floes, at three angles: per floe, from
        # the touching neighbours, the half share f / 2 and the width w (1 - f) (the measure's
        # definition, within 15%); the 200 m grid cells smear it to more than twice that width
        lx = ly = 1200.0
        w = 120.0
        x, y, a = lattice(lx, ly, 20.0)
        r = np.sqrt(a / np.pi)
        for theta in (30.0, -60.0, 0.0):
            t = math.radians(theta)
            tx, ty, nx, ny = math.cos(t), math.sin(t), -math.sin(t), math.cos(t)
            s = (x - lx / 2) * nx + (y - ly / 2) * ny
            along = np.clip(s / w, -0.5, 0.5)
            f = float(np.mean(np.abs(s) < w / 2))
            fld, figs = loc.floe_localisation(x, y, along * tx, along * ty, r, (lx, ly), gap=5.0,
                                              spacing=10.0)
            self.assertAlmostEqual(figs["half_share"], f / 2, delta=0.1 * f / 2, msg=theta)
            self.assertAlmostEqual(figs["band_angle"], theta, delta=1.0, msg=theta)
            self.assertAlmostEqual(figs["band_width"], w * (1 - f), delta=0.15 * w, msg=theta)
            inside = np.abs(s) < w / 2 - 20.0
            self.assertTrue(np.allclose(fld["floes"]["shear"][inside], 1.0 / w, rtol=1e-9))
            _, grid = loc.localisation(x, y, along * tx, along * ty, a, (lx, ly), cell=200.0,
                                       width=100.0)
            self.assertGreater(grid["band_width"], 2.0 * w, msg=theta)

    def test_raster_takes_the_covering_floe(self):
        fld = loc.floe_raster([50.0, 150.0], [50.0, 50.0], [30.0, 60.0], [1.0, 2.0],
                              (200.0, 100.0), spacing=10.0)
        self.assertEqual(fld["total"][5, 5], 1.0)  # node (55, 55): the first floe
        self.assertEqual(fld["total"][5, 12], 2.0)  # (125, 55): inside both, nearer the second
        self.assertFalse(fld["ice"][0, 0])


class TestRecord(unittest.TestCase):
    def test_frames_of_a_band_sheared_by_hand(self):
        # three frames, 0.02 of strain apart, of a field periodic in y whose floes in a band
        # x in [1800, 2200] shear along y (the rest rigid): a band along y, half share f / 2
        lx, ly, w = 4000.0, 4000.0, 400.0
        x, y, a = lattice(lx, ly, 25.0)
        r = np.sqrt(a / np.pi)
        ids = np.arange(1, len(x) + 1, dtype=float)
        disp = 10.0 * np.clip((x - 2000.0) / w, -0.5, 0.5)
        frames = [(n, dict(id=ids, xu=x.copy(), yu=y + n * disp, radius=r)) for n in range(3)]
        rec, (fld, _) = loc.run_record(frames, [0.0, 0.02, 0.04], (None, ly), cell=50.0,
                                       window=0.02, start=0.0)
        self.assertEqual(len(rec["strain"]), 2)
        s = loc.summary(rec)
        f = w / lx
        self.assertAlmostEqual(s["half_share"], f / 2, delta=0.2 * f / 2)
        self.assertAlmostEqual(abs(s["band_angle"]), 90.0, delta=2.0)
        self.assertAlmostEqual(s["band_width"], w * (1 - f), delta=0.2 * w)
        self.assertEqual(loc.summary({"strain": []})["windows"], 0)
        # per floe: the same band
        rec, (fld, _) = loc.run_record(frames, [0.0, 0.02, 0.04], (None, ly), window=0.02,
                                       start=0.0, gap=5.0, spacing=12.5)
        s = loc.summary(rec)
        self.assertAlmostEqual(s["half_share"], f / 2, delta=0.1 * f / 2)
        self.assertAlmostEqual(abs(s["band_angle"]), 90.0, delta=1.0)
        self.assertAlmostEqual(s["band_width"], w * (1 - f), delta=0.15 * w)
        # the mean deformation per unit imposed strain: 10 m over the band's 400 m per 0.02,
        # on f of the ice: 1.25 f
        self.assertAlmostEqual(s["mean_total"], 10.0 / w / 0.02 * f, delta=0.2 * 1.25 * f)


class TestThickness(unittest.TestCase):
    def test_g_of_h_is_area_weighted_and_normalised(self):
        h = np.array([1.0, 1.0, 2.0, 3.0])
        r = np.array([1.0, 1.0, 2.0, 1.0])
        edges = np.array([0.5, 1.5, 2.5, 3.5])
        g = loc.thickness_distribution(h, r, edges)
        self.assertTrue(np.allclose(g, np.array([2.0, 4.0, 1.0]) / 7.0))
        self.assertAlmostEqual(float(np.sum(g * np.diff(edges))), 1.0)
        self.assertAlmostEqual(loc.ridged_fraction(h, r, np.ones(4)), 5.0 / 7.0)


class TestDrops(unittest.TestCase):
    def test_sizes_and_relative_sizes(self):
        y = np.array([1.0, 2.0, 1.0, 1.5, 1.4, 3.0, 1.5, 1.0])
        d = analysis.stress_drop_sizes(y, 0.1)
        self.assertTrue(np.allclose(d, [[2.0, 1.0], [3.0, 2.0]]))
        self.assertTrue(np.allclose(analysis.stress_drops(y, 0.1), [0.5, 2.0 / 3.0]))
        self.assertEqual(analysis.stress_drop_sizes([1.0, 2.0], 0.1).shape, (0, 2))
        f = analysis.drop_figures(d)
        self.assertEqual(f["drops"], 2)
        self.assertAlmostEqual(f["drop_pa_median"], 1.5)
        self.assertAlmostEqual(f["drop_pa_q25"], 1.25)
        self.assertAlmostEqual(f["drop_pa_q75"], 1.75)
        self.assertAlmostEqual(f["drop_pa_max"], 2.0)
        self.assertEqual(analysis.drop_figures(np.zeros((0, 2)))["drop_pa_max"], 0.0)


if __name__ == "__main__":
    unittest.main()
