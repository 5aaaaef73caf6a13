"""Readers, stress-record figures, t quantiles and power-law fits."""

import contextlib
import io
import json
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import analysis, lammpsio
from seaice.__main__ import main

LOG = """LAMMPS (29 Sep 2021 - Update 2)
units si
Step Temp E_pair
       0            0            0
WARNING: something (src/x.cpp:1)
     100          1.5         -2.5
Loop time of 0.1 on 1 procs for 100 steps with 10 atoms

   Step         v_strain       v_stress
       100   0          0
       200   0.1        5
       300   0.2        1
Loop time of 0.1 on 1 procs for 200 steps with 10 atoms
Total wall time: 0:00:01
"""


class TestReaders(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_avetime(self):
        p = self.write("s.txt", "# Time-averaged data for fix out\n# TimeStep v_a c_b[2]\n"
                                "0 1 2\n10 3 4.5\n")
        t = lammpsio.read_table(p)
        self.assertEqual(list(t), ["TimeStep", "v_a", "c_b[2]"])
        np.testing.assert_array_equal(t["c_b[2]"], [2, 4.5])
        np.testing.assert_array_equal(lammpsio.column(t, "2"), [1, 3])
        xname, x, yname, y = lammpsio.xy(t)  # default: the first two columns
        self.assertEqual((xname, yname), ("TimeStep", "v_a"))
        np.testing.assert_array_equal(y, [1, 3])
        with self.assertRaisesRegex(ValueError, "no column 'v_x'.*TimeStep, v_a, c_b"):
            lammpsio.column(t, "v_x", p)

    def test_log(self):
        p = self.write("log.lammps", LOG)
        t = lammpsio.read_table(p)
        self.assertEqual(list(t), ["Step", "v_strain", "v_stress"])
        np.testing.assert_array_equal(t["v_stress"], [0, 5, 1])
        first = lammpsio.read_log(p, 0)
        np.testing.assert_array_equal(first["Step"], [0, 100])  # warning line skipped
        with self.assertRaisesRegex(ValueError, "different columns"):
            lammpsio.read_log(p, "all")
        with self.assertRaisesRegex(ValueError, "give 0 .. 1"):
            lammpsio.read_log(p, 5)


class TestFigures(unittest.TestCase):
    def test_peak_and_level(self):
        x = np.linspace(0, 10, 1001)
        y = np.where(x < 4, 3 * x, 2.0)
        y[x > 6] = 1.0  # median after the drop: more samples at 1 than at 2
        self.assertEqual(analysis.peak(x, y), (3 * x[399], x[399]))
        level, start = analysis.post_failure_level(x, y)  # drop below 0.5 peak at x = 4
        self.assertAlmostEqual(start, 4.0)
        self.assertEqual(level, 1.0)
        level, start = analysis.post_failure_level(x, y, offset=2.5)
        self.assertGreaterEqual(start, x[399] + 2.5)
        self.assertEqual(level, 1.0)
        r = analysis.ridging(x, y)
        self.assertAlmostEqual(r["drop_ratio"], 3 * x[399])
        self.assertTrue(math.isnan(analysis.ridging(x, x)["level"]))  # never drops

    def test_t_quantiles(self):
        for dof, t in ((1, 12.706), (2, 4.303), (3, 3.182), (5, 2.571), (10, 2.228)):
            self.assertAlmostEqual(analysis.t_quantile(0.975, dof), t, places=3)
        self.assertAlmostEqual(analysis.t_quantile(0.95, 1), 6.314, places=3)
        self.assertAlmostEqual(analysis.t_quantile(0.025, 4), -2.776, places=3)
        self.assertAlmostEqual(analysis.t_cdf(0.0, 7), 0.5, places=12)
        # 1 dof is the Cauchy distribution: cdf = 1/2 + atan(t)/pi
        self.assertAlmostEqual(analysis.t_cdf(3.0, 1), 0.5 + math.atan(3.0) / math.pi, 12)

    def test_mean_interval(self):
        m = analysis.mean_interval([1.0, 2.0, 3.0, math.nan])  # s = 1, t_{0.975, 2} = 4.303
        self.assertEqual((m["mean"], m["std"], m["n"]), (2.0, 1.0, 3))
        self.assertAlmostEqual(m["hi"] - 2.0, 4.303 / math.sqrt(3), places=3)
        self.assertAlmostEqual(m["lo"], 4.0 - m["hi"], places=12)
        one = analysis.mean_interval([5.0])
        self.assertEqual(one["mean"], 5.0)
        self.assertTrue(math.isnan(one["lo"]) and math.isnan(one["std"]))
        with self.assertRaisesRegex(ValueError, "one finite"):
            analysis.mean_interval([math.nan])

    def test_relative_spread(self):
        # each pair is its mean -+ 50%: squared relative deviations 4 x 0.25 over 2 dof; the
        # single value adds none
        s, dof = analysis.relative_spread([[1.0, 3.0], [10.0, 30.0], [7.0]])
        self.assertAlmostEqual(s, math.sqrt(0.5), places=12)
        self.assertEqual(dof, 2)
        s, dof = analysis.relative_spread([[2.0, 2.0, 2.0], [1.0, 3.0]])  # 0.5 over 3 dof
        self.assertAlmostEqual(s, math.sqrt(0.5 / 3), places=12)
        self.assertEqual(dof, 3)
        with self.assertRaisesRegex(ValueError, "at least 2"):
            analysis.relative_spread([[1.0], [2.0]])

    def test_f_cdf_and_spread_test(self):
        # F(2, d2) has the closed form 1 - (1 + 2 f / d2)^(-d2 / 2); F(1, d) is t^2 with d dof;
        # F(d, d) has its median at 1; and F(d1, d2) at f is 1 - F(d2, d1) at 1 / f
        self.assertAlmostEqual(analysis.f_cdf(1.7, 2, 7), 1 - (1 + 2 * 1.7 / 7) ** -3.5, 10)
        self.assertAlmostEqual(analysis.f_cdf(2.3**2, 1, 5), 2 * analysis.t_cdf(2.3, 5) - 1, 10)
        self.assertAlmostEqual(analysis.f_cdf(1.0, 6, 6), 0.5, places=10)
        self.assertAlmostEqual(analysis.f_cdf(0.3, 3, 11), 1 - analysis.f_cdf(1 / 0.3, 11, 3), 10)
        self.assertEqual(analysis.f_cdf(0.0, 3, 4), 0.0)
        # s1 = 2 s2 on (2, 2) dof: F = 4, P(F(2, 2) <= 4) = 1 - 1/5, two-sided p = 0.4
        ratio, p = analysis.spread_test(0.2, 2, 0.1, 2)
        self.assertAlmostEqual(ratio, 4.0, places=12)
        self.assertAlmostEqual(p, 0.4, places=10)
        self.assertAlmostEqual(analysis.spread_test(0.1, 2, 0.2, 2)[1], 0.4, places=10)

    def test_welch_test(self):
        # n = 2 and equal spreads give 2 dof, where the t distribution's cdf is closed:
        # F(t) = 1/2 + t / (2 sqrt(2 + t^2)); means 1 and 4, s^2 = 2 each, t = -3 / sqrt(2)
        d, t, dof, p = analysis.welch_test([0.0, 2.0, math.nan], [3.0, 5.0])
        self.assertEqual(d, -3.0)
        self.assertAlmostEqual(t, -3.0 / math.sqrt(2.0), places=12)
        self.assertAlmostEqual(dof, 2.0, places=12)
        self.assertAlmostEqual(p, 1.0 - 3.0 / math.sqrt(2.0) / math.sqrt(6.5), places=6)
        # unequal spreads: dof from Welch-Satterthwaite, (1/3 + 4/3)^2 / ((1/3)^2/2 + (4/3)^2/2)
        d, t, dof, p = analysis.welch_test([1.0, 2.0, 3.0], [2.0, 4.0, 6.0])
        self.assertAlmostEqual(t, -2.0 / math.sqrt(5.0 / 3.0), places=12)
        self.assertAlmostEqual(dof, (5.0 / 3.0) ** 2 / ((1.0 / 9.0 + 16.0 / 9.0) / 2.0), places=12)
        with self.assertRaises(ValueError):
            analysis.welch_test([1.0], [1.0, 2.0])

    def test_line_limit(self):
        # an exact line: its value anywhere, a zero-width interval
        e = analysis.line_limit([0.025, 0.05, 0.1, math.nan], [3.5, 4.0, 5.0, 9.0])
        self.assertAlmostEqual(e["y0"], 3.0, places=12)
        self.assertAlmostEqual(e["b"], 20.0, places=10)
        self.assertAlmostEqual(e["hi"] - e["lo"], 0.0, places=10)
        self.assertEqual(e["n"], 3)
        # (0, 0), (1, 2), (2, 1): b = 1/2, a = 1/2, s^2 = 1.5 on 1 dof (t = 12.706); at x0 = 0
        # the half width t s sqrt(1/3 + 1/2), the slope's t s / sqrt(2)
        e = analysis.line_limit([0.0, 1.0, 2.0], [0.0, 2.0, 1.0])
        self.assertAlmostEqual(e["y0"], 0.5, places=12)
        self.assertAlmostEqual(e["hi"] - 0.5, 12.706 * math.sqrt(1.5 * 5 / 6), places=2)
        self.assertAlmostEqual(e["b_hi"] - 0.5, 12.706 * math.sqrt(1.5 / 2), places=2)
        # x0 other than 0: the line's value there, the interval narrowest at the mean x
        e = analysis.line_limit([0.0, 1.0, 2.0], [0.0, 2.0, 1.0], x0=1.0)
        self.assertAlmostEqual(e["y0"], 1.0, places=12)
        self.assertAlmostEqual(e["hi"] - 1.0, 12.706 * math.sqrt(1.5 / 3), places=2)
        with self.assertRaisesRegex(ValueError, "2 different x"):
            analysis.line_limit([1.0, 1.0, 1.0], [1.0, 2.0, 3.0])
        with self.assertRaisesRegex(ValueError, "3 points"):
            analysis.line_limit([1.0, 2.0], [1.0, 2.0])

    def test_exact_powerlaw(self):
        x = np.array([0.25, 0.5, 1.0, 2.0, 4.0])
        f = analysis.powerlaw_fit(x, 3.5 * x**1.5)
        self.assertAlmostEqual(f["b"], 1.5, places=12)
        self.assertAlmostEqual(f["a"], 3.5, places=12)
        self.assertAlmostEqual(f["b_hi"] - f["b_lo"], 0.0, places=10)
        self.assertAlmostEqual(f["r2"], 1.0, places=12)

    def test_noisy_powerlaw_ci_covers_truth(self):
        rng = np.random.default_rng(7)
        x = np.geomspace(0.1, 10, 12)
        covered = 0
        for _ in range(200):
            y = 2.0 * x**0.75 * np.exp(rng.normal(0, 0.1, len(x)))
            f = analysis.powerlaw_fit(x, y)
            covered += f["b_lo"] <= 0.75 <= f["b_hi"]
        self.assertGreater(covered, 180)  # 95% nominal: 190 expected, sd about 3
        self.assertLess(covered, 200)

    def test_inertial_number(self):
        # gamma_dot d sqrt(rho / sigma): 1e-5 /s, 100 m, rho / sigma = 934 / 934
        self.assertAlmostEqual(float(analysis.inertial_number(1e-5, 100.0, 934.0, 934.0)), 1e-3)
        self.assertAlmostEqual(float(analysis.inertial_number(1e-5, 100.0, 934.0, 4 * 934.0)),
                               5e-4)

    def test_floating_plate(self):
        # k = rho_w g = 1e4 Pa/m: D = 1e4 N m, h = 2 m gives 2 sqrt(1e8) / 2 and 2 pi 1^(1/4);
        # D = 16e4 N m, h = 1 m gives 2 sqrt(16e8) and 2 pi 16^(1/4)
        for D, h, sigma, lam in ((1e4, 2.0, 1e4, 2 * math.pi), (16e4, 1.0, 8e4, 4 * math.pi)):
            s, w = analysis.floating_plate(D, h, 1000.0, 10.0)
            self.assertAlmostEqual(s, sigma)
            self.assertAlmostEqual(w, lam)
        # a sheet, D = E h^3 / 12: sigma_cr = sqrt(rho_w g E h / 3) = sqrt(1e4 3e4 / 3) = 1e4
        self.assertAlmostEqual(analysis.floating_plate(3e4 / 12, 1.0, 1000.0, 10.0)[0], 1e4)

    def test_mu_of_i_recovers_a_known_law(self):
        i = np.geomspace(1e-4, 1e-2, 6)
        f = analysis.mu_of_i_fit(i, 0.3 + 2.0 * i**0.5, np.full(6, 1e-4))
        self.assertAlmostEqual(f["mu_s"], 0.3, delta=2e-3)  # the exponent grid: 0.5% steps
        self.assertAlmostEqual(f["a"], 0.5, delta=0.01)
        self.assertAlmostEqual(f["c"], 2.0, delta=0.1)
        self.assertTrue(f["mu_s_lo"] <= 0.3 <= f["mu_s_hi"])
        self.assertLess(f["mu_s_hi"] - f["mu_s_lo"], 0.01)
        self.assertGreater(f["chi2_log"], 100.0)  # a logarithmic law does not fit it
        # Jop et al.'s law at I << I_0 is linear: mu_s + (mu_2 - mu_s) I / I_0
        lin = analysis.mu_of_i_fit(i, 0.38 + 0.26 * i / 0.279, np.full(6, 1e-4))
        self.assertAlmostEqual(lin["mu_s_lin"], 0.38, places=9)
        self.assertAlmostEqual(lin["c_lin"], 0.26 / 0.279, places=6)
        self.assertAlmostEqual(lin["mu_s"], 0.38, delta=1e-4)

    def test_mu_of_i_interval_covers_truth(self):
        rng = np.random.default_rng(3)
        i = np.geomspace(1e-4, 1e-2, 5)
        covered = 0
        for _ in range(200):
            mu = 0.3 + 2.0 * i**0.5 + rng.normal(0, 0.005, len(i))
            f = analysis.mu_of_i_fit(i, mu, np.full(len(i), 0.005))
            covered += f["mu_s_lo"] <= 0.3 <= f["mu_s_hi"]
        self.assertGreater(covered, 180)  # 95% nominal

    def test_mu_of_i_logarithmic_data_have_no_limit(self):
        # ratios falling by the same step per halving of the rate (as rate-and-state friction's
        # a ln v) have no quasi-static limit: the lower end of mu_s's interval is open
        i = 1e-3 * 0.5 ** np.arange(4)
        f = analysis.mu_of_i_fit(i, 0.4 + 0.05 * np.log(i / 1e-3), np.full(4, 0.005))
        self.assertEqual(f["mu_s_lo"], -math.inf)
        self.assertLess(f["chi2_log"], 1e-12)
        with self.assertRaisesRegex(ValueError, "2 points"):
            analysis.mu_of_i_fit([1e-3], [0.4], [0.01])
        with self.assertRaisesRegex(ValueError, "se > 0"):
            analysis.mu_of_i_fit([1e-3, 2e-3], [0.4, 0.5], [0.01, 0.0])

    def test_steady(self):
        t = np.linspace(0.0, 100.0, 401)
        y = 5.0 * (1 - np.exp(-t / 5.0)) + 0.2 * np.sin(2 * np.pi * t / 2.5)  # 10 periods
        s = analysis.steady(t, y)  # the last 25 s: whole periods of the oscillation
        self.assertEqual(s["t_start"], 75.0)
        self.assertEqual(s["n"], 101)
        self.assertAlmostEqual(s["mean"], 5.0, places=2)
        self.assertAlmostEqual(s["std"], 0.2 / math.sqrt(2), places=2)
        self.assertLess(abs(s["drift"]), 1e-2)
        ramp = analysis.steady(t, t, fraction=0.5)  # y = t: mean 75, drift half the window
        self.assertAlmostEqual(ramp["mean"], 75.0)
        self.assertAlmostEqual(ramp["drift"], 25.0, delta=0.2)
        with self.assertRaisesRegex(ValueError, "fraction"):
            analysis.steady(t, y, fraction=0.0)
        with self.assertRaisesRegex(ValueError, "4 samples"):
            analysis.steady(t[:3], y[:3])

    def test_fit_errors(self):
        with self.assertRaisesRegex(ValueError, "x > 0"):
            analysis.powerlaw_fit([0, 1, 2], [1, 2, 3])
        with self.assertRaisesRegex(ValueError, "3 points"):
            analysis.powerlaw_fit([1, 2], [1, 2])


class TestRichardson(unittest.TestCase):
    def test_exact_power_series_recovered(self):
        """f = f0 + C h^p on uneven spacings: f0, p and C come back; the error band is
        1.25 |f1 - f2| / (r^p - 1) and holds the truth"""
        for p, c, hs in ((1.7, 3.0, (0.1, 0.2, 0.4)), (0.8, -3.0, (0.4, 0.1, 0.15)),
                         (2.0, 0.5, (0.057, 0.071, 0.094))):
            f = [2.0 + c * h ** p for h in hs]
            r = analysis.richardson(hs, f)
            self.assertAlmostEqual(r["f0"], 2.0, places=9)
            self.assertAlmostEqual(r["p"], p, places=9)
            self.assertAlmostEqual(r["C"], c, places=9)
            h1, h2 = sorted(hs)[:2]
            f1, f2 = 2.0 + c * h1 ** p, 2.0 + c * h2 ** p
            self.assertAlmostEqual(r["err"], 1.25 * abs(f1 - f2) / ((h2 / h1) ** p - 1),
                                   places=12)
            self.assertGreaterEqual(r["err"], abs(r["f0"] - f1))

    def test_oscillating_is_not_extrapolated(self):
        r = analysis.richardson([1, 2, 3], [1.0, 2.0, 1.0])
        self.assertTrue(math.isnan(r["p"]))
        self.assertEqual((r["f0"], r["err"]), (1.0, 1.0))

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "three distinct"):
            analysis.richardson([1, 1, 2], [1, 2, 3])


