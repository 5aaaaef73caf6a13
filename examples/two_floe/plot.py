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
  python3 plot.py --regime CSV                   regime.png and its table: peak and first
                                                 failure against the closed forms, the map
                                                 over E and sigma_t / E (regime.toml's sweep)
  python3 plot.py --branches CSV [CSV ...]       thickness exponents per sigma_t / E
  python3 plot.py --resolution-table CSV         a resolution sweep's table, Richardson on
                                                 its three finest (resolution_map.toml)
  python3 plot.py --grids                        writes regime.toml, branches.toml,
                                                 thickness_flat.toml, resolution_map.toml:
                                                 each case at its quasi_static_speed
  python3 plot.py --ridge DIR [--json]           in.ridge's run in DIR (its ridge/ folder): W/dPE,
                                                 the drag's share, the ridge's shape; writes
                                                 ridge.png and ridge_snapshots.png (the stages)
  python3 plot.py --ridge-table CSV [KEY ...]    a ridge sweep's table (ridge.toml; the cases
                                                 named by KEY, default h_thin mu), and where
                                                 the drag's work went (-var drag_where yes)
  python3 plot.py --ridge-ensemble CSV [CSV ...] [--table TABLE]
                                                 realisations of the same cells (ridge_seeds.toml,
                                                 ridge_spread.toml): means with 95% intervals,
                                                 the pooled relative spread of one realisation,
                                                 the other CSVs' spreads against the first's (F
                                                 test), W/dPE at v -> 0 where a cell ran at two
                                                 or more speeds, each halving's change (Welch's
                                                 t), and TABLE's W/dPE and keel/sail with
                                                 the pooled spread (ridge_slow.csv)
  python3 plot.py --same REF [RUN_DIR]           exits 1 unless RUN_DIR's record (on another
                                                 rank count, or in parts across a restart,
                                                 -var part first/second) is REF's

RUN_DIR (default .) holds the run's stress.txt, broken.dump, snap.dump and floes.in.  Without
--check: writes two_floe.png (curves) and two_floe_snapshots.png.  With --check: exits 1
unless the run shows what the experiment is about (tolerances below, printed with the
figures): an elastic rise, a peak reached with every bond intact, a post-failure drop of more
than 100x, and the energy ledger (ledger.txt) closing with the driven edges' work; and of the
variants run beside it (in.refreeze, in.rows4, in.weak, in.ridge: check()).  With --json: prints the run's figures as JSON (what the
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
# CI's physics variants (in.rows4 in rows4/, in.weak in weak/, beside the plain short run):
ROWS_TOL = 0.12         # 4 rows' peak above 3 rows' by less than this (flat ends: the peak rises
                        # with the resolution; measured +9.3% on the short variant's 10 m floes at
                        # 0.1 m/s, +5.8% on 20 m floes at 0.05 m/s; the toothed ends' step between
                        # 4 and 5 rows was +18%)
WEAK_BUCKLE = 0.01      # weak bonds (in.weak, sigma_t = 3e4 Pa): the first bond breaks at the
                        # contact with the thinner floe's buckle below this fraction of h_min
RIDGE_NEAR = 12.0      # m: the ridge's snapshots show this much either side of its keel
RIDGE_BIN = 1.0        # the ridge's outline in bins of this many particle diameters
BURST = 0.2            # in.ridge: a record with the stress above this fraction of the run's
                       # peak is a burst (the sheet loaded to a new buckle, then broken)
RIDGE_LEDGER_TOL = 0.05  # in.ridge: the ledger's total within this fraction of the work (its
                         # failures are violent; the tallies' error is first order in dt:
                         # measured 2.7% on the short variant)
RIDGE_STAGES = (0.0, 0.05, 0.25, 0.5, 0.75, 1.0)   # and these fractions of the shortening
DRAG_WINDOWS = (10.0, 60.0)  # s: drag_where's time windows after the first broken bond
FAILURE_NEAR = 1.0     # m: a first break this close to the floe-floe contact (or an outer
                       # edge) is "at the contact" ("at the edge"), else "inside"


RHO_W, RHO_I, G = 1025.0, 917.0, 9.81
TB_OVER_T = 14.0  # loading time to the peak over the thin floe's heave period that puts the
# peak within 5% of its quasi-static limit: the 0.00625 m/s run of rate_qs.csv (h = 0.5 m,
# E = 1e8 Pa, 40 m of floes: the peak at 0.1176 m of shortening, 18.8 s, 14.0 heave periods,
# +3.6% above the limit; 0.0125 m/s, 7 periods, is +6.7%)
FIRST_FAILURE = 1.5  # the contact's first failure stress over sigma_t expected on the strength
# branch (in.weak's short variant: 1.42), for the grids' speeds and run lengths only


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
    """The speed that loads two floes of `length` each to their expected first failure (the
    smaller of the buckling stress and FIRST_FAILURE sigma_t) in tb_over_t heave periods; the
    shortening to the peak is 0.735 stress x total length / E (rate_qs.csv: 0.118 m at 399
    kPa, 40 m, E = 1e8 Pa).  Returns (v, expected shortening at the first failure)."""
    stress = min(buckling_force(E, h) / h, FIRST_FAILURE * sigma_t)
    s_peak = 0.735 * stress * 2.0 * length / E
    return s_peak / (tb_over_t * heave_period(h)), s_peak


def flexural_length(E, h, rho_w=RHO_W, g=G):
    """(E h^3 / (12 rho_w g))^(1/4) (m)"""
    return (E * h ** 3 / (12.0 * rho_w * g)) ** 0.25


def floe_length(E, h):
    """The shortest floes that hold the floating-plate buckle: a half wavelength pi l between
    guided ends, 10% more, and at least 10 m (the short variant's floes)"""
    return max(10.0, round(1.1 * math.pi * flexural_length(E, h), 1))


MAP_E = (1e7, 3e7, 1e8, 3e8)          # regime.toml: E (Pa) at h_min = 0.5 m
MAP_RATIO = (3e-4, 1e-3, 3e-3, 1e-2)        # and sigma_t / E
BRANCH_RATIO = {"buckling": 1e-2, "strength": 3e-4}   # branches.toml, E = 1e8 Pa
THICKNESSES = (0.25, 0.5, 1.0, 2.0)


