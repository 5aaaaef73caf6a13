#!/usr/bin/env python3
"""Two floes pushed together (side view): stress on the driven edge against shortening, broken
bonds, and snapshots of the elastic stage, the peak, the failure and the ridge.

  python3 plot.py [RUN_DIR] [--check | --json]
  python3 plot.py --errors CSV KEY [CSV KEY ...]  error_runtime.png and a table: the peak, the
                                                 post-failure level and the failure strain of
                                                 each case against the table's reference (the
                                                 smallest KEY for dtfrac, the largest for
                                                 rows), against CPU time
  python3 plot.py --thickness CSV [CSV ...]      thickness.png: peak force against h_min with
                                                 power-law fits (one per CSV and rows)
  python3 plot.py --rate CSV                     a rate sweep's table and its quasi-static limit
                                                 (Richardson on the three slowest speeds)
  python3 plot.py --resolution FAST.csv [...] SLOW.csv RATE.csv
                                                 resolution.png (Fig. S1): peaks at 0.05 and
                                                 0.0125 m/s against d, brought to v -> 0 by
                                                 RATE's ratio, and to d -> 0 (Richardson)
  python3 plot.py --grids                        writes regime.toml and branches.toml: each
                                                 case at its quasi_static_speed
  python3 plot.py --same REF [RUN_DIR]           exits 1 unless RUN_DIR's record (on another
                                                 rank count, or in parts across a restart,
                                                 -var part first/second) is REF's

RUN_DIR (default .) holds the run's stress.txt, broken.dump, snap.dump and floes.in.  Without
--check: writes two_floe.png (curves) and two_floe_snapshots.png.  With --check: exits 1
unless the run shows what the experiment is about (tolerances below, printed with the
figures): an elastic rise, a peak, a post-failure drop of more than 100x, the first broken
bond away from the outer edges, and the energy ledger (ledger.txt) closing with the driven
edges' work.  With --json: prints the run's figures as JSON (what the
sweeps' analyze step records): peak stress (Pa) and the shortening there (m), the post-failure
level and drop ratio, the peak force per metre (N/m), the failure strain (peak shortening over
the length of the two floes), the K_Ic the peak implies (F_peak / h_min^1.5), broken bonds and
where the first broke, the edges' work (J/m) and the share of it each mechanism took
(work_share_*, seaice.analysis.ledger_budget).
"""
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio, snapshot  # noqa: E402

MIN_DROP = 100.0        # peak / median post-failure stress
SAME_TOL = 1e-6         # --same: another rank count or a restart, to round-off (of the range)
                        # before the first broken bond
LEDGER_TOL = 0.02       # the ledger's total within this fraction of the edges' work
LINEAR_R2 = 0.98        # elastic rise: stress against shortening, from 20% to 60% of the peak
# refreezing (in.refreeze, run in refreeze/): the same peak within 5%, and a post-failure level
# at least 2x the plain run's (measured on the short variant: peaks 0.570 against 0.564 MPa,
# levels 1253 against 103 Pa; on 20 m floes 915 against 308 Pa, where the scatter of the plain
# level over timesteps is 147-427 Pa)
REFREEZE_PEAK = 0.05
REFREEZE_LEVEL = 2.0
FAILURE_NEAR = 1.0     # m: a first break this close to the floe-floe contact (or an outer
                       # edge) is "at the contact" ("at the edge"), else "inside"


RHO_W, RHO_I, G = 1025.0, 917.0, 9.81
TB_OVER_T = 1.83  # loading time to the peak over the thin floe's heave period of the 0.05 m/s
# runs at h = 0.5 m, E = 1e8 Pa: their peaks are 1.23x the quasi-static limit (rate_qs.csv),
# and each branch's rate sweep (rate_qs.csv, rate_strength.csv) corrects them (README)


def buckling_force(E, h, rho_w=RHO_W, g=G):
    """Floating-plate buckling force per metre, 2 sqrt(k D) with k = rho_w g, D = E h^3 / 12"""
    return math.sqrt(rho_w * g * E * h ** 3 / 3.0)


def strength_force(sigma_t, h, alpha):
    """Eccentric compression of the thin floe's end: the contact's resultant alpha h above
    its mid-plane, failure when the tension at the face, -P/h + 6 P alpha h / h^2, reaches
    sigma_t: P = sigma_t h / (6 alpha - 1) (alpha > 1/6, outside the kern)"""
    return sigma_t * h / (6.0 * alpha - 1.0)