class TestCommands(unittest.TestCase):
    def run_main(self, argv):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = main(argv)
        return rc, out.getvalue()

    def test_analyze_and_fit(self):
        with tempfile.TemporaryDirectory() as tmp:
            stress = os.path.join(tmp, "stress.txt")
            with open(stress, "w") as f:
                f.write("# TimeStep v_strain v_stress\n")
                for i, s in enumerate(np.linspace(0, 1, 101)):
                    f.write(f"{i} {s} {100 * s if s <= 0.2 else 5.0}\n")
            rc, out = self.run_main(["analyze", "ridging", stress, "--x", "v_strain",
                                     "--y", "v_stress", "--json"])
            self.assertEqual(rc, 0)
            fig = json.loads(out)
            self.assertAlmostEqual(fig["peak"], 20.0)
            self.assertAlmostEqual(fig["x_peak"], 0.2)
            self.assertEqual(fig["level"], 5.0)
            self.assertAlmostEqual(fig["drop_ratio"], 4.0)
            csv = os.path.join(tmp, "results.csv")
            with open(csv, "w") as f:
                f.write("case,hmin,status,peak\n")
                f.writelines(f"c{h},{h},ok,{7 * h**1.5}\n" for h in (0.25, 0.5, 1, 2))
                f.write("bad,4,exit 1,\n")  # a failed case: no figure, skipped
            rc, out = self.run_main(["fit", "powerlaw", csv, "--x", "hmin", "--y", "peak",
                                     "--json"])
            fit = json.loads(out)
            self.assertAlmostEqual(fit["b"], 1.5, places=10)
            self.assertEqual(fit["n"], 4)
            with contextlib.redirect_stderr(io.StringIO()) as err:
                rc, out = self.run_main(["fit", "powerlaw", csv, "--x", "h", "--y", "peak"])
            self.assertEqual(rc, 1)
            self.assertIn("columns: case, hmin, status, peak", err.getvalue())


