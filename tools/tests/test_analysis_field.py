"""Tests of the plan-view analysis functions (contacts, overlap area, stress drops, heat
localisation, orientation tensor) against closed forms."""

import math
import unittest

import numpy as np

from seaice import analysis


class Lens(unittest.TestCase):
    def test_closed_forms(self):
        # apart, touching, one inside the other, equal disks at d = r (lens of two r = 1
        # circles at distance 1: 2 pi/3 - sqrt(3)/2)
        a = analysis.lens_area([3.0, 2.0, 0.5, 1.0], [1.0, 1.0, 2.0, 1.0], [1.0, 1.0, 1.0, 1.0])
        np.testing.assert_allclose(a, [0, 0, np.pi, 2 * np.pi / 3 - math.sqrt(3) / 2],
                                   atol=1e-12)

    def test_against_grid_count(self):
        g = np.linspace(-2, 4, 2001)
        gx, gy = np.meshgrid(g, g)
        inside = (np.hypot(gx, gy) < 1.5) & (np.hypot(gx - 2.0, gy) < 1.0)
        self.assertAlmostEqual(float(analysis.lens_area(2.0, 1.5, 1.0)),
                               inside.sum() * (g[1] - g[0]) ** 2, delta=0.002)


class Contacts(unittest.TestCase):
    def test_periodic_image_and_fraction(self):
        # two unit disks 1.5 apart across the periodic y boundary (period 10), one far away
        x, y, r = [0.0, 0.0, 5.0], [0.25, 8.75, 5.0], [1.0, 1.0, 1.0]
        i, j, dx, dy = analysis.contacts(x, y, r, (None, 10.0))
        self.assertEqual(list(zip(i, j)), [(0, 1)])
        self.assertAlmostEqual(float(np.hypot(dx, dy)[0]), 1.5)
        self.assertEqual(len(analysis.contacts(x, y, r)[0]), 0)  # not periodic: apart
        lens = float(analysis.lens_area(1.5, 1.0, 1.0))
        self.assertAlmostEqual(analysis.overlap_fraction(x, y, r, (None, 10.0)),
                               lens / (3 * np.pi))


class Drops(unittest.TestCase):
    def test_stick_slip(self):
        y = [1, 2, 3, 2.4, 2.0, 3, 4, 3.9, 5, 1, 2]
        d = analysis.stress_drops(y, 0.1)
        np.testing.assert_allclose(d, [1 / 3, 0.8])  # 3 -> 2 and 5 -> 1; 4 -> 3.9 too small
        self.assertEqual(len(analysis.stress_drops(np.arange(10.0))), 0)


class Localisation(unittest.TestCase):
    def test_top_share(self):
        self.assertAlmostEqual(analysis.top_share(np.ones(100)), 0.1)
        self.assertAlmostEqual(analysis.top_share(np.r_[np.zeros(99), 5.0]), 1.0)
        self.assertTrue(math.isnan(analysis.top_share(np.zeros(5))))


class Orientation(unittest.TestCase):
    def test_axis_and_anisotropy(self):
        q, angle, an = analysis.orientation_tensor([1, -1, 2], [1, -1, 2])
        self.assertAlmostEqual(angle, 45.0)
        self.assertAlmostEqual(an, 1.0)
        np.testing.assert_allclose(q, [[0.5, 0.5], [0.5, 0.5]])
        t = np.linspace(0, np.pi, 360, endpoint=False)
        _, _, an = analysis.orientation_tensor(np.cos(t), np.sin(t))
        self.assertAlmostEqual(an, 0.0, places=12)
        _, angle, _ = analysis.orientation_tensor([1, 1], [-1.0001, -0.9999])
        self.assertAlmostEqual(angle, -45.0, places=2)
        _, angle, _ = analysis.orientation_tensor([0.0], [1.0])
        self.assertAlmostEqual(angle, 90.0)


if __name__ == "__main__":
    unittest.main()