def write_grids():
    """regime.toml (E x sigma_t/E at h = 0.5 m), branches.toml (h_min on each branch),
    thickness_flat.toml (h_min at the deck's defaults), 3 rows, and resolution_map.toml (3-8
    rows at the defaults), flat ends, every case at its
    quasi_static_speed on floes floe_length long; a run ends a quarter of the expected
    shortening after failure (stop) or at twice that shortening (s_max: on the strength branch
    the contact crushes on, and the stress need not fall)"""
    head = ('deck = "in.two_floe"\njobs = 1\nanalyze = "/usr/bin/python3 ../../plot.py --json"\n'
            '[vars]\nseaice = "seaice"\nrows = 3\ndtfrac = 0.4\n')

    def case(E, st, h):
        v, s_peak = quasi_static_speed(E, st, h, floe_length(E, h))
        return (f"[[case]]\nE = {E:.6g}\nsigma_t = {st:.6g}\ntau_c = {2 * st:.6g}\n"
                f"h_thin = {h:g}\nlength = {floe_length(E, h):g}\nv = {v:.4g}\n"
                f"stop = {0.25 * s_peak:.3g}\ns_max = {2.0 * s_peak + v * 0.25:.3g}\n")

    with open("regime.toml", "w") as f:
        f.write("# The regime map: peak stress over E and sigma_t / E at h_min = 0.5 m, each case\n"
                "# quasi-static (written by plot.py --grids)\n" + head)
        for E in MAP_E:
            for ratio in MAP_RATIO:
                f.write(case(E, ratio * E, 0.5))
    with open("branches.toml", "w") as f:
        f.write("# Thickness exponents on each branch: E = 1e8 Pa, sigma_t / E = 1e-2 (buckling) and\n"
                "# 3e-4 (strength), each case quasi-static (written by plot.py --grids)\n" + head)
        for ratio in BRANCH_RATIO.values():
            for h in THICKNESSES:
                f.write(case(1e8, ratio * 1e8, h))
    with open("thickness_flat.toml", "w") as f:
        f.write("# The thickness law at the deck's defaults (E = 1e8 Pa, sigma_t = 5e5 Pa), flat ends,\n"
                "# each case quasi-static (written by plot.py --grids)\n" + head)
        for h in THICKNESSES:
            f.write(case(1e8, 5e5, h))
    with open("resolution_map.toml", "w") as f:
        f.write("# Resolution at the map's quasi-static set-up and the deck's defaults (E = 1e8 Pa,\n"
                "# sigma_t = 5e5 Pa, h_min = 0.5 m, floes floe_length long): rows across the thinner\n"
                "# floe (written by plot.py --grids)\n" + head.replace("rows = 3\n", ""))
        for rows in (3, 4, 5, 6, 8):
            f.write(case(1e8, 5e5, 0.5).replace("[[case]]\n", f"[[case]]\nrows = {rows}\n"))
    print("wrote regime.toml, branches.toml, thickness_flat.toml and resolution_map.toml")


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
    from seaice.plot import plt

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
    # the largest stress with every bond intact: the buckle's peak, where the record's maximum
    # can be the transient of a first break (10 rows, README: Resolution)
    intact = np.asarray(t["v_nbroken"]) == 0
    fig["peak_intact"] = float(np.max(np.asarray(stress)[intact])) if intact.any() else float("nan")
    if brk:
        x0 = brk[0][1]
        fig["first_break_x"] = x0
        i_break = int(np.argmax(t["v_nbroken"] > 0))  # the first record with a broken bond
        s_break = sh[i_break]  # the driven edge moved in by this
        # the strength branch's figures: the stress when the first bond broke and the thinner
        # floe's buckle (amplitude over h_min) then
        fig["stress_first_break"] = float(stress[i_break])
        fig["buckle_first_break"] = float(t["c_buckle[2]"][i_break]) / scene["hmin"]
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