def heave_period(h, rho_i=RHO_I, rho_w=RHO_W, g=G):
    """Heave period 2 pi sqrt(rho_i h / (rho_w g)) of a floating floe of thickness h (s)"""
    return 2.0 * math.pi * math.sqrt(rho_i * h / (rho_w * g))


def quasi_static_speed(E, sigma_t, h, length, tb_over_t=TB_OVER_T):
    """The speed that loads two floes of `length` to their expected peak (the smaller of the
    buckling force and 2 sigma_t h, the strength branch at alpha = 1/4) in tb_over_t heave
    periods; the peak shortening is 0.735 stress x total length / E (rate_qs.csv: 0.118 m at
    399 kPa, 40 m, E = 1e8 Pa).  The floes' lengths (`length`) are both floes'.  Returns (v, expected peak shortening)."""
    stress = min(buckling_force(E, h), 2.0 * sigma_t * h) / h
    s_peak = 0.735 * stress * 2.0 * length / E
    return s_peak / (tb_over_t * heave_period(h)), s_peak


def write_grids():
    """regime.toml (E x sigma_t/E at h = 0.5 m) and branches.toml (h_min on each branch), every
    case at its quasi_static_speed, 3 rows, ending a quarter of the peak shortening after
    failure"""
    head = ('deck = "in.two_floe"\njobs = 2\nanalyze = "/usr/bin/python3 ../../plot.py --json"\n'
            '[vars]\nseaice = "seaice"\nrows = 3\ndtfrac = 0.4\n')

    def case(E, st, h, length):
        v, s_peak = quasi_static_speed(E, st, h, length)
        return (f"[[case]]\nE = {E:.6g}\nsigma_t = {st:.6g}\ntau_c = {2 * st:.6g}\n"
                f"h_thin = {h:g}\nlength = {length:g}\nv = {v:.4g}\nstop = {0.25 * s_peak:.3g}\n")

    with open("regime.toml", "w") as f:
        f.write("# The regime map: peak stress over E and sigma_t / E at h_min = 0.5 m (20 m floes),\n"
                "# each case at plot.quasi_static_speed (written by plot.py --grids)\n" + head)
        for E in (3e7, 1e8, 3e8, 1e9):
            for ratio in (3e-4, 1e-3, 3e-3, 1e-2):
                f.write(case(E, ratio * E, 0.5, 20.0))
    with open("branches.toml", "w") as f:
        f.write("# Thickness exponents on each branch: E = 1e8 Pa, sigma_t / E = 1e-2 (buckling) and\n"
                "# 3e-4 (strength), floes 6 flexural lengths long (at least 20 m), each case at\n"
                "# plot.quasi_static_speed (written by plot.py --grids)\n" + head)
        for ratio in (1e-2, 3e-4):
            for h in (0.25, 0.5, 1.0, 2.0):
                flex = (1e8 * h ** 3 / (12 * RHO_W * G)) ** 0.25
                f.write(case(1e8, ratio * 1e8, h, max(20.0, round(6 * flex, 1))))
    print("wrote regime.toml and branches.toml")


def rate_limit(csv, key="peak"):
    """The quasi-static limit of `key` from a rate sweep: Richardson extrapolation to v -> 0 on
    the three slowest speeds (seaice.analysis.richardson).  Returns (dict, table)."""
    t = lammpsio.read_csv(csv)
    ok = t["status"] == "ok"
    order = np.argsort(t["v"][ok])
    v, f = t["v"][ok][order], t[key][ok][order]
    return analysis.richardson(v[:3], f[:3]), (v, f)


def print_rate(csv):
    """The rate table: each speed's peak against the extrapolated quasi-static peak"""
    r, (v, f) = rate_limit(csv)
    t = lammpsio.read_csv(csv)
    ok = t["status"] == "ok"
    print(f"{os.path.basename(csv)}: quasi-static peak {r['f0'] / 1e3:.1f} kPa +- "
          f"{r['err'] / 1e3:.1f} (Richardson on the three slowest, order {r['p']:.3f})")
    print("| v (m/s) | peak (kPa) | above the limit | failure strain | first break | post-failure "
          "level (Pa) | CPU (s) |")
    print("|---|---|---|---|---|---|---|")
    for i in np.argsort(t["v"][ok]):
        row = {k: t[k][ok][i] for k in t}
        print(f"| {row['v']:g} | {row['peak'] / 1e3:.1f} | {row['peak'] / r['f0'] - 1:+.1%} | "
              f"{row['strain_peak']:.5f} | {row.get('first_break_at', '-')} | "
              f"{row['level']:.0f} | {row['cpu_s']:.0f} |")
    return r