class ContactFlags(unittest.TestCase):
    def setUp(self):
        self.final = {"id": np.array([3, 1, 2]), "x": np.array([0.0, 1.0, 5.0]),
                      "y": np.array([0.5, 9.5, 5.0])}
        self.pairs = np.array([[3, 1], [1, 2]])

    def test_zip_and_periodic_vector(self):
        flags = np.array([[1, 0.2, 1.5], [0, 0, 6.0]])
        i, j, dx, dy, failed = analysis.contact_flags(self.final, self.pairs, flags,
                                                      (None, 10.0))
        np.testing.assert_array_equal(i, [0, 1])
        np.testing.assert_array_equal(j, [1, 2])
        np.testing.assert_allclose(dx, [1.0, 4.0])
        np.testing.assert_allclose(dy, [-1.0, -4.5])  # 0.5 -> 9.5 across the period
        np.testing.assert_array_equal(failed, [1, 0])

    def test_fewer_flags_matched_by_distance(self):
        d = math.hypot(4.0, 4.5)
        flags = np.array([[1, 0.3, d]])  # only the second pair listed
        *_, failed = analysis.contact_flags(self.final, self.pairs, flags, (None, 10.0))
        self.assertTrue(math.isnan(failed[0]))
        self.assertEqual(failed[1], 1)


class ReadLocal(unittest.TestCase):
    def test_last_frame(self):
        import tempfile
        with tempfile.NamedTemporaryFile("w", suffix=".dump", delete=False) as f:
            for step, rows in ((0, ["1 2"]), (5, ["3 4", "5 6"])):
                f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{len(rows)}\n"
                        "ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ENTRIES c_a c_b\n")
                f.write("\n".join(rows) + "\n")
        from seaice import lammpsio
        np.testing.assert_array_equal(lammpsio.read_local(f.name), [[3, 4], [5, 6]])
        np.testing.assert_array_equal(lammpsio.read_local_all(f.name), [[1, 2], [3, 4], [5, 6]])
        import os
        os.unlink(f.name)


class RunsAndRows(unittest.TestCase):
    def test_find_runs_and_write_rows(self):
        import os
        import tempfile
        from seaice import lammpsio, sweep
        with tempfile.TemporaryDirectory() as d:
            for sub, name in (("", "k1.285e6"), ("", "k0"), ("g.runs/kic=128500.0", "run")):
                os.makedirs(os.path.join(d, sub), exist_ok=True)
                open(os.path.join(d, sub, f"stress_{name}.dat"), "w").close()
            self.assertEqual([(k, n) for k, _, n in sweep.find_runs([d])],
                             [(0.0, "k0"), (1.285e6, "k1.285e6")])  # sub-folders not searched
            self.assertEqual([(k, n) for k, _, n in sweep.find_runs([os.path.join(d, "g.runs")])],
                             [(128500.0, "run")])
            open(os.path.join(d, "stress_bad.dat"), "w").close()
            with self.assertRaisesRegex(ValueError, "no kic in the name"):
                sweep.find_runs([d])
            path = os.path.join(d, "t.csv")
            lammpsio.write_rows(path, [{"a": 1, "b": 2}, {"a": 3, "c": 4}])
            t = lammpsio.read_csv(path)
            self.assertEqual(list(t), ["a", "b", "c"])
            np.testing.assert_array_equal(t["a"], [1, 3])


class ExampleMain(unittest.TestCase):
    def test_modes(self):
        import contextlib
        import io
        import json
        import os
        import tempfile
        from seaice import lammpsio, sweep
        with tempfile.TemporaryDirectory() as d:
            for name in ("k0", "k2"):
                open(os.path.join(d, f"stress_{name}.dat"), "w").close()
            figs = lambda k, folder, name: ({"kic": k, "name": name},)  # noqa: E731
            seen = {}

            def plots(runs, prefix):
                seen["plots"] = (len(runs), prefix)
                return [prefix + "a.png"]
            out = io.StringIO()
            csv_path = os.path.join(d, "f.csv")
            with contextlib.redirect_stdout(out):
                self.assertEqual(sweep.example_main([d, "--json"], figs, None, plots, csv_path,
                                                    "in.x"), 0)
                self.assertEqual(sweep.example_main([d, "--check"], figs, lambda r: 7, plots,
                                                    csv_path, "in.x"), 7)
                self.assertEqual(sweep.example_main([d, "--prefix", "p_"], figs, None, plots,
                                                    csv_path, "in.x"), 0)
                self.assertEqual(sweep.example_main([os.path.join(d, "none")], figs, None,
                                                    plots, csv_path, "in.x"), 1)
            self.assertEqual(json.loads(out.getvalue().split("}")[0] + "}"),
                             {"kic": 0.0, "name": "k0"})
            self.assertEqual(seen["plots"], (2, "p_"))
            np.testing.assert_array_equal(lammpsio.read_csv(csv_path)["kic"], [0, 2])
            self.assertIn("run in.x first", out.getvalue())