class LedgerBudget(unittest.TestCase):
    def table(self, work, parts, total_drift=0.0):
        """a ledger record of 3 rows: value 16 the work, the parts {k: final change}"""
        t = {f"c_led[{k}]": np.zeros(3) for k in range(1, 17)}
        t["c_led[16]"] = np.array([0.0, work / 2, work])
        for k, v in parts.items():
            t[f"c_led[{k}]"] = np.array([5.0, 5.0 + v / 2, 5.0 + v])
        t["c_led[1]"] = np.array([1.0, 1.0, 1.0 + total_drift])
        return t

    def test_shares_and_closure(self):
        b = analysis.ledger_budget(self.table(100.0, {12: 60.0, 8: 30.0, 6: -5.0, 7: 15.0,
                                                      2: 1.0, 3: 0.5}, total_drift=0.2))
        self.assertAlmostEqual(b["shares"]["post-failure sliding"], 0.6)
        self.assertAlmostEqual(b["shares"]["drag"], 0.3)
        self.assertAlmostEqual(b["shares"]["potential (gravity, buoyancy)"], 0.1)
        self.assertAlmostEqual(b["shares"]["kinetic energy"], 0.015)
        self.assertNotIn("broken bonds", b["shares"])
        self.assertAlmostEqual(b["closure"], 0.002)
        np.testing.assert_allclose(b["terms"]["drag"], [0.0, 15.0, 30.0])

    def test_no_work_is_an_error(self):
        with self.assertRaisesRegex(ValueError, "values 16 and 17"):
            analysis.ledger_budget(self.table(0.0, {12: 1.0}))

    def test_work_given_back(self):
        # a field that pushes its walls back: 40 J put in, then 100 J given back; the shares
        # and the closure are over the largest |work| (60 J given back, at the end)
        t = self.table(0.0, {6: -50.0, 12: -10.0}, total_drift=0.3)
        t["c_led[16]"] = np.array([0.0, 40.0, -60.0])
        b = analysis.ledger_budget(t)
        self.assertAlmostEqual(b["scale"], 60.0)
        self.assertAlmostEqual(b["shares"]["potential (gravity, buoyancy)"], -50.0 / 60.0)
        self.assertAlmostEqual(b["closure"], 0.005)

    def test_plane_walls_work_and_their_terms(self):
        # a 19-column ledger: the walls' work (17) adds to 16, their springs (18) and dashpots
        # and friction (19) are terms
        t = self.table(40.0, {12: 50.0, 18: 10.0, 19: 20.0}, total_drift=0.1)
        t["c_led[17]"] = np.array([0.0, 30.0, 60.0])
        b = analysis.ledger_budget(t)
        np.testing.assert_allclose(b["work"], [0.0, 50.0, 100.0])
        self.assertAlmostEqual(b["shares"]["plane walls' springs"], 0.1)
        self.assertAlmostEqual(b["shares"]["plane walls' dashpots and friction"], 0.2)
        self.assertAlmostEqual(b["closure"], 0.001)