def _by_rows(csv):
    """{rows: the sweep's row of figures} of the ok cases at the largest dtfrac (not the dt
    check), from a resolution sweep CSV (one speed)"""
    t = lammpsio.read_csv(csv)
    ok = (t["status"] == "ok") & (t["dtfrac"] == np.max(t["dtfrac"]))
    return {int(n): {k: t[k][ok][i] for k in t} for i, n in enumerate(t["rows"][ok])}


def plot_resolution(fast_csvs, slow_csv, rate_csv):
    """Fig. S1: the peak against the particle size at 0.05 m/s (fast_csvs) and 0.0125 m/s
    (slow_csv), brought to v -> 0 by the rate sweep's ratio (rate_csv, 3 rows: its
    extrapolated quasi-static peak over its 0.05 m/s peak), then to d -> 0 by Richardson over
    the three finest row counts.  resolution.png and a table."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r, (v, f) = rate_limit(rate_csv)
    q = r["f0"] / float(f[np.argmin(abs(v - 0.05))])
    q_err = r["err"] / float(f[np.argmin(abs(v - 0.05))])
    fast = {}
    for csv in fast_csvs:
        fast.update(_by_rows(csv))
    slow = _by_rows(slow_csv)
    rows = np.array(sorted(fast))
    d = 0.5 / (1 + (rows - 1) * math.sqrt(3) / 2)
    pf = np.array([fast[n]["peak"] for n in rows])
    p0 = q * pf
    rich = analysis.richardson(d[-3:], p0[-3:])
    print(f"rate ratio quasi-static / 0.05 m/s (3 rows): {q:.4f} +- {q_err:.4f}")
    print("| rows | d (m) | peak 0.05 m/s (kPa) | peak 0.0125 m/s (kPa) | 0.0125 / 0.05 | v -> 0 "
          "(kPa) | against the finest | first break (0.05 m/s) | post-failure level (Pa) | "
          "CPU (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for k, n in enumerate(rows):
        sl = slow.get(n)
        ps = f"{sl['peak'] / 1e3:.1f}" if sl else "-"
        ratio = f"{sl['peak'] / pf[k]:.3f}" if sl else "-"
        print(f"| {n} | {d[k]:.4f} | {pf[k] / 1e3:.1f} | {ps} | {ratio} | {p0[k] / 1e3:.1f} | "
              f"{p0[k] / p0[-1] - 1:+.1%} | {fast[n].get('first_break_at', '-')} | "
              f"{fast[n]['level']:.0f} | {fast[n]['cpu_s']:.0f} |")
    print(f"Richardson over rows {', '.join(str(n) for n in rows[-3:])}: {rich['f0'] / 1e3:.1f} "
          f"kPa, order {rich['p']:.2f}, error band of the finest {rich['err'] / 1e3:.1f} kPa "
          f"({rich['gci']:.1%}); with the rate ratio's {q_err / q:.1%}: "
          f"{math.hypot(rich['gci'], q_err / q):.1%}")
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(d, pf / 1e3, "o-", label="0.05 m/s")
    ns = [n for n in rows if n in slow]
    ax.plot([d[list(rows).index(n)] for n in ns], [slow[n]["peak"] / 1e3 for n in ns], "s-",
            label="0.0125 m/s")
    ax.plot(d, p0 / 1e3, "k^-", label=f"v -> 0 (x {q:.3f}, rate_qs.csv)")
    if math.isfinite(rich["p"]):
        dd = np.linspace(0, d.max(), 50)
        ax.plot(dd, (rich["f0"] + rich["C"] * dd ** rich["p"]) / 1e3, "k:", lw=0.8,
                label=f"Richardson: {rich['f0'] / 1e3:.0f} kPa, order {rich['p']:.2f}")
    ax.errorbar([0 if math.isfinite(rich["p"]) else d[-1]], [rich["f0"] / 1e3], yerr=[math.hypot(rich["err"], q_err * rich["f0"]) / 1e3],
                fmt="k*", capsize=3)
    for k, n in enumerate(rows):
        ax.annotate(f"{n} rows", (d[k], pf[k] / 1e3), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    ax.set_xlabel("particle diameter d (m), h_min = 0.5 m")
    ax.set_ylabel("peak stress on the driven edge (kPa)")
    ax.set_xlim(left=-0.005)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("resolution.png", dpi=130)
    print("wrote resolution.png")
    return rich


def broken_bonds(path):
    """(time, x, y) of every broken bond in the dump local file, in the order they broke"""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: NUMBER OF ENTRIES"):
                n = int(next(f))
                while not next(f).startswith("ITEM: ENTRIES"):
                    pass
                rows += [[float(v) for v in next(f).split()[2:5]] for _ in range(n)]
    return sorted(rows)


def figures(run="."):
    t = lammpsio.read_avetime(os.path.join(run, "stress.txt"))
    sh, stress = t["v_shortening"], t["v_stress"]
    fig = analysis.ridging(sh, stress)
    scene = build.read_include(os.path.join(run, "floes.in"))
    n = int(scene["nfloes"])
    left, right = scene["xlo1"], scene[f"xhi{n}"]
    brk = broken_bonds(os.path.join(run, "broken.dump"))
    fig["hmin"] = scene["hmin"]
    fig["force_peak"] = fig["peak"] * scene["hmin"]
    fig["strain_peak"] = fig["x_peak"] / (right - left)
    fig["K_implied"] = fig["force_peak"] / scene["hmin"] ** 1.5
    fig["nbroken"] = len(brk)
    fig["nbroken_at_peak"] = float(t["v_nbroken"][int(np.argmax(stress))])
    if brk:
        x0 = brk[0][1]
        fig["first_break_x"] = x0
        s_break = sh[int(np.argmax(t["v_nbroken"] > 0))]  # the driven edge moved in by this
        fig["first_break_edge_distance"] = min(x0 - left, right - s_break - x0)
        if n == 2:
            fig["first_break_contact_distance"] = abs(x0 - scene["xhi1"])
        near = {"contact": fig.get("first_break_contact_distance", math.inf),
                "edge": fig["first_break_edge_distance"]}
        place = min(near, key=near.get)
        fig["first_break_at"] = place if near[place] < FAILURE_NEAR else "inside"
    # elastic rise: linear in shortening between 20% and 60% of the peak (before the peak)
    fig["rise_slope"], fig["rise_r2"] = analysis.elastic_rise(sh, stress)
    # where the edges' work went (ledger.txt: compute seaice/energy with fix seaice/work)
    ledger = os.path.join(run, "ledger.txt")
    if os.path.exists(ledger):
        b = analysis.ledger_budget(lammpsio.read_avetime(ledger))
        fig["work"], fig["ledger_closure"] = float(b["work"][-1]), b["closure"]
        for label, share in b["shares"].items():
            fig["work_share_" + "_".join("".join(c if c.isalnum() else " " for c in label).split())] = share
    return fig, t, brk


def ridging_law(sh, fig, scene, mu, g=9.81):
    """The stress pair_style ridge's law gives for this pair, against shortening: elastic at the
    run's own slope up to N_max = K_Ic h_min^1.5 / A (A = h_min x 1 m, K_Ic the run's implied
    value), reached at the run's peak shortening, then Coulomb sliding on the overridden area,
    mu (rho_w - rho_i) g (h_1 + h_2) A_h / A, with A_h the overlap length since failure (x 1 m).
    The post-failure part is the prediction: it has no parameter taken from the run."""
    peak, slope, s_fail = fig["peak"], fig["rise_slope"], fig["x_peak"]
    post = mu * (scene["rho_water"] - scene["rho_ice"]) * g * (scene["h1"] + scene["h2"]) \
        * np.maximum(sh - s_fail, 0.0) / scene["hmin"]
    return np.where(sh < s_fail, np.maximum(peak + slope * (sh - s_fail), 0.0), post)


def refreeze_tests(fr, fig):
    """in.refreeze's run (figures fr) against the plain run's (fig)"""
    return [("refreezing keeps the peak", abs(fr["peak"] / fig["peak"] - 1) < REFREEZE_PEAK,
             f"{fr['peak']:.4g} against {fig['peak']:.4g} Pa, within {REFREEZE_PEAK:.0%}"),
            ("refreezing raises the post-failure level", fr["level"] >= REFREEZE_LEVEL * fig["level"],
             f"{fr['level']:.4g} >= {REFREEZE_LEVEL} x {fig['level']:.4g} Pa")]


def report(tests):
    ok = True
    for name, good, detail in tests:
        print(f"{'ok  ' if good else 'FAIL'} {name}: {detail}")
        ok = ok and good
    return ok


def check(fig, run="."):
    tests = []
    if os.path.exists(os.path.join(run, "refreeze", "stress.txt")):
        tests += refreeze_tests(figures(os.path.join(run, "refreeze"))[0], fig)
    tests += [("elastic rise is linear (r^2)", fig.get("rise_r2", 0.0) >= LINEAR_R2,
              f"{fig.get('rise_r2', float('nan')):.4f} >= {LINEAR_R2}"),
             ("post-failure drop", fig["drop_ratio"] > MIN_DROP and fig["level"] > 0.0,
              f"peak/level = {fig['drop_ratio']:.3g} > {MIN_DROP}, level {fig['level']:.3g} Pa > 0"),
             ("bonds broke", fig["nbroken"] > 0, f"{fig['nbroken']} broken"),
             ("the energy ledger closes with the edges' work",
              fig.get("ledger_closure", 0.0) < LEDGER_TOL,
              f"total within {fig.get('ledger_closure', float('nan')):.2g} of the work "
              f"{fig.get('work', float('nan')):.4g} J/m < {LEDGER_TOL}" if "work" in fig
              else "no ledger.txt (skipped)"),
             ("the peak is reached with every bond intact (the buckle's, not a bond's)",
              fig["nbroken_at_peak"] == 0, f"{fig['nbroken_at_peak']:.0f} broken at the peak; "
              f"first break {fig.get('first_break_at', '-')}")]
    return report(tests)


def plot_thickness(csvs, E=1.0e8, rho_w=1025.0, kic=1.285e6):
    """peak force per metre against h_min from sweep tables, fitted per (table, rows), beside
    K_Ic h^1.5 (Hopkins's K_Ic) and the floating-plate buckling force 2 sqrt(rho_w g E h^3/12)"""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    hs = np.geomspace(0.2, 2.5, 50)
    ax.loglog(hs, kic * hs ** 1.5, "k--", lw=0.8, label=f"K_Ic h$^{{1.5}}$, K_Ic = {kic:.4g}")
    ax.loglog(hs, 2 * np.sqrt(rho_w * 9.81 * E * hs ** 3 / 12), "k:", lw=0.8,
              label="floating-plate buckling, E = 1e8 Pa")
    fits = []
    for csv in csvs:
        t = lammpsio.read_csv(csv)
        ok = t["status"] == "ok"
        nrows = t["rows"] if "rows" in t else np.full(len(ok), 3.0)
        for nr in sorted(set(nrows[ok])):
            sel = ok & (nrows == nr)
            h, f = t["hmin"][sel], t["force_peak"][sel]
            fit = analysis.powerlaw_fit(h, f)
            name = f"{os.path.basename(csv)[:-4]}, {nr:.0f} rows"
            line = ax.loglog(h, f, "o")[0]
            ax.loglog(hs, fit["a"] * hs ** fit["b"], "-", color=line.get_color(),
                      label=f"{name}: b = {fit['b']:.2f} [{fit['b_lo']:.2f}, {fit['b_hi']:.2f}]")
            fits.append((name, fit))
    ax.set_xlabel("thinner floe's thickness h$_{min}$ (m)")
    ax.set_ylabel("peak force on the driven edge (N per m)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("thickness.png", dpi=130)
    for name, fit in fits:
        print(f"{name}: F = {fit['a']:.4g} h^{fit['b']:.3f} (95% CI {fit['b_lo']:.3f} .. "
              f"{fit['b_hi']:.3f}), r^2 = {fit['r2']:.4f}")
    print("wrote thickness.png")


def plot_errors(pairs):
    """relative errors of each sweep's cases against its reference case, against CPU time"""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), sharex=True)
    names = (("peak", "peak stress"), ("level", "post-failure level"),
             ("strain_peak", "failure strain"))
    print("| sweep | value | CPU (s) | peak (kPa) | error | level (Pa) | error | "
          "failure strain | error |")
    print("|---|---|---|---|---|---|---|---|---|")
    for csv, key in pairs:
        t = lammpsio.read_csv(csv)
        ok = t["status"] == "ok"
        vals = t[key][ok]
        ref = int(np.argmin(vals) if key == "dtfrac" else np.argmax(vals))
        order = np.argsort(vals)
        cpu = t["cpu_s"][ok]
        for ax, (col, label) in zip(axes, names):
            err = np.abs(t[col][ok] / t[col][ok][ref] - 1.0)
            others = [i for i in order if i != ref]
            ax.loglog(cpu[others], np.maximum(err[others], 1e-4), "o-", label=f"{key}")
            for i in others:
                ax.annotate(f"{vals[i]:g}", (cpu[i], max(err[i], 1e-4)), fontsize=7)
            ax.set_title(label, fontsize=9)
            ax.set_xlabel("CPU time (s)")
        for i in order:
            e = [abs(t[c][ok][i] / t[c][ok][ref] - 1.0) for c, _ in names]
            tag = " (reference)" if i == ref else ""
            print(f"| {os.path.basename(csv)[:-4]} | {key} = {vals[i]:g}{tag} | {cpu[i]:.0f} | "
                  f"{t['peak'][ok][i] / 1e3:.1f} | {e[0]:.1%} | {t['level'][ok][i]:.0f} | "
                  f"{e[1]:.0%} | {t['strain_peak'][ok][i]:.5f} | {e[2]:.1%} |")
    for ax in axes:
        ax.axhline(0.02, color="k", ls=":", lw=0.8)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("relative error against the reference")
    fig.tight_layout()
    fig.savefig("error_runtime.png", dpi=120)
    print("wrote error_runtime.png")