def check_run(fig):
    """What every run with the default (strong) bonds shows: (name, passed, detail) tuples"""
    return [("elastic rise is linear (r^2)", fig.get("rise_r2", 0.0) >= LINEAR_R2,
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


def refreeze_tests(fr, fig):
    """in.refreeze's run (figures fr) against the plain run's (fig)"""
    return [("refreezing keeps the peak", abs(fr["peak"] / fig["peak"] - 1) < REFREEZE_PEAK,
             f"{fr['peak']:.4g} against {fig['peak']:.4g} Pa, within {REFREEZE_PEAK:.0%}"),
            ("refreezing raises the post-failure level", fr["level"] >= REFREEZE_LEVEL * fig["level"],
             f"{fr['level']:.4g} >= {REFREEZE_LEVEL} x {fig['level']:.4g} Pa")]


def rows_tests(f4, fig):
    """in.rows4's run (figures f4) against the plain run's (fig, 3 rows in the short variant),
    and the plain run's checks on it"""
    up = f4["peak"] / fig["peak"] - 1
    return [("3 against 4 rows: the peak rises with the resolution by less than "
             f"{ROWS_TOL:.0%}", 0.0 < up < ROWS_TOL,
             f"{f4['peak']:.4g} against {fig['peak']:.4g} Pa, {up:+.1%}")] + \
        [(f"4 rows: {n}", g, d) for n, g, d in check_run(f4)]


def weak_tests(run):
    """in.weak (weak/): bonds 17x weaker than the default break at the floe-floe contact
    before the thinner floe buckles.  The closed forms bound the stress at that first break:
    at least sigma_t / 2 (strength_force with the contact's resultant at the face's top,
    alpha = 1/2) and below half the floating-plate buckling stress."""
    fig = figures(run)[0]
    par = lammpsio.read_params(os.path.join(run, "params.txt"))
    sb = buckling_force(par["E"], fig["hmin"], par["rho_w"]) / fig["hmin"]
    lo = strength_force(par["sigma_t"], fig["hmin"], 0.5) / fig["hmin"]
    s1 = fig.get("stress_first_break", math.nan)
    return [("weak bonds: the first break is at the contact", fig.get("first_break_at") == "contact",
             f"{fig.get('first_break_at', 'no break')}, "
             f"{fig.get('first_break_contact_distance', math.nan):.3g} m from it"),
            ("weak bonds: the first break comes between sigma_t / 2 and half the buckling stress",
             lo <= s1 < 0.5 * sb, f"{lo:.4g} <= {s1:.4g} < {0.5 * sb:.4g} Pa"),
            ("weak bonds: the first break comes before any buckle",
             fig.get("buckle_first_break", math.inf) < WEAK_BUCKLE,
             f"amplitude {fig.get('buckle_first_break', math.nan):.3g} h_min < {WEAK_BUCKLE}")]


def ridge_frame(frame, scene, width):
    """ridge_shape of one snap.dump frame, the level ice being the thicker floe's up to its
    end at the start (xhi1: it is held at its outer edge) and the thinner sheet's beyond"""
    level = lambda a, b: lambda x: np.where(x < scene["xhi1"], a, b)
    return analysis.ridge_shape(frame["x"], frame["y"], frame["radius"], width,
                                level(scene["freeboard1"], scene["freeboard2"]),
                                level(scene["draft1"], scene["draft2"]))


def packing_porosity(frame, scene, width):
    """ridge_shape's porosity measure on the thicker floe's outer third in one frame (the first:
    the intact packing's own porosity), whole bins only"""
    x, y, r = frame["x"], frame["y"], frame["radius"]
    outer = x < scene["xlo1"] + (scene["xhi1"] - scene["xlo1"]) / 3
    c, top, bot, area = analysis.ridge_profile(x[outer], y[outer], r[outer], width)
    return float(1 - area[1:-1].sum() / ((top - bot)[1:-1] * width).sum())


def drag_where(run, t):
    """in.ridge -var drag_where yes (drag_where.txt in run): the drag's work estimated from its
    power sampled once per record, in total (drag_where_total, against the ledger's exact drag,
    drag_where_ledger), by the particles' speed (drag_where_slow, _mid, _fast: below 0.5 m/s,
    0.5-2 m/s, above 2 m/s, shares of the total) and in time (drag_where_before: before the
    first broken bond; drag_where_0_10, _10_60: the DRAG_WINDOWS seconds after it;
    drag_where_late: later; shares of the total)"""
    d = lammpsio.read_avetime(os.path.join(run, "drag_where.txt"))
    led = lammpsio.read_avetime(os.path.join(run, "ledger.txt"))
    time = np.asarray(d["v_tnow"])
    p = {k: np.asarray(d[f"c_dwhere[{i}]"]) * np.median(np.diff(time))
         for i, k in enumerate(("total", "slow", "mid", "fast"), 1)}
    total = p["total"].sum()
    step_fail = t["TimeStep"][int(np.argmax(np.asarray(t["v_nbroken"]) > 0))]
    t_fail = time[int(np.argmin(abs(np.asarray(d["TimeStep"]) - step_fail)))]
    a, b = DRAG_WINDOWS
    windows = dict(before=time <= t_fail, **{f"0_{a:g}": (time > t_fail) & (time <= t_fail + a),
                   f"{a:g}_{b:g}": (time > t_fail + a) & (time <= t_fail + b)},
                   late=time > t_fail + b)
    fig = dict(drag_where_total=float(total),
               drag_where_ledger=float(led["c_led[8]"][-1] - led["c_led[8]"][0]),
               drag_where_t_fail=float(t_fail))
    fig.update({f"drag_where_{k}": float(p[k].sum() / total) for k in ("slow", "mid", "fast")})
    fig.update({f"drag_where_{k}": float(p["total"][w].sum() / total) for k, w in windows.items()})
    fig.update({f"drag_where_fast_{k}": float(p["fast"][w].sum() / total)
                for k, w in windows.items()})
    return fig


def ridge_figures(run):
    """in.ridge's figures (run: its ridge/ folder): W/dPE (ridging_energy), every ledger share
    (work_share_*), the closure, and the shape of the last frame (ridge_frame, in bins of
    RIDGE_BIN particle diameters), with the keel and sail of compute seaice/ridge at the end
    (the highest and deepest particle: a piece thrown clear counts there)"""
    led = lammpsio.read_avetime(os.path.join(run, "ledger.txt"))
    scene = build.read_include(os.path.join(run, "floes.in"))
    e = analysis.ridging_energy(led)
    b = analysis.ledger_budget(led)
    fig = {k: v for k, v in e.items() if k not in ("band", "incremental_band")}
    fig["ratio_lo"], fig["ratio_hi"] = e["band"]
    fig["incremental_3rd_quarter"], fig["incremental_4th_quarter"] = e["incremental_band"]
    fig["ledger_closure"] = b["closure"]
    # the shares of the whole run, and of the second half of the shortening (the ridging after
    # the first failure and its release of elastic energy)
    s = np.asarray(led["v_shortening"])
    half = int(np.argmax(s >= 0.5 * (s[0] + s[-1])))
    dw = b["work"][-1] - b["work"][half]
    for label, share in b["shares"].items():
        key = "_".join("".join(c if c.isalnum() else " " for c in label).split())
        fig["work_share_" + key] = share
        fig["half_share_" + key] = float((b["terms"][label][-1] - b["terms"][label][half]) / dw)
    t = lammpsio.read_avetime(os.path.join(run, "stress.txt"))
    # the second half's work done in bursts (records with the stress above BURST of the run's
    # peak: the sheet loaded elastically to a new buckle), and W/dPE without them
    stress = np.asarray(t["v_stress"])[:len(s)]
    dw_rec = np.diff(b["work"][:len(stress)])
    burst = (stress[1:] > BURST * stress.max())[half:]
    fig["burst_share_half"] = float(dw_rec[half:][burst].sum() / dw)
    fig["incremental_quiet"] = float((dw - dw_rec[half:][burst].sum()) / (
        e["dpe"] - (led["c_led[6]"][half] + led["c_led[7]"][half] - led["c_led[6]"][0]
                    - led["c_led[7]"][0])))
    fig["shortening"] = float(t["v_shortening"][-1])
    fig["nbroken"] = float(t["v_nbroken"][-1])
    fig["sail_max_particle"], fig["keel_max_particle"] = (float(t["c_ridge[1]"][-1]),
                                                           float(t["c_ridge[2]"][-1]))
    frames = snapshot.read_dump(os.path.join(run, "snap.dump"))
    shape = ridge_frame(frames[-1][1], scene, RIDGE_BIN * scene["diameter"])
    shape["porosity_level"] = packing_porosity(frames[0][1], scene, RIDGE_BIN * scene["diameter"])
    for k, v in shape.items():
        if isinstance(v, tuple):
            fig[k + "_left"], fig[k + "_right"] = v
        else:
            fig[k] = v
    fig["hmin"], fig["h_thick"] = scene["hmin"], scene["h1"]
    if os.path.exists(os.path.join(run, "drag_where.txt")):
        fig.update(drag_where(run, t))
    return fig, led, t, frames, scene


def plot_ridge(run):
    """plot.py --ridge DIR: the figures, ridge.png (work, potential energy and the ridge's
    height and depth against shortening) and ridge_snapshots.png (the stages)"""
    fig, led, t, frames, scene = ridge_figures(run)
    if "--json" in sys.argv:
        print(json.dumps(fig))
        return
    print("  ".join(f"{k} = {v:.4g}" for k, v in fig.items()))
    from seaice.plot import plt

    s = np.asarray(led["v_shortening"])
    col = lambda k: np.asarray(led[f"c_led[{k}]"]) - led[f"c_led[{k}]"][0]
    steps = np.array([fr[0] for fr in frames])
    s_frames = np.interp(steps, t["TimeStep"], t["v_shortening"])
    def shape(frame):  # NaN before the ridge forms
        try:
            return ridge_frame(frame, scene, RIDGE_BIN * scene["diameter"])
        except ValueError:
            return dict(sail=math.nan, keel=math.nan, width=math.nan)

    shapes = [shape(fr[1]) for fr in frames]
    f, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    a1.plot(s, col(16) / 1e3, "k-", label="edges' work W")
    a1.plot(s, (col(6) + col(7)) / 1e3, "tab:blue", label="potential energy gain dPE")
    a1.plot(s, col(8) / 1e3, "tab:red", label="drag")
    a1.set_xlabel("shortening (m)")
    a1.set_ylabel("energy (kJ/m)")
    a1.legend(fontsize=8)
    a1.set_title(f"W/dPE = {fig['ratio']:.3g} at the end ({fig['ratio_lo']:.3g}-"
                 f"{fig['ratio_hi']:.3g} over the last quarter)", fontsize=9)
    a2.plot(s_frames, [sh["sail"] for sh in shapes], "tab:orange", label="sail height")
    a2.plot(s_frames, [sh["keel"] for sh in shapes], "tab:blue", label="keel depth")
    a2.plot(s_frames, [sh["width"] for sh in shapes], "k--", lw=0.8, label="ridge width")
    a2.set_xlabel("shortening (m)")
    a2.set_ylabel("m")
    a2.legend(fontsize=8)
    f.tight_layout()
    f.savefig("ridge.png", dpi=120)
    picks = sorted({int(np.argmin(abs(s_frames - q * s_frames[-1]))) for q in RIDGE_STAGES})
    xr = fig["x_ridge"]
    # framed on the final ridge: the pieces the first failure throws deep are left out
    keel, sail = max(fig["keel"], scene["draft1"]), max(fig["sail"], scene["freeboard1"])
    titles = [f"shortening {s_frames[k]:.1f} m: sail {shapes[k]['sail']:.2f} m, keel "
              f"{shapes[k]['keel']:.2f} m, width {shapes[k]['width']:.1f} m" for k in picks]
    snapshot.panel(frames, picks, "ridge_snapshots.png", titles=titles,
                   xlim=(xr - RIDGE_NEAR, xr + RIDGE_NEAR), ylim=(-keel - 1.0, sail + 0.5))
    print("wrote ridge.png and ridge_snapshots.png")


def print_ridge_table(csv, keys=("h_thin", "mu")):
    """plot.py --ridge-table CSV [KEY ...]: a ridge sweep (ridge.toml, ridge_why.toml) as the
    README's table, the cases named by the columns KEY"""
    t = lammpsio.read_csv(csv)
    rows = [{c: t[c][k] for c in t} for k in range(len(t["status"]))]
    print(f"| {' | '.join(keys)} | W/dPE, 2nd half (3rd, 4th quarter) | without bursts "
          "(bursts' share of W) | W/dPE, whole run | "
          "friction / dPE, 2nd half | drag share: run, 2nd half | sail (m) | keel (m) | "
          "keel/sail | sail, keel angle (deg) | porosity (packing) | width (m) | closure | "
          "CPU (s) |")
    print("|" + "---|" * (len(keys) + 13))
    for r in rows:
        name = " | ".join(f"{r[k]:g}" if k in r and not isinstance(r[k], str) else
                          str(r.get(k, "-")) for k in keys)
        if r.get("status") != "ok":
            print(f"| {name} | {r.get('status')} |")
            continue
        g = lambda k: float(r.get(k, math.nan))
        fr = g("half_share_contact_friction") / g("half_share_potential_gravity_buoyancy")
        print(f"| {name} | {g('incremental'):.2f} ({g('incremental_3rd_quarter'):.2f}, "
              f"{g('incremental_4th_quarter'):.2f}) | {g('incremental_quiet'):.2f} "
              f"({g('burst_share_half'):.0%}) | {g('ratio'):.1f} | {fr:.2f} | "
              f"{g('drag_share'):.1%}, {g('half_share_drag'):.1%} | {g('sail'):.2f} | "
              f"{g('keel'):.2f} | {g('keel_over_sail'):.1f} | {g('sail_angle'):.0f}, "
              f"{g('keel_angle'):.0f} | {g('porosity'):.2f} ({g('porosity_level'):.2f}) | "
              f"{g('width'):.1f} | {g('ledger_closure'):.1e} | {g('cpu_s'):.0f} |")
    if "drag_where_total" not in t:
        return
    a, b = DRAG_WINDOWS
    print(f"\n| {' | '.join(keys)} | drag (J/m): ledger, sampled | before the first failure | "
          f"0-{a:g} s after it | {a:g}-{b:g} s | later | above 2 m/s (of it 0-{a:g} s) | "
          "0.5-2 m/s | below 0.5 m/s |")
    print("|" + "---|" * (len(keys) + 8))
    for r in rows:
        if r.get("status") != "ok":
            continue
        name = " | ".join(f"{r[k]:g}" if k in r and not isinstance(r[k], str) else
                          str(r.get(k, "-")) for k in keys)
        g = lambda k: float(r.get("drag_where_" + k, math.nan))
        print(f"| {name} | {g('ledger'):.3g}, {g('total'):.3g} | {g('before'):.1%} | "
              f"{g(f'0_{a:g}'):.1%} | {g(f'{a:g}_{b:g}'):.1%} | {g('late'):.1%} | "
              f"{g('fast'):.1%} ({g(f'fast_0_{a:g}'):.1%}) | {g('mid'):.1%} | {g('slow'):.1%} |")


ENSEMBLE_KEYS = ("incremental", "incremental_quiet", "keel_over_sail", "sail", "keel",
                 "porosity", "drag_share")  # --ridge-ensemble: the figures given per cell
ENSEMBLE_NAMES = ("W/dPE, 2nd half", "without bursts", "keel/sail", "sail (m)", "keel (m)",
                  "porosity", "drag share")


def ridge_ensemble(rows, confidence=0.95, speeds=None):
    """The realisations of each cell (rows of a ridge sweep with the same h_thin, mu and v,
    other seed or imperfect): per cell and figure of ENSEMBLE_KEYS its mean_interval; and per
    figure the relative spread of one realisation pooled over the cells (relative_spread; over
    the cells at the speeds v in `speeds` only, if given), with the t quantile of its degrees
    of freedom.  Returns (cells, spreads): cells maps (h_thin, mu, v) to {key: mean_interval
    dict}, spreads maps a key to (spread, dof, t)."""
    groups = {}
    for r in rows:
        if r.get("status") == "ok":
            groups.setdefault((float(r["h_thin"]), float(r["mu"]), float(r["v"])), []).append(r)
    cells = {c: {k: analysis.mean_interval([float(r[k]) for r in g], confidence)
                 for k in ENSEMBLE_KEYS} for c, g in groups.items()}
    pooled = [g for c, g in groups.items() if speeds is None or c[2] in speeds]
    spreads = {}
    for k in ENSEMBLE_KEYS:
        s, dof = analysis.relative_spread([[float(r[k]) for r in g] for g in pooled])
        spreads[k] = (s, dof, analysis.t_quantile((1 + confidence) / 2, dof))
    return cells, spreads


def ridge_speed_limit(rows, confidence=0.95, key="incremental"):
    """W/dPE of the second half (`key`) at v -> 0 for every (h_thin, mu) run at two or more
    speeds v (failed runs left out): the line W/dPE = a + b v fitted over the single
    realisations (analysis.line_limit: a with its t interval, the slope b with its own); the
    mean over all speeds and over the two slowest (mean_interval: the limit if W/dPE does not
    depend on v, there); and each halving's change, faster to slower (analysis.welch_test on
    the realisations at the two speeds, where each has 2 or more).  Returns {(h_thin, mu):
    dict(line=line_limit dict, flat=, slowest=mean_interval dicts, speeds, steps=[(v_fast,
    v_slow, mean_fast, mean_slow, welch_test tuple or None)])}."""
    groups = {}
    for r in rows:
        if r.get("status") == "ok":
            groups.setdefault((float(r["h_thin"]), float(r["mu"])), []).append(r)
    out = {}
    for cell, g in groups.items():
        v = np.array([float(r["v"]) for r in g])
        w = np.array([float(r[key]) for r in g])
        speeds = sorted(set(v))
        if len(speeds) < 2:
            continue
        steps = []
        for fast, slow in zip(speeds[:0:-1], speeds[-2::-1]):
            a, b = w[v == fast], w[v == slow]
            test = analysis.welch_test(b, a) if len(a) > 1 and len(b) > 1 else None
            steps.append((fast, slow, float(a.mean()), float(b.mean()), test))
        out[cell] = dict(line=analysis.line_limit(v, w, 0.0, confidence),
                         flat=analysis.mean_interval(w, confidence),
                         slowest=analysis.mean_interval(w[v <= speeds[1]], confidence),
                         speeds=speeds, steps=steps)
    return out


def plot_ridge_speed(rows, cells, limits, output="ridge_speed_limit.png"):
    """W/dPE of the second half against the push speed, a panel per friction: each
    realisation (rows), each speed's mean (cells, ridge_ensemble's; with its 95% interval from 3
    realisations up), and per thickness the line a + b v (limits, ridge_speed_limit's of the
    incremental W/dPE) with its 95% interval at v = 0; the thicknesses drawn a little apart
    along v."""
    from seaice.plot import plt

    mus = sorted({mu for _, mu in limits})
    if not mus:
        return
    fig, axes = plt.subplots(1, len(mus), figsize=(5.2 * len(mus), 4.2), sharey=True,
                             squeeze=False)
    top = 0.0
    for ax, mu in zip(axes[0], mus):
        for k, h in enumerate(sorted({h for h, m in limits if m == mu})):
            colour, dv = f"C{k}", 0.0008 * (k - 1)
            mine = [r for r in rows if r.get("status") == "ok" and float(r["h_thin"]) == h
                    and float(r["mu"]) == mu]
            w = [float(r["incremental"]) for r in mine]
            top = max(top, max(w))
            ax.plot([float(r["v"]) + dv for r in mine], w, ".", color=colour, alpha=0.5, ms=5)
            for (hc, mc, v), c in sorted(cells.items()):
                if hc == h and mc == mu:
                    m = c["incremental"]
                    bar = None if m["n"] < 3 else [[m["mean"] - m["lo"]], [m["hi"] - m["mean"]]]
                    ax.errorbar(v + dv, m["mean"], yerr=bar, fmt="o", color=colour, capsize=3,
                                ms=6)
            e = limits[(h, mu)]
            ln, vmax = e["line"], e["speeds"][-1]
            ax.plot([dv, vmax + dv], [ln["y0"], ln["y0"] + ln["b"] * vmax], "-", color=colour,
                    lw=1)
            ax.errorbar(dv, ln["y0"], yerr=[[ln["y0"] - ln["lo"]], [ln["hi"] - ln["y0"]]],
                        fmt="s", color=colour, capsize=3, mfc="none",
                        label=f"h = {h:g} m: {ln['y0']:.2g} ({ln['lo']:.2g}-{ln['hi']:.2g}) at "
                              f"v -> 0, n = {ln['n']}")
        ax.set_xlabel("push speed v (m/s)")
        ax.set_title(f"mu = {mu:g}: realisations (dots), means (95% from n = 3), line to v = 0",
                     fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
        ax.set_xlim(-0.004, None)
    axes[0][0].set_ylim(0.0, 1.3 * top)
    axes[0][0].set_ylabel("W/dPE, second half of the shortening")
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print(f"wrote {output}")


def _read_rows(csv):
    t = lammpsio.read_csv(csv)
    return [{c: t[c][k] for c in t} for k in range(len(t["status"]))]


def print_ridge_ensemble(csvs, table=None):
    """plot.py --ridge-ensemble CSV [CSV ...] [--table TABLE]: the realisations in the CSVs
    (ridge_seeds.toml, ridge_spread.toml) per cell, their means with 95% intervals and the
    pooled relative spread of one realisation; the spread of the other CSVs' cells against the
    first's (the F test, analysis.spread_test), at TABLE's speeds if given; W/dPE, with and
    without the bursts, at v -> 0 where a cell ran at two or more speeds, and each halving's
    change (ridge_speed_limit); with TABLE (a sweep of one
    realisation per cell, ridge_slow.csv) its W/dPE and keel/sail with the 95% interval of the
    spread pooled over the cells at TABLE's speeds, value (1 -+ t spread)"""
    parts = [_read_rows(c) for c in csvs]
    rows = [r for p in parts for r in p]
    cells, spreads = ridge_ensemble(rows)
    print("| h_thin | mu | v | n | W/dPE, 2nd half: s / mean | " + " | ".join(
        f"{n}: mean (95%)" for n in ENSEMBLE_NAMES) + " |")
    print("|" + "---|" * (5 + len(ENSEMBLE_KEYS)))
    for (h, mu, v), c in sorted(cells.items(), key=lambda kv: (kv[0][1], -kv[0][0], -kv[0][2])):
        w = c["incremental"]
        print(f"| {h:g} | {mu:g} | {v:g} | {w['n']} | {w['std'] / w['mean']:.1%} | " + " | ".join(
            "{0} ({1}-{2})".format(*(format(c[k][q], ".1%" if k == "drag_share" else ".3g")
                                     for q in ("mean", "lo", "hi"))) for k in ENSEMBLE_KEYS)
            + " |")
    print("\nrelative spread of one realisation (pooled over the cells; dof, t_0.975):")
    for k, n in zip(ENSEMBLE_KEYS, ENSEMBLE_NAMES):
        s, dof, q = spreads[k]
        print(f"  {n}: {s:.1%} ({dof} dof, t = {q:.3f}): one realisation -+ {q * s:.1%}")
    speeds = None if table is None else {float(v) for v in lammpsio.read_csv(table)["v"]}
    if len(parts) > 1:
        ref, ref_dof, _ = ridge_ensemble(parts[0], speeds=speeds)[1]["incremental"]
        where = f" at {sorted(speeds)} m/s" if speeds else ""
        print(f"\nW/dPE's spread of one realisation in {csvs[0]}'s cells{where}: {ref:.1%} "
              f"({ref_dof} dof); against it (F test of the variance ratio, two-sided p):")
        for name, p in zip(csvs[1:], parts[1:]):
            c = ridge_ensemble(p)[0]
            for (h, mu, v), m in sorted(c.items()):
                w = m["incremental"]
                if w["n"] > 1:
                    f, pv = analysis.spread_test(w["std"] / w["mean"], w["n"] - 1, ref, ref_dof)
                    print(f"  h_thin {h:g}, mu {mu:g}, v {v:g}: {w['std'] / w['mean']:.1%} "
                          f"({w['n'] - 1} dof), F = {f:.2f}, p = {pv:.2f}")
            s, dof, _ = ridge_ensemble(p)[1]["incremental"]
            f, pv = analysis.spread_test(s, dof, ref, ref_dof)
            print(f"  {name}'s cells pooled: {s:.1%} ({dof} dof), F = {f:.2f}, p = {pv:.2f}")
    limits = {key: ridge_speed_limit(rows, key=key) for key in ENSEMBLE_KEYS[:2]}
    plot_ridge_speed(rows, cells, limits["incremental"])
    for key, what in zip(ENSEMBLE_KEYS[:2], ENSEMBLE_NAMES[:2]):
        if not limits[key]:
            break
        print(f"\n{what} at v -> 0 (95%): the line a + b v over the realisations; the mean over "
              "the speeds, and over the two slowest; each halving of the speed (the slower mean "
              "against the faster, Welch's t)")
        for (h, mu), e in sorted(limits[key].items()):
            ln, fl, sl = e["line"], e["flat"], e["slowest"]
            print(f"  h_thin {h:g}, mu {mu:g}, v {e['speeds']}: line {ln['y0']:.3g} "
                  f"({ln['lo']:.3g}-{ln['hi']:.3g}), slope {ln['b']:.3g} ({ln['b_lo']:.3g} to "
                  f"{ln['b_hi']:.3g}) per m/s, n = {ln['n']}; mean {fl['mean']:.3g} "
                  f"({fl['lo']:.3g}-{fl['hi']:.3g}); two slowest {sl['mean']:.3g} "
                  f"({sl['lo']:.3g}-{sl['hi']:.3g}, n = {sl['n']})")
            for fast, slow, ma, mb, test in e["steps"]:
                p = "" if test is None else \
                    f", t = {test[1]:.2f} on {test[2]:.1f} dof, p = {test[3]:.2f}"
                print(f"    {fast:g} -> {slow:g} m/s: {ma:.3g} -> {mb:.3g} ({mb / ma - 1:+.0%}){p}")
    if table is None:
        return
    t = lammpsio.read_csv(table)
    spreads = ridge_ensemble(rows, speeds=speeds)[1]
    s, dof, q = spreads["incremental"]
    print(f"\nat TABLE's speed(s) {sorted(speeds)}: W/dPE's spread {s:.1%} ({dof} dof, t = "
          f"{q:.3f}), without bursts {spreads['incremental_quiet'][0]:.1%}, keel/sail "
          f"{spreads['keel_over_sail'][0]:.1%}")
    print("\n| h_thin | mu | W/dPE, 2nd half (95%, from the spread) | without bursts (95%) | "
          "keel/sail (95%) |")
    print("|---|---|---|---|---|")
    for k in range(len(t["status"])):
        if t["status"][k] != "ok":
            continue
        def band(key):
            x, (s, _, q) = float(t[key][k]), spreads[key]
            return f"{x:.2f} ({x * (1 - q * s):.2f}-{x * (1 + q * s):.2f})"
        print(f"| {t['h_thin'][k]:g} | {t['mu'][k]:g} | {band('incremental')} | "
              f"{band('incremental_quiet')} | {band('keel_over_sail')} |")


def ridge_tests(run):
    """in.ridge (ridge/): the sheet broke, the ridging work over the potential-energy gain is
    finite and above 1 (the work feeds the potential energy and every dissipation, all >= 0,
    and the kinetic and elastic energy left), and the ledger closes within RIDGE_LEDGER_TOL of
    the work"""
    fig = ridge_figures(run)[0]
    r = fig["ratio"]
    return [("ridge: W/dPE is finite and above 1", math.isfinite(r) and r > 1.0,
             f"W/dPE = {r:.4g} (W {fig['work']:.4g}, dPE {fig['dpe']:.4g} J/m)"),
            ("ridge: the energy ledger closes with the edges' work",
             fig["ledger_closure"] < RIDGE_LEDGER_TOL,
             f"total within {fig['ledger_closure']:.2g} of the work < {RIDGE_LEDGER_TOL}"),
            ("ridge: the sheet broke", fig["nbroken"] > 0, f"{fig['nbroken']:.0f} bonds broken")]


def check(run=".", plain=None):
    """plot.py --check [--plain DIR]: the plain run in RUN_DIR and the variants whose folders
    are there (refreeze/: in.refreeze, rows4/: in.rows4, weak/: in.weak); refreeze/ and rows4/
    are compared with the plain run, RUN_DIR's own or DIR's"""
    sub = {k: os.path.join(run, k) for k in ("refreeze", "rows4", "weak", "ridge")}
    has = {k: os.path.exists(os.path.join(d, "stress.txt")) for k, d in sub.items()}
    here = os.path.exists(os.path.join(run, "stress.txt"))
    tests = check_run(figures(run)[0]) if here else []
    plain = run if here else plain
    if (has["refreeze"] or has["rows4"]) and plain is None:
        sys.exit(f"plot.py: {run} holds a variant's run only (refreeze/ or rows4/): give the plain "
                 "run of in.two_floe with --plain DIR (or run the decks in one folder)")
    fig = figures(plain)[0] if plain is not None else None
    if has["refreeze"]:
        tests += refreeze_tests(figures(sub["refreeze"])[0], fig)
    if has["rows4"]:
        tests += rows_tests(figures(sub["rows4"])[0], fig)
    if has["weak"]:
        tests += weak_tests(sub["weak"])
    if has["ridge"]:
        tests += ridge_tests(sub["ridge"])
    if not tests:
        print(f"FAIL nothing to check: no stress.txt in {run} or its variants' folders")
        return False
    return analysis.report(tests)


def plot_thickness(csvs, E=1.0e8, rho_w=1025.0, kic=1.285e6):
    """peak force per metre against h_min from sweep tables, fitted per (table, rows), beside
    K_Ic h^1.5 (Hopkins's K_Ic) and the floating-plate buckling force 2 sqrt(rho_w g E h^3/12)"""
    from seaice.plot import plt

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


def regime_rows(csv):
    """The ok cases of a regime or branch sweep as dicts, each with the closed forms' numbers:
    sigma_b (the buckling stress), s = sigma_t h / F_b (the strength parameter: the buckling
    branch lies at s > 6 alpha - 1) and the first failure's stress over sigma_t"""
    t = lammpsio.read_csv(csv)
    rows = []
    for k in range(len(t["status"])):
        if t["status"][k] != "ok":
            continue
        r = {c: t[c][k] for c in t}
        h = float(r["h_thin"])
        r["sigma_b"] = buckling_force(float(r["E"]), h) / h
        r["s"] = float(r["sigma_t"]) / r["sigma_b"]
        r["first_over_sigma_t"] = float(r.get("stress_first_break", math.nan)) / float(r["sigma_t"])
        if r.get("first_break_at") not in ("contact", "inside", "edge"):
            r["first_break_at"] = "no break"  # none within the run (s_max)
        rows.append(r)
    return rows


def fit_alpha(rows, confidence=0.95):
    """alpha of the strength branch from the cases whose first break is at the contact below
    half the buckling stress: 1 / (6 alpha - 1) = the mean of sigma_first / sigma_t, with its
    Student's t interval.  Returns (alpha, alpha_lo, alpha_hi, n, mean, mean_lo, mean_hi)."""
    q = np.array([r["first_over_sigma_t"] for r in rows if r.get("first_break_at") == "contact"
                  and r["stress_first_break"] < 0.5 * r["sigma_b"]])
    mi = analysis.mean_interval(q, confidence)
    to_alpha = lambda x: (1.0 + 1.0 / x) / 6.0  # noqa: E731
    return (to_alpha(mi["mean"]), to_alpha(mi["hi"]), to_alpha(mi["lo"]), mi["n"], mi["mean"],
            mi["lo"], mi["hi"])


def print_resolution(csv):
    """A resolution sweep's table (rows, particle size d, peak, first break, post-failure
    level, CPU) and Richardson's extrapolation to d -> 0 on its three finest"""
    t = lammpsio.read_csv(csv)
    ok = t["status"] == "ok"
    rows = np.array(t["rows"][ok], float)
    d = 0.5 / (1 + (rows - 1) * math.sin(math.pi / 3))
    order = np.argsort(rows)
    print("| rows (d, m) | peak (kPa) | against the finest | first break | broken at the peak | "
          "post-failure level (Pa) | CPU (s) |")
    print("|---|---|---|---|---|---|---|")
    pk = np.array(t["peak"][ok], float)
    for i in order:
        print(f"| {rows[i]:.0f} ({d[i]:.3f}) | {pk[i] / 1e3:.1f} | {pk[i] / pk[order[-1]] - 1:+.1%} | "
              f"{t['first_break_at'][ok][i]} | {float(t['nbroken_at_peak'][ok][i]):.0f} | "
              f"{float(t['level'][ok][i]):.0f} | {float(t['cpu_s'][ok][i]):.0f} |")
    fine = order[-3:]
    r = analysis.richardson(d[fine], pk[fine])
    print(f"Richardson on rows {', '.join(f'{rows[i]:.0f}' for i in fine)}: f0 = {r['f0'] / 1e3:.1f} "
          f"kPa, order {r['p']:.3f}, error band {r['err'] / 1e3:.1f} kPa")


def plot_regime(csv, kic=1.285e6):
    """regime.png and a table: the peak and the first failure's stress over the buckling
    stress against s = sigma_t h / F_b (both branches and their crossover from the closed
    forms), and the map over E and sigma_t / E with the first failure's place"""
    from matplotlib.colors import LogNorm
    from seaice.plot import plt

    rows = regime_rows(csv)
    alpha, alo, ahi, n, m, mlo, mhi = fit_alpha(rows)
    k = 6 * alpha - 1
    print(f"strength branch: sigma_first / sigma_t = {m:.3f} ({mlo:.3f}-{mhi:.3f}, 95%, n = {n}),"
          f" alpha = {alpha:.3f} ({alo:.3f}-{ahi:.3f}); crossover at s = 6 alpha - 1 = {k:.3f}")
    print("| E (Pa) | sigma_t / E | sigma_t (kPa) | s | v (m/s) | first failure (kPa) | at | "
          "buckle then (h) | peak (kPa) | peak / sigma_b | broken at the peak | CPU (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: (float(r["E"]), float(r["sigma_t"]))):
        print(f"| {float(r['E']):.0e} | {float(r['sigma_t']) / float(r['E']):.0e} | "
              f"{float(r['sigma_t']) / 1e3:.0f} | {r['s']:.2f} | {float(r['v']):.3g} | "
              f"{float(r['stress_first_break']) / 1e3:.1f} | {r['first_break_at']} | "
              f"{float(r['buckle_first_break']):.2g} | {float(r['peak']) / 1e3:.1f} | "
              f"{float(r['peak']) / r['sigma_b']:.3f} | {float(r['nbroken_at_peak']):.0f} | "
              f"{float(r['cpu_s']):.0f} |")
    marks = {"contact": "s", "inside": "o", "edge": "^", "no break": "D"}
    f, (a1, a2) = plt.subplots(1, 2, figsize=(11.5, 5.2))
    ss = np.geomspace(min(r["s"] for r in rows) / 1.5, max(r["s"] for r in rows) * 1.5, 200)
    a1.loglog(ss, np.minimum(1.0, ss / k), "k-", lw=1,
              label=f"closed forms: min(1, s / (6 alpha - 1)), alpha = {alpha:.3f}")
    a1.axvline(k, color="0.6", ls=":", lw=1)
    for place, mk in marks.items():
        sel = [r for r in rows if r.get("first_break_at") == place]
        if sel:
            a1.loglog([r["s"] for r in sel], [float(r["peak"]) / r["sigma_b"] for r in sel], mk,
                      mfc="none", color="tab:blue", label=f"peak, first failure {place}")
            a1.loglog([r["s"] for r in sel],
                      [float(r["stress_first_break"]) / r["sigma_b"] for r in sel], mk,
                      color="tab:red", ms=4, label=f"first failure, {place}")
    a1.set_xlabel("s = sigma_t h / F_b")
    a1.set_ylabel("stress / buckling stress sqrt(rho_w g E h / 3)")
    a1.legend(fontsize=7)
    Es = np.array([float(r["E"]) for r in rows])
    rat = np.array([float(r["sigma_t"]) / float(r["E"]) for r in rows])
    pk = np.array([float(r["peak"]) for r in rows]) / 1e3
    for place, mk in marks.items():
        sel = np.array([r.get("first_break_at") == place for r in rows])
        if sel.any():
            sc = a2.scatter(Es[sel], rat[sel], c=pk[sel], marker=mk, s=90, cmap="viridis",
                            norm=LogNorm(pk.min(), pk.max()),
                            label=f"first failure {place}", edgecolors="k")
    f.colorbar(sc, ax=a2, label="peak stress (kPa)")
    e_line = np.geomspace(Es.min() / 1.5, Es.max() * 1.5, 100)
    h = float(rows[0]["h_thin"])
    a2.loglog(e_line, k * np.sqrt(RHO_W * G * h / (3 * e_line)), "k-", lw=1,
              label="crossover sigma_t / E = (6 alpha - 1) sqrt(rho_w g h / (3 E))")
    e_h = 3 * kic ** 2 / (RHO_W * G)
    a2.axvline(e_h, color="tab:red", ls="--", lw=1,
               label=f"Hopkins's K_Ic = sqrt(rho_w g E / 3): E = {e_h:.2g} Pa")
    a2.set_xscale("log")
    a2.set_yscale("log")
    a2.set_xlabel("E (Pa)")
    a2.set_ylabel("sigma_t / E")
    a2.set_title(f"h_min = {h:g} m: F = K h^1.5 (the paper's law) on the buckling side", fontsize=9)
    a2.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, -0.14), ncol=2)
    f.tight_layout()
    f.savefig("regime.png", dpi=120)
    print("wrote regime.png")


def fit_k(h, force, exponent=1.5, confidence=0.95):
    """K of force = K h^exponent with the exponent fixed: the mean of log(force / h^exponent)
    and its Student's t interval (n - 1 degrees of freedom).  Returns (K, K_lo, K_hi)."""
    mi = analysis.mean_interval(np.log(np.asarray(force, float) / np.asarray(h, float) **
                                       exponent), confidence)
    return tuple(math.exp(mi[k]) for k in ("mean", "lo", "hi"))


def plot_branches(csv):
    """The thickness exponent of the peak force and of the first failure's force on each
    branch (the cases grouped by sigma_t / E), with 95% intervals"""
    rows = regime_rows(csv)
    for ratio in sorted({float(r["sigma_t"]) / float(r["E"]) for r in rows}):
        sel = [r for r in rows if abs(float(r["sigma_t"]) / float(r["E"]) / ratio - 1) < 1e-6]
        h = np.array([float(r["h_thin"]) for r in sel])
        for key in ("force_peak", "stress_first_break"):
            y = np.array([float(r[key]) for r in sel]) * (1.0 if key == "force_peak" else h)
            if np.sum(np.isfinite(y)) < 3:
                continue  # too few runs with a break for a fit with an interval
            fit = analysis.powerlaw_fit(h, y)
            print(f"sigma_t / E = {ratio:g}: {key.replace('stress', 'force')} = {fit['a']:.3g} "
                  f"h^{fit['b']:.3f} (95%: {fit['b_lo']:.3f}-{fit['b_hi']:.3f}, n = {fit['n']}); "
                  f"h = {', '.join(f'{x:g}' for x in h)}: {', '.join(f'{x:.3g}' for x in y)}; "
                  f"first failure {', '.join(r['first_break_at'] for r in sel)}")
        E = float(sel[0]["E"])
        k, klo, khi = fit_k(h, [float(r["force_peak"]) for r in sel])
        kb = buckling_force(E, 1.0)
        over = [float(r["force_peak"]) / buckling_force(E, x) for r, x in zip(sel, h)]
        print(f"  peak force = K h^1.5: K = {k:.3g} ({klo:.3g}-{khi:.3g}, 95%) Pa m^1/2; "
              f"sqrt(rho_w g E / 3) = {kb:.3g}; peak / F_b = "
              f"{', '.join(f'{x:.3f}' for x in over)}")


def plot_errors(pairs):
    """relative errors of each sweep's cases against its reference case, against CPU time"""
    from seaice.plot import plt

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
    if "--regime" in sys.argv:
        plot_regime(sys.argv[sys.argv.index("--regime") + 1])
        return
    if "--resolution-table" in sys.argv:
        print_resolution(sys.argv[sys.argv.index("--resolution-table") + 1])
        return
    if "--branches" in sys.argv:
        for csv in sys.argv[sys.argv.index("--branches") + 1:]:
            plot_branches(csv)
        return
    if "--rate" in sys.argv:
        for csv in sys.argv[sys.argv.index("--rate") + 1:]:
            print_rate(csv)
        return
    if "--resolution" in sys.argv:
        rest = sys.argv[sys.argv.index("--resolution") + 1:]
        plot_resolution(rest[:-2], rest[-2], rest[-1])
        return
    if "--ridge" in sys.argv:
        plot_ridge(sys.argv[sys.argv.index("--ridge") + 1])
        return
    if "--ridge-table" in sys.argv:
        rest = sys.argv[sys.argv.index("--ridge-table") + 1:]
        print_ridge_table(rest[0], *([tuple(rest[1:])] if rest[1:] else []))
        return
    if "--ridge-ensemble" in sys.argv:
        rest = sys.argv[sys.argv.index("--ridge-ensemble") + 1:]
        table = rest[rest.index("--table") + 1] if "--table" in rest else None
        print_ridge_ensemble([a for a in rest if not a.startswith("--") and a != table], table)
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
    if "--check" in sys.argv:
        sys.exit(0 if check(run, plain) else 1)
    if not os.path.exists(os.path.join(run, "stress.txt")) and \
            os.path.exists(os.path.join(run, "refreeze", "stress.txt")):
        run = os.path.join(run, "refreeze")  # in.refreeze ran here, in.two_floe not yet
    fig, t, brk = figures(run)
    if "--json" in sys.argv:
        print(json.dumps(fig))
        return
    print("  ".join(f"{k} = {v:.4g}" for k, v in fig.items() if isinstance(v, float)))

    from seaice.plot import plt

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