class RidgingEnergy(unittest.TestCase):
    def test_ratio_band_and_drag(self):
        # the work grows as 10 s, the potential as 2 s but for a bump of 0.2 at s = 0.8, the
        # drag as 0.5 s: W/dPE 5 at the end, 8 / 1.8 at the bump's record (the band's low end)
        s = np.linspace(0.0, 1.0, 11)
        t = {"v_shortening": s}
        t.update({f"c_led[{k}]": np.zeros(11) for k in range(1, 17)})
        t["c_led[16]"] = 10 * s
        t["c_led[6]"], t["c_led[7]"] = 1.0 + s, 3.0 + s
        t["c_led[6]"][8] += 0.2
        t["c_led[8]"] = 0.5 * s
        e = analysis.ridging_energy(t)
        self.assertAlmostEqual(e["ratio"], 5.0)
        self.assertAlmostEqual(e["ratio_nodrag"], 4.75)
        self.assertAlmostEqual(e["drag_share"], 0.05)
        self.assertAlmostEqual(e["incremental"], 5.0)
        # over s = 0.5-0.8 (the first row past 0.75 is 0.8) W grows by 3, dPE by 0.8: 3.75
        self.assertAlmostEqual(e["incremental_band"][0], 3.0 / 0.8)
        self.assertAlmostEqual(e["incremental_band"][1], 2.0 / 0.2)
        self.assertAlmostEqual(e["band"][0], 8.0 / 1.8)
        self.assertAlmostEqual(e["band"][1], 5.0)
        self.assertAlmostEqual(e["dpe"], 2.0)

    def test_no_potential_gain_is_an_error(self):
        t = {"v_shortening": np.arange(3.0)}
        t.update({f"c_led[{k}]": np.zeros(3) for k in range(1, 17)})
        t["c_led[16]"] = np.arange(3.0)
        with self.assertRaisesRegex(ValueError, "dPE = 0"):
            analysis.ridging_energy(t)