def check_same(ref, run="."):
    """The run in RUN_DIR against the one in REF (another rank count, or a continuation from a
    restart file: its record in parts, stress.first.txt then stress.txt): the same shortening,
    stress and broken bonds on every recorded step up to the first broken bond, to SAME_TOL
    (after it the ridging is chaotic: round-off of another summation order grows; reported)."""
    one = lammpsio.read_avetime(os.path.join(ref, "stress.txt"))
    parts = [os.path.join(run, n) for n in ("stress.first.txt", "stress.txt")]
    other = analysis.join_records(*[lammpsio.read_avetime(p) for p in parts if os.path.exists(p)])
    intact = one["v_nbroken"] == 0
    before = {k: v[intact] for k, v in one.items()}
    names = ["v_shortening", "v_stress", "v_nbroken"]
    diff, rows = analysis.record_difference(before, other, names)
    after, _ = analysis.record_difference(one, other, names)
    ok = rows == int(intact.sum()) and other["v_nbroken"][-1] > 0
    print(f"{'ok  ' if ok else 'FAIL'} the same {rows} recorded steps before the first broken "
          f"bond as {ref}; bonds broke in both ({one['v_nbroken'][-1]:g} and "
          f"{other['v_nbroken'][-1]:g})")
    for name in names:
        good = diff[name] <= SAME_TOL
        print(f"{'ok  ' if good else 'FAIL'} {name}: largest difference {diff[name]:.3g} of its "
              f"range <= {SAME_TOL} (over the whole record: {after[name]:.3g})")
        ok = ok and good
    return ok