class FailedFraction(unittest.TestCase):
    def test_nan_without_contacts(self):
        np.testing.assert_array_equal(
            analysis.failed_fraction(np.array([1.0, 0.0, 3.0]), np.array([2.0, 0.0, 4.0])),
            [0.5, np.nan, 0.75])


class FinalState(unittest.TestCase):
    def test_last_frame_heat_and_contacts(self):
        import os
        import tempfile
        from seaice import snapshot
        head = "ITEM: BOX BOUNDS pp pp pp\n0 1\n0 10\n0 1\n"
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "final_k1.dump"), "w") as f:
                for step, q1 in ((0, (9, 9, 9)), (5, (1, 2, 3))):  # the last frame is taken
                    f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n3\n{head}"
                            "ITEM: ATOMS id x y radius c_q[1] c_q[2]\n")
                    f.writelines(f"{i} {x} {y} 1 {q} {p}\n" for i, x, y, q, p in
                                 zip((3, 1, 2), (0.0, 1.0, 5.0), (0.5, 9.5, 5.0), q1, (0.5, 0, 1)))
            for what, cols, rows in (("pairs", "c_p[1] c_p[2]", ["3 1", "1 2"]),
                                     ("flags", "c_f[1] c_f[2] c_f[3]", ["1 0.2 1.5", "0 0 6.0"])):
                with open(os.path.join(d, f"{what}_k1.dump"), "w") as f:
                    f.write(f"ITEM: TIMESTEP\n5\nITEM: NUMBER OF ENTRIES\n2\n{head}"
                            f"ITEM: ENTRIES {cols}\n" + "\n".join(rows) + "\n")
            final, heat, (i, j, dx, dy, failed) = snapshot.final_state(d, "k1", (None, 10.0))
        np.testing.assert_array_equal(final["id"], [3, 1, 2])
        np.testing.assert_array_equal(heat, [1.5, 2.0, 4.0])
        np.testing.assert_array_equal(i, [0, 1])
        np.testing.assert_array_equal(j, [1, 2])
        np.testing.assert_allclose(dx, [1.0, 4.0])
        np.testing.assert_allclose(dy, [-1.0, -4.5])  # 0.5 -> 9.5 across the period
        np.testing.assert_array_equal(failed, [1, 0])


class RunKinds(unittest.TestCase):
    def test_kind_and_label(self):
        from seaice import sweep
        self.assertEqual(sweep.run_kind({"wall": "plane", "redistribute": 1}),
                         "plane redistribute")
        self.assertEqual(sweep.run_label({"wall": "rows", "redistribute": 0, "kic": 1.285e6}),
                         "K_Ic = 1.285e+06 Pa m$^{1/2}$")
        self.assertEqual(sweep.run_label({"wall": "servo", "redistribute": 0, "kic": 0}),
                         "K_Ic = 0 (no ridging), servo")

    def test_check_by_kind_checks_every_kind(self):
        from seaice import sweep
        runs = [({"wall": "rows", "redistribute": 0, "kic": k},) for k in (0, 2)]
        runs.insert(1, ({"wall": "plane", "redistribute": 1, "kic": 1},))
        seen = []

        def check_kind(group):
            seen.append([r[0]["kic"] for r in group])
            return group[0][0]["wall"] == "rows"
        self.assertFalse(sweep.check_by_kind(runs, check_kind))
        self.assertEqual(seen, [[1], [0, 2]])  # "plane redistribute" < "rows"; both checked
        self.assertTrue(sweep.check_by_kind(runs, lambda group: True))

    def test_failure_checks(self):
        import contextlib
        import io
        from seaice import sweep
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertTrue(sweep.failure_checks([({"kic": 1e6, "failures": 3},),
                                                  ({"kic": 0.0, "failures": 0},)]))
            self.assertFalse(sweep.failure_checks([({"kic": 0.0, "failures": 2},)]))
            self.assertFalse(sweep.failure_checks([({"kic": 5.0, "failures": 0},)]))
        self.assertEqual(out.getvalue().splitlines(),
                         ["  ok   no failure without ridging", "  ok   failures with K_Ic = 1e+06",
                          "  FAIL no failure without ridging", "  FAIL failures with K_Ic = 5"])