class RidgeShape(unittest.TestCase):
    def pile(self, d=0.05):
        """disks of diameter d on a square grid (porosity 1 - pi/4) filling level ice from
        -0.9 to 0.1 m, a sail of 1 m with 30-degree flanks and a keel of 4 m with 45-degree
        flanks, both centred at x = 0, from x = -15 to 15 m"""
        xs = np.arange(-15.0, 15.0, d) + d / 2
        zs = np.arange(-6.0, 2.0, d) + d / 2
        X, Z = np.meshgrid(xs, zs)
        top = np.maximum(0.1, 1.0 - np.abs(X) * math.tan(math.radians(30)))
        bottom = np.minimum(-0.9, -4.0 + np.abs(X))
        inside = (Z + d / 2 <= top) & (Z - d / 2 >= bottom)
        return X[inside], Z[inside], np.full(inside.sum(), d / 2)

    def test_triangular_pile(self):
        x, z, r = self.pile()
        s = analysis.ridge_shape(x, z, r, 0.1, freeboard=0.1, draft=0.9)
        self.assertAlmostEqual(s["sail"], 1.0, delta=0.06)  # a disk below the line
        self.assertAlmostEqual(s["keel"], 4.0, delta=0.06)
        self.assertAlmostEqual(s["keel_over_sail"], 4.0, delta=0.25)
        for a in s["sail_angles"]:
            self.assertAlmostEqual(a, 30.0, delta=2.0)
        for a in s["keel_angles"]:
            self.assertAlmostEqual(a, 45.0, delta=2.0)
        self.assertAlmostEqual(s["porosity"], 1 - math.pi / 4, delta=0.03)
        self.assertAlmostEqual(s["x_ridge"], 0.0, delta=0.2)
        # the keel's flanks reach the level draft at |x| = 3.1 m, the sail's at 1.56 m
        self.assertAlmostEqual(s["width"], 6.2, delta=0.5)
        # a piece thrown clear, deeper than the keel but with less ice, is not the ridge
        x2, z2, r2 = (np.append(v, w) for v, w in ((x, [12.0, 12.05]), (z, [-5.0, -5.0]),
                                                   (r, [0.025, 0.025])))
        s2 = analysis.ridge_shape(x2, z2, r2, 0.1, freeboard=0.1, draft=0.9)
        self.assertAlmostEqual(s2["keel"], s["keel"])
        self.assertAlmostEqual(s2["x_ridge"], s["x_ridge"])
        with self.assertRaisesRegex(ValueError, "no ridge"):
            analysis.ridge_shape(x[z > -0.9], z[z > -0.9], r[z > -0.9], 0.2, 2.0, 2.0)
        # the level ice as functions of x: thicker left of x = -2 m, so that the keel's left
        # flank ends there, 1.1 m deep
        s3 = analysis.ridge_shape(x, z, r, 0.1, freeboard=lambda c: np.where(c < -2, 0.3, 0.1),
                                  draft=lambda c: np.where(c < -2, 2.5, 0.9))
        self.assertAlmostEqual(s3["keel"], s["keel"])
        self.assertAlmostEqual(s3["width"], 3.1 + 2.0, delta=0.3)

    def test_profile(self):
        c, top, bottom, area = analysis.ridge_profile([0.1, 0.15, 1.3], [0.0, 1.0, -2.0],
                                                      [0.05, 0.05, 0.1], 0.5)
        np.testing.assert_allclose(c, [0.35, 1.35])
        np.testing.assert_allclose(top, [1.05, -1.9])
        np.testing.assert_allclose(bottom, [-0.05, -2.1])
        np.testing.assert_allclose(area, [2 * math.pi * 0.0025, math.pi * 0.01])