def main():
    if "--grids" in sys.argv:
        write_grids()
        return
    if "--rate" in sys.argv:
        for csv in sys.argv[sys.argv.index("--rate") + 1:]:
            print_rate(csv)
        return
    if "--resolution" in sys.argv:
        rest = sys.argv[sys.argv.index("--resolution") + 1:]
        plot_resolution(rest[:-2], rest[-2], rest[-1])
        return
    if "--same" in sys.argv:
        rest = [a for a in sys.argv[sys.argv.index("--same") + 1:] if not a.startswith("--")]
        sys.exit(0 if check_same(rest[0], rest[1] if len(rest) > 1 else ".") else 1)
    if "--errors" in sys.argv:
        rest = sys.argv[sys.argv.index("--errors") + 1:]
        plot_errors(list(zip(rest[::2], rest[1::2])))
        return
    if "--thickness" in sys.argv:
        plot_thickness([a for a in sys.argv[sys.argv.index("--thickness") + 1:]])
        return
    plain = None
    if "--plain" in sys.argv:
        plain = sys.argv[sys.argv.index("--plain") + 1]
        sys.argv[sys.argv.index("--plain"):sys.argv.index("--plain") + 2] = []
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    run = args[0] if args else "."
    if not os.path.exists(os.path.join(run, "stress.txt")) and \
            os.path.exists(os.path.join(run, "refreeze", "stress.txt")):
        # in.refreeze ran here without in.two_floe: its checks need the plain run (--plain DIR)
        if "--check" in sys.argv:
            if plain is None:
                sys.exit(f"plot.py: {run} holds in.refreeze's run only: give the plain run of "
                         "in.two_floe with --plain DIR (or run both decks in one folder)")
            fr = figures(os.path.join(run, "refreeze"))[0]
            sys.exit(0 if report(refreeze_tests(fr, figures(plain)[0])) else 1)
        run = os.path.join(run, "refreeze")
    fig, t, brk = figures(run)
    if "--json" in sys.argv:
        print(json.dumps(fig))
        return
    print("  ".join(f"{k} = {v:.4g}" for k, v in fig.items() if isinstance(v, float)))
    if "--check" in sys.argv:
        sys.exit(0 if check(fig, run) else 1)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sh, stress = t["v_shortening"], t["v_stress"]
    law = ridging_law(sh, fig, build.read_include(os.path.join(run, "floes.in")),
                      lammpsio.read_params(os.path.join(run, "params.txt"))["mu"])
    f, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    a1.plot(sh, law / 1e3, "--", color="tab:green", lw=1, label="ridging law (pair_style ridge)")
    a1.plot(sh, stress / 1e3, "k-", lw=1)
    a1.axhline(fig["level"] / 1e3, color="tab:red", ls="--", lw=0.8,
               label=f"post-failure median {fig['level'] / 1e3:.3g} kPa")
    a1.plot([fig["x_peak"]], [fig["peak"] / 1e3], "o", color="tab:blue",
            label=f"peak {fig['peak'] / 1e3:.4g} kPa")
    a1.set_xlabel("shortening (m)")
    a1.set_ylabel("stress on the driven edge (kPa)")
    a1.legend(fontsize=8)
    a2.semilogy(sh, np.maximum(abs(stress), 1.0), "k-", lw=0.8, label="|stress|")
    a2.semilogy(sh, np.maximum(law, 1.0), "--", color="tab:green", lw=1, label="ridging law")
    a2.legend(fontsize=8, loc="lower right")
    a2b = a2.twinx()
    a2b.plot(sh, t["v_nbroken"], color="tab:orange", lw=1)
    a2b.set_ylabel("broken bonds", color="tab:orange")
    a2.set_xlabel("shortening (m)")
    a2.set_ylabel("|stress| (Pa)")
    f.suptitle(f"two floes: drop {fig['drop_ratio']:.3g}x after the peak")
    f.tight_layout()
    f.savefig("two_floe.png", dpi=120)

    frames = snapshot.read_dump(os.path.join(run, "snap.dump"))
    nb = [fr[1]["f_SEAICE_BEAM_STATE"] for fr in frames]
    intact = [i for i in range(len(frames)) if nb[i].sum() >= nb[0].sum()]
    # the stages: half the peak shortening, the last intact frame, the first broken, the end
    times = t["TimeStep"]
    steps = [fr[0] for fr in frames]
    ip = int(np.argmax(stress))
    half = int(np.argmin(abs(sh[:ip + 1] - 0.5 * sh[ip]))) if ip else 0
    elastic = int(np.argmin([abs(s - times[half]) for s in steps]))
    picks = sorted({elastic, intact[-1], min(intact[-1] + 1, len(frames) - 1), len(frames) - 1})
    stage = {elastic: "elastic", intact[-1]: "last intact", len(frames) - 1: "end"}
    titles = [f"{stage.get(k, 'failing')}: shortening {np.interp(steps[k], times, sh):.3f} m, "
              f"{int(nb[0].sum() - nb[k].sum()) // 2} bonds broken" for k in picks]
    snapshot.panel(frames, picks, "two_floe_snapshots.png", titles=titles, exaggeration=4.0)
    print("wrote two_floe.png and two_floe_snapshots.png")


if __name__ == "__main__":
    main()
