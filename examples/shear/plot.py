#!/usr/bin/env python3
"""Simple shear of a floe field over K_Ic (Fig. S4): shear and normal stress on the moving row
against shear strain, the fraction of failed contacts, and the orientation of the failed and
the intact contacts of the last state (orientation tensor Q = <n n>: its major axis angle from
+x and its anisotropy lambda1 - lambda2); the coarse-grained deformation over the steady part
(seaice.localisation: the share of the ice area carrying half of it, the bands' angle and
width on 100, 200 and 400 m cells) beside the heat, and the sizes of the shear-stress drops.
The top wall moves along +x, so the shear's compression axis lies at -45 degrees (135) and
its extension axis at +45.

  python3 plot.py [DIR ...] [--check | --json] [--csv CSV] [--prefix P]
  python3 plot.py --rate TABLE.csv [--prefix P]

Each DIR (default .) is a run folder (stress_NAME.dat, final_NAME.dump, pairs_NAME.dump,
flags_NAME.dump, field.data.in of in.shear) or a folder of run folders (a sweep's kic.runs).
K_Ic is read from NAME = k<K_Ic>[_plane|_servo][_redist] or from the folder name kic=<K_Ic>.  Without
--check: writes shear_stress.png, snapshots.png, localisation.png, drops.png and the figures as CSV (--csv, default shear.csv) into the
current folder; a servo run's figures add tau / sigma's range over the blocks of the steady
part and its parts from the energy ledger (ratio_parts).  With --rate: the quasi-static stress
ratio per K_Ic fitted to a table of servo runs at several speeds (rate_fits).  With --json: the
figures of the one run in DIR.  With --check: exits 1 unless
the runs (the short variants: in.shear*, -var short 1) show: no failure without ridging,
failures with it; a shear stress without ridging above STRESS_RATIO times the one with it;
the intact (load-bearing) contacts' major axis of the jammed run (K_Ic = 0) within ANGLE_TOL
of the compression axis (-45 degrees), with an anisotropy of at least MIN_ANISOTROPY; without
redistribution the energy ledger's total in the shear within LEDGER_TOL of the walls' work; with
the servo (wall = servo) the normal stress over the steady part within SERVO_TOL of its target
and the field sheared through its depth (the mean deformation per floe per unit imposed shear
strain at least MIN_INSIDE).  The
other axes are printed, not checked: the failed contacts' is not along the compression axis
in the full runs (README), and the intact contacts' of a ridging short variant is chaotic (the
same run on three builds that differ only in the round-off of fix buoyancy/drag gave -32, -34
and -6 degrees with anisotropies 0.16, 0.08 and 0.02: the few intact contacts of a 300-floe
field at strain 0.3 are not a fabric).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio, localisation, plot, snapshot, sweep  # noqa: E402
from seaice.plot import plt  # noqa: E402  (pyplot, Agg)

STRESS_RATIO = 5.0      # jammed (K_Ic = 0) over ridging shear stress, at least
ANGLE_TOL = 30.0        # degrees from the compression axis (-45)
MIN_ANISOTROPY = 0.05   # measured on the short variants: 0.078 (K_Ic = 0), 0.156 (1.285e6)
STEADY = 0.5            # the steady part of the record: the last half of the shear strain
WINDOW = 0.02           # of shear strain: the displacements of the deformation field
LEDGER_TOL = 0.01       # the ledger's total within this fraction of the walls' work
SERVO_TOL = 0.25        # the servo's normal stress (steady median) off its target, at most: the
                        # short variant at 2 m/s measured 0.86 of it (without the servo's
                        # integral, 0.37 of a 3e3 Pa target; the rows at a fixed distance do not
                        # hold one at all)
MIN_INSIDE = 0.3        # mean deformation per floe over the imposed shear, with the servo's rows
                        # (planes with friction: 0.002-0.005 in the full runs, README)
PARTS_TOL = 0.02        # the ledger's parts of tau / sigma (ratio_parts) off the measured mean
                        # ratio, at most, with the servo (the short variant: 1.2e-3)
BLOCKS = 5              # blocks of the steady part: the spread of tau / sigma over them
D2 = 2.326              # the mean range of 5 normal samples over their standard deviation


def figures(kic, folder, name):
    t = lammpsio.read_avetime(os.path.join(folder, f"stress_{name}.dat"))
    gamma, tau, sigma = t["v_gamma"], t["v_tau"], t["v_sigma"]
    ncont = t["c_rp[4]"]
    ffail = analysis.failed_fraction(t["c_rp[3]"], ncont)
    inc = build.read_include(os.path.join(folder, "field.data.in"))
    lx = inc["field_lx"]
    final, heat, con = snapshot.final_state(folder, name, (lx, None))
    i, j, dx, dy, flag = con
    steady = gamma >= STEADY * gamma[-1]
    tags = name.split("_")[1:]
    sizes = analysis.stress_drop_sizes(tau[gamma > 0.02], 0.1)
    wall = "plane" if "plane" in tags else ("servo" if "servo" in tags else "rows")
    fig = dict(kic=kic, wall=wall,
               redistribute=int("redist" in tags), floes=len(final["x"]),
               gamma_end=float(gamma[-1]),
               tau_steady=float(np.median(tau[steady])), tau_peak=float(tau.max()),
               sigma_steady=float(np.median(sigma[steady])),
               failed_fraction_steady=float(np.nanmedian(ffail[steady])),
               contacts_end=int(ncont[-1]), failures=int(t["c_rp[5]"][-1]),
               **analysis.drop_figures(sizes))
    fig["ratio_steady"] = fig["tau_steady"] / fig["sigma_steady"] if fig["sigma_steady"] else np.nan
    if "v_target" in t and wall == "servo":  # the servo's normal stress, and its rows' distance
        target = float(t["v_target"][-1])
        fig.update(sigma_target=target, sigma_held=fig["sigma_steady"] / target,
                   sigma_q25=float(np.percentile(sigma[steady], 25)),
                   sigma_q75=float(np.percentile(sigma[steady], 75)),
                   gap_change=float(t["v_ytop"][-1] / t["v_ytop"][0] - 1),
                   gap_end=float(t["v_ytop"][-1]), d_mean=float(2 * np.mean(final["radius"])))
        edges = np.linspace(STEADY * gamma[-1], gamma[-1], BLOCKS + 1)
        blocks = [np.median(tau[b]) / np.median(sigma[b])
                  for b in ((gamma >= lo) & (gamma <= hi) for lo, hi in zip(edges, edges[1:]))]
        fig.update(ratio_block_lo=float(min(blocks)), ratio_block_hi=float(max(blocks)))
    for what, sel in (("failed", flag == 1), ("intact", flag == 0)):
        _, angle, aniso = analysis.orientation_tensor(dx[sel], dy[sel])
        fig.update({f"{what}_contacts": int(sel.sum()), f"{what}_angle": angle,
                    f"{what}_anisotropy": aniso})
    rec = dict(gamma=gamma, tau=tau, sigma=sigma, ffail=ffail, lx=lx, drops=sizes, last=None,
               last_floe=None)
    led = os.path.join(folder, f"ledger_{name}.dat")
    if os.path.exists(led):  # where the walls' work went in the shear
        table = lammpsio.read_avetime(led)
        b = analysis.ledger_budget(table)
        fig.update(wall_work=float(b["work"][-1]), ledger_closure=b["closure"])
        if wall == "servo":
            fig.update(ratio_parts(table, b, t, lx * inc["field_hmin"]))
    snap = os.path.join(folder, f"snap_{name}.dump")
    if os.path.exists(snap):
        frames = snapshot.read_dump(snap)
        steps = np.array([k for k, _ in frames], dtype=float)
        figs, rec["last"], rec["last_floe"] = localisation.run_figures(
            frames, np.interp(steps, t["TimeStep"], gamma), (lx, None), STEADY * gamma[-1],
            WINDOW)
        fig.update(figs)
    return fig, rec, final, heat, con


def ratio_parts(led, budget, t, area):
    """tau / sigma over the steady part from the energy ledger.  Under the servo the walls' work
    there is the shear's, tau A dX, less the work the field does on the normal load, the
    integral of sigma A dH (A = lx h, X the top row's displacement, H the rows' distance; not the
    mean sigma times the net dH: the servo moves H with the load's error, and that motion's work
    grows as the shear slows), so tau / sigma = sum_k dE_k / (sigma A dX) + int sigma dH /
    (sigma dX) over the ledger's terms E_k (seaice.analysis.LEDGER_TERMS): ratio_<term> for
    each, ratio_dilation the last term (over the record's samples, trapezoidal) and
    ratio_ledger their sum, against ratio_mean, the mean tau over the mean sigma of the steady
    part (sigma its mean)."""
    g = t["v_gamma"]
    st = g >= STEADY * g[-1]
    sig = float(np.mean(t["v_sigma"][st]))
    lg = led["v_gamma"]
    k0 = int(np.searchsorted(lg, STEADY * g[-1]))
    dx = (lg[-1] - lg[k0]) * t["v_ytop"][0]  # gamma: the displacement over the starting distance
    gs = np.concatenate(([lg[k0]], g[(g > lg[k0]) & (g < lg[-1])], [lg[-1]]))
    ss, hs = (np.interp(gs, g, t[k]) for k in ("v_sigma", "v_ytop"))
    out = {"ratio_" + "_".join("".join(c if c.isalnum() else " " for c in label).split()):
           float((v[-1] - v[k0]) / (sig * area * dx)) for label, v in budget["terms"].items()}
    out["ratio_dilation"] = float(np.sum(0.5 * (ss[1:] + ss[:-1]) * np.diff(hs))) / (sig * dx)
    out["ratio_ledger"] = float(sum(out.values()))
    out["ratio_mean"] = float(np.mean(t["v_tau"][st])) / sig
    return out


def rate_fits(path, prefix=""):
    """The quasi-static stress ratio per K_Ic from a table of servo runs at several speeds (path:
    kic, load (Pa), v (m/s), gap (the rows' distance, m), d (the mean floe diameter, m), rho_ice,
    ratio (tau / sigma, steady), ratio_block_lo, ratio_block_hi (its range over the BLOCKS
    blocks of the steady part; empty where not recorded)).  Each speed as the inertial number I
    = (v / gap) d sqrt(rho_ice / load) (seaice.analysis.inertial_number), each ratio's standard
    error the block range over D2 sqrt(BLOCKS) (where the range is missing, the largest relative
    one of the K_Ic's other speeds), and seaice.analysis.mu_of_i_fit per K_Ic.  Writes
    PREFIXrate_fit.csv (one row per K_Ic) and PREFIXrate.png; returns the rows."""
    tab = lammpsio.read_csv(path)
    rows = []
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for kic in sorted(set(tab["kic"])):
        k = np.flatnonzero(tab["kic"] == kic)
        k = k[np.argsort(-tab["v"][k])]
        i = analysis.inertial_number(tab["v"][k] / tab["gap"][k], tab["d"][k], tab["rho_ice"][k],
                                     tab["load"][k])
        mu = tab["ratio"][k]
        rel = (tab["ratio_block_hi"][k] - tab["ratio_block_lo"][k]) / mu / (D2 * np.sqrt(BLOCKS))
        rel = np.where(np.isfinite(rel), rel, np.nanmax(rel))
        f = analysis.mu_of_i_fit(i, mu, rel * mu)
        row = dict(kic=kic, load=float(tab["load"][k][0]), speeds=len(k),
                   v_slowest=float(tab["v"][k][-1]), i_min=float(i[-1]), i_max=float(i[0]),
                   ratio_slowest=float(mu[-1]),
                   last_fall=float(1 - mu[-1] / mu[-2]) if len(k) > 1 else np.nan,
                   last_speed_ratio=float(tab["v"][k][-2] / tab["v"][k][-1]) if len(k) > 1
                   else np.nan, **f)
        rows.append(row)
        lab = snapshot.kic_label(kic)
        line = ax.errorbar(i, mu, yerr=1.96 * rel * mu, fmt="o", ms=4, capsize=2, label=lab)
        grid = np.geomspace(i[-1] / 10, i[0], 50)
        if len(k) > 2:
            ax.plot(grid, f["mu_s"] + f["c"] * grid ** f["a"], color=line[0].get_color(), lw=0.8)
        ax.plot(grid, f["mu_s_lin"] + f["c_lin"] * grid, color=line[0].get_color(), lw=0.8,
                ls=":")
    ax.set_xscale("log")
    ax.axhline(0.4, color="grey", lw=0.6, ls="--")
    ax.set_xlabel("inertial number I = (v / gap) d sqrt(rho_ice / sigma)")
    ax.set_ylabel("tau / sigma, steady")
    ax.set_title("solid: mu_s + c I^a; dotted: mu_s + c I (Jop et al.'s at I << I_0)",
                 fontsize=8)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + "rate.png", dpi=130)
    plt.close(fig)
    lammpsio.write_rows(prefix + "rate_fit.csv", rows)
    return rows


def check(runs):
    ok = sweep.check_by_kind(runs, check_kind)
    print("check:", "passed" if ok else "FAILED")
    return 0 if ok else 1


def check_kind(runs):
    ok = True
    zero = [r for r in runs if r[0]["kic"] == 0]
    ridged = [r for r in runs if r[0]["kic"] > 0]
    for fig, *_ in runs:
        print(f"{sweep.run_kind(fig)}: K_Ic {fig['kic']:.4g}: gamma {fig['gamma_end']:.3f}, "
              f"shear stress (steady) {fig['tau_steady']:.4g} Pa, normal "
              f"{fig['sigma_steady']:.4g} Pa, failed fraction "
              f"{fig['failed_fraction_steady']:.3f}, failed contacts' axis "
              f"{fig['failed_angle']:.1f} deg (anisotropy {fig['failed_anisotropy']:.3f}), "
              f"intact {fig['intact_angle']:.1f} deg ({fig['intact_anisotropy']:.3f})")
    for fig, *_ in runs:
        if "ledger_closure" in fig and not fig["redistribute"]:
            ok &= sweep.say(fig["ledger_closure"] < LEDGER_TOL,
                            f"K_Ic {fig['kic']:.4g}: the energy ledger closes with the walls' "
                            f"work in the shear, total within {fig['ledger_closure']:.2g} of "
                            f"{fig['wall_work']:.4g} J (< {LEDGER_TOL:g})")
    for fig, *_ in runs:
        if "sigma_held" in fig:
            ok &= sweep.say(abs(fig["sigma_held"] - 1) < SERVO_TOL,
                            f"{sweep.run_label(fig)}: the servo holds the normal stress, "
                            f"{fig['sigma_steady']:.4g} Pa against {fig['sigma_target']:.4g} "
                            f"(within {SERVO_TOL:g})")
            if "ratio_ledger" in fig:
                ok &= sweep.say(abs(fig["ratio_ledger"] / fig["ratio_mean"] - 1) < PARTS_TOL,
                                f"{sweep.run_label(fig)}: the ledger's parts of tau / sigma sum to "
                                f"{fig['ratio_ledger']:.4g} against the measured "
                                f"{fig['ratio_mean']:.4g} (within {PARTS_TOL:g})")
            ok &= sweep.say(fig["loc_mean_f10"] >= MIN_INSIDE,
                            f"{sweep.run_label(fig)}: its rows shear the field through its "
                            f"depth, mean deformation per floe {fig['loc_mean_f10']:.3g} of the "
                            f"imposed (>= {MIN_INSIDE:g})")
    ok &= sweep.failure_checks(runs)
    for fig, *_ in zero:
        a, an = fig["intact_angle"], fig["intact_anisotropy"]
        ok &= sweep.say(abs(a + 45) < ANGLE_TOL and an >= MIN_ANISOTROPY,
                   f"K_Ic {fig['kic']:.4g}: intact contacts along the compression axis: {a:.1f} "
                   f"deg (-45 +- {ANGLE_TOL:g}), anisotropy {an:.3f} >= {MIN_ANISOTROPY}")
    for fz, *_ in zero:
        for fr, *_ in ridged:
            ok &= sweep.say(fz["tau_steady"] > STRESS_RATIO * fr["tau_steady"],
                       f"shear stress {fz['tau_steady']:.4g} Pa without ridging > "
                       f"{STRESS_RATIO:g} x {fr['tau_steady']:.4g} Pa with K_Ic = {fr['kic']:.4g}")
    for fig, *_ in ridged:
        ok &= sweep.say(fig["tau_steady"] > 0,
                        f"{sweep.run_label(fig)}: the moving wall shears the field "
                        f"({fig['tau_steady']:.4g} Pa)")
    return ok


def plots(runs, prefix=""):
    labels = [sweep.run_label(f) for f, *_ in runs]
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(14, 4))
    for (f, r, *_), lab in zip(runs, labels):
        a1.plot(r["gamma"], np.maximum(r["tau"], 1.0), lw=0.8, label=lab)
        a2.plot(r["gamma"], r["sigma"], lw=0.8, label=lab)
        a3.plot(r["gamma"], r["ffail"], lw=0.8, label=lab)
    a1.set_yscale("log")
    a1.set_ylabel("shear stress on the moving row (Pa)")
    a2.set_yscale("symlog", linthresh=1e3)
    a2.set_ylabel("normal stress on the moving row (Pa)")
    a3.set_ylabel("failed contacts / contacts (-)")
    for a in (a1, a2, a3):
        a.set_xlabel("shear strain (-)")
    a1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + "shear_stress.png", dpi=130)
    plt.close(fig)

    snapshot.plan_view_panels(prefix + "snapshots.png", [
        (final, heat, con, (0, r["lx"]), None, f"{lab}, shear strain {f['gamma_end']:.2f}; "
         f"failed contacts' axis {f['failed_angle']:.0f} deg")
        for (f, r, final, heat, con), lab in zip(runs, labels)])
    written = ["shear_stress.png", "snapshots.png"]
    loc = [(f, r, final, heat, con, lab) for (f, r, final, heat, con), lab in zip(runs, labels)
           if r["last"] is not None]
    if loc:
        snapshot.strain_panels(prefix + "localisation.png", [
            (final, heat, con, None, localisation.picture_fields(f, r["last"], r["last_floe"]),
             (0.0, float(np.min(final["y"] - final["radius"]))),
             f"{lab}, shear strain {f['gamma_end']:.2f}")
            for f, r, final, heat, con, lab in loc])
        written.append("localisation.png")
    fig, ax = plt.subplots(figsize=(6, 4))
    for (f, r, *_), lab in zip(runs, labels):
        plot.exceedance(ax, r["drops"][:, 1], lab)
    ax.set_xlabel("shear-stress drop (Pa)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + "drops.png", dpi=130)
    plt.close(fig)
    written.append("drops.png")
    return [prefix + n for n in written]


def main(argv):
    if "--rate" in argv:
        prefix = argv[argv.index("--prefix") + 1] if "--prefix" in argv else ""
        for r in rate_fits(argv[argv.index("--rate") + 1], prefix):
            print(f"K_Ic {r['kic']:.4g} ({r['speeds']} speeds, I {r['i_min']:.2g}-{r['i_max']:.2g}): "
                  f"mu_s {r['mu_s']:.3f} ({r['mu_s_lo']:.3f}, {r['mu_s_hi']:.3f}), a {r['a']:.3g} "
                  f"({r['a_lo']:.3g}-{r['a_hi']:.3g}), chi2 {r['chi2']:.3g}, log law's "
                  f"{r['chi2_log']:.3g}; a = 1: {r['mu_s_lin']:.3f} ({r['mu_s_lin_lo']:.3f}, "
                  f"{r['mu_s_lin_hi']:.3f}), chi2 {r['chi2_lin']:.3g}")
        print(f"wrote {prefix}rate.png, {prefix}rate_fit.csv")
        return 0
    return sweep.example_main(argv, figures, check, plots, "shear.csv", "in.shear")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