class TestFirstFailureByStrip(unittest.TestCase):
    def test_each_strip_keeps_its_earliest_break(self):
        # 4 strips of 1 m over y in [2, 6); strip 3 never breaks; y = 6.5 wraps to strip 0
        t = [0.5, 0.2, 0.9, 0.3, 0.4, 0.1]
        x = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        y = [2.5, 2.9, 3.5, 3.1, 4.9, 6.5]
        f = analysis.first_failure_by_strip(t, x, y, 2.0, 4.0, 4)
        np.testing.assert_allclose(f["y"], [2.5, 3.5, 4.5, 5.5])
        np.testing.assert_allclose(f["t"][:3], [0.1, 0.3, 0.4])
        np.testing.assert_allclose(f["x"][:3], [6.0, 4.0, 5.0])
        self.assertTrue(math.isnan(f["t"][3]) and math.isnan(f["x"][3]))
        self.assertEqual(f["broken"], 3)
        self.assertAlmostEqual(f["t_spread"], 0.3)
        self.assertAlmostEqual(f["x_spread"], 2.0)
        self.assertAlmostEqual(f["t_std"], float(np.std([0.1, 0.3, 0.4])))
        with self.assertRaisesRegex(ValueError, "nstrips >= 1"):
            analysis.first_failure_by_strip(t, x, y, 2.0, 4.0, 0)


class TestRecordDifference(unittest.TestCase):
    def test_parts_and_differences(self):
        one = {"TimeStep": np.array([0, 10, 20, 30]), "v_s": np.array([0.0, 2.0, 4.0, 1.0])}
        first = {"TimeStep": np.array([0, 10]), "v_s": np.array([0.0, 2.0])}
        second = {"TimeStep": np.array([10, 20, 30]), "v_s": np.array([2.0, 4.0, 1.0 + 4e-6])}
        joined = analysis.join_records(first, second)
        np.testing.assert_array_equal(joined["TimeStep"], [0, 10, 20, 30])
        diff, n = analysis.record_difference(one, joined, ["v_s"])
        self.assertEqual(n, 4)
        self.assertAlmostEqual(diff["v_s"], 1e-6)
        with self.assertRaisesRegex(ValueError, "share no TimeStep"):
            analysis.record_difference(one, {"TimeStep": np.array([5]), "v_s": np.array([1.0])},
                                       ["v_s"])
        with self.assertRaisesRegex(ValueError, "columns differ"):
            analysis.join_records(first, {"TimeStep": np.array([1])})


class TestElasticRise(unittest.TestCase):
    def test_line_before_the_peak(self):
        """a straight rise of slope 3 to a peak, then a drop: slope 3, r^2 = 1"""
        x = np.linspace(0, 2, 201)
        y = np.where(x < 1, 3 * x, 0.01)
        slope, r2 = analysis.elastic_rise(x, y)
        self.assertAlmostEqual(slope, 3.0, places=10)
        self.assertAlmostEqual(r2, 1.0, places=10)

    def test_curved_rise_has_lower_r2(self):
        """a rise that bends over into a plateau (before a late peak) is not a straight line"""
        x = np.linspace(0, 1, 101)
        y = np.where(x < 0.35, x, 0.35 + 0.05 * (x - 0.35)) + (x > 0.99)
        slope, r2 = analysis.elastic_rise(x, y)
        self.assertLess(r2, 0.9)

    def test_too_few_samples(self):
        self.assertTrue(math.isnan(analysis.elastic_rise([0, 1, 2], [0, 1, 0])[0]))


class ReportTest(unittest.TestCase):
    def test_report_prints_each_check_and_fails_on_any(self):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertTrue(analysis.report([analysis.in_band("ratio", (1.0, 1.5), 1.2)]))
            self.assertFalse(analysis.report([("a", True, "x"),
                                              analysis.in_band("b", (1.0, 1.5), 1.6)]))
        self.assertEqual(out.getvalue().splitlines(),
                         ["ok   ratio: 1.200 in [1.0, 1.5]", "ok   a: x", "FAIL b: 1.600 in [1.0, 1.5]"])


    def test_figures_main(self):
        figs = lambda run: {"ratio": 1.2, "run": 1.0 if run == "here" else 0.0}
        for argv, code, text in [(["here", "--check"], 1, "ratio = 1.2  run = 1\nFAIL"),
                                 (["--json"], 0, '{"ratio": 1.2, "run": 0.0}'),
                                 (["here"], 0, "ratio = 1.2  run = 1\n")]:
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                got = analysis.figures_main(
                    argv, figs, lambda f: analysis.report([analysis.in_band("r", (2, 3), f["ratio"])]))
            self.assertEqual(got, code)
            self.assertTrue(out.getvalue().startswith(text), out.getvalue())


if __name__ == "__main__":
    unittest.main()
