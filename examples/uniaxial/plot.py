#!/usr/bin/env python3
"""Uniaxial compression of a floe field over K_Ic (Fig. 4 and S3): stress on the moving wall,
fraction of failed contacts and overlap (ridged) area against strain, stress drops and their
sizes, the last state's floes coloured by their frictional heat with their contacts, intact or
failed, beside the coarse-grained deformation (seaice.localisation: the share of the ice area
carrying half of it, the bands' angle and width on 100, 200 and 400 m cells); with
redistribute yes the thickness distribution g(h), the ridged area fraction and the mean
thickness against the volume balance.

  python3 plot.py [DIR ...] [--check | --json] [--csv CSV] [--prefix P]
  python3 plot.py --same REF [DIR]   exits 1 unless each stress_NAME.dat of DIR (another rank
                                     count) is REF's: every column of every recorded step to
                                     SAME_TOL of its range, the same failures (CI: 4 ranks)

Each DIR (default .) is a run folder (stress_NAME.dat, snap_NAME.dump, final_NAME.dump,
pairs_NAME.dump, flags_NAME.dump, field.data.in of in.uniaxial) or a folder of run folders (a
sweep's kic.runs).  K_Ic is read from NAME = k<K_Ic>[_plane][_redist] (the tags: plane
walls, redistribute yes) or from the folder name kic=<K_Ic>.  Without --check: writes
stress_strain.png, failed_overlap.png, snapshots.png, localisation.png, drops.png and, with
redistributing runs, thickness.png (named P*.png with --prefix P) and the figures of every run
as CSV (--csv, default uniaxial.csv) into the current folder.  With --json: the
figures of the one run in DIR (a sweep's analyze step).  With --check: exits 1 unless the
runs show what the experiment is about (the short variants: in.uniaxial*, -var short 1):
no failure without ridging, failures with it; the stress without ridging above STRESS_RATIO
times the stress of every run with it at the same strain; the fraction of failed contacts
falling with K_Ic (these within each kind of run: walls, redistribution); with redistribute
yes the ice volume kept to the dump's precision (VOLUME_TOL), the overlap below that of the
same run without, thicker ice; with and without it the energy ledger's total within
LEDGER_TOL of the walls' work.  Runs that are not there yet are left out of the comparisons.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio, localisation, plot, snapshot, sweep  # noqa: E402
from seaice.plot import plt  # noqa: E402  (pyplot, Agg)

STRESS_RATIO = 5.0      # jammed (K_Ic = 0) over ridging stress at the same strain, at least
DROP = 0.1              # a stress drop: a fall of at least 10% of the stress where it starts
JAMMED = 0.15           # strain from which drops are counted (K_Ic = 0 jams at about 0.12)
STRAINS = (0.05, 0.1, 0.2, 0.3, 0.45)
VOLUME_TOL = 1e-8       # relative change of the ice volume with redistribute (dumps: 10 digits)
WINDOW = 0.02           # of strain: the displacements of the deformation field
SAME_TOL = 1e-6         # --same: another rank count, to round-off (of each column's range)
LEDGER_TOL = 5e-3       # the ledger's total within this fraction of the walls' work (CI variants
                        # measured 3.6e-4 to 2.1e-3; with redistribute 7.6e-4, 2.5e-2 without
                        # pair ridge's redistribute tally)


def figures(kic, folder, name):
    """The run's records and figures: (figures dict, records dict, final frame, contacts)."""
    t = lammpsio.read_avetime(os.path.join(folder, f"stress_{name}.dat"))
    strain, stress = t["v_strain"], t["v_stress"]
    ncont = t["c_rp[4]"]
    ffail = analysis.failed_fraction(t["c_rp[3]"], ncont)
    ly = build.read_include(os.path.join(folder, "field.data.in"))["field_ly"]
    frames = snapshot.read_dump(os.path.join(folder, f"snap_{name}.dump"))
    steps = np.array([s for s, _ in frames], dtype=float)
    snap_strain = np.interp(steps, t["TimeStep"], strain)
    overlap = np.array([analysis.overlap_fraction(f["x"], f["y"], f["radius"], (None, ly))
                        for _, f in frames])
    final, heat, con = snapshot.final_state(folder, name, (None, ly))
    loaded = strain >= JAMMED  # stress drops: counted once the field carries load
    drops = analysis.stress_drops(stress[loaded], DROP)
    tags = name.split("_")[1:]
    fig = dict(kic=kic, wall="plane" if "plane" in tags else "rows",
               redistribute=int("redist" in tags), floes=len(final["x"]),
               strain_end=float(strain[-1]),
               stress_peak=float(stress.max()), strain_peak=float(strain[np.argmax(stress)]),
               stress_end=float(stress[-1]))
    for e in STRAINS:
        if e <= strain[-1] + 1e-9:
            fig[f"stress_{e:g}"] = float(np.interp(e, strain, stress))
            fig[f"failed_fraction_{e:g}"] = float(np.interp(e, strain, ffail))
            fig[f"overlap_{e:g}"] = float(np.interp(e, snap_strain, overlap))
    fig.update(failed_fraction_end=float(ffail[-1]), contacts_end=int(ncont[-1]),
               failures=int(t["c_rp[5]"][-1]), overlap_end=float(overlap[-1]),
               drops=len(drops), drop_median=float(np.median(drops)) if len(drops) else 0.0,
               drop_max=float(drops.max()) if len(drops) else 0.0,
               heat_top10=analysis.top_share(heat, 0.1),
               heat_failed_share=float(final["c_q[2]"].sum() / heat.sum()) if heat.sum() else 0.0,
               contacts_unflagged=int(np.isnan(con[4]).sum()))
    sizes = analysis.stress_drop_sizes(stress[loaded], DROP)
    fig.update({k: v for k, v in analysis.drop_figures(sizes).items() if k != "drops"})
    rec = dict(strain=strain, stress=stress, ffail=ffail, snap_strain=snap_strain,
               overlap=overlap, ly=ly, drops=sizes, last=None, last_floe=None, thick=None)
    led = os.path.join(folder, f"ledger_{name}.dat")
    if os.path.exists(led):  # where the walls' work went
        b = analysis.ledger_budget(lammpsio.read_avetime(led))
        fig.update(wall_work=float(b["work"][-1]), ledger_closure=b["closure"],
                   **{"work_share_" + k.replace(" ", "_").replace("'", "").replace(",", ""): v
                      for k, v in b["shares"].items()})
    if "xu" in frames[0][1]:  # snapshots with unwrapped positions: the deformation field
        figs, rec["last"], rec["last_floe"] = localisation.run_figures(
            frames, snap_strain, (None, ly), JAMMED, WINDOW)
        fig.update(figs)
    if "d_thickness" in frames[0][1]:
        extent = [float(np.ptp(np.concatenate([f["x"] - f["radius"], f["x"] + f["radius"]])))
                  for _, f in frames]
        th = localisation.thickness_record(frames, np.array(extent) * ly)
        rec["thick"], rec["frames"] = th, frames
        fig.update(volume_change=float(np.max(np.abs(th["volume"] / th["volume"][0] - 1))),
                   mean_h_end=float(th["mean_h"][-1]), balance_h_end=float(th["balance_h"][-1]),
                   ridged_end=float(th["ridged"][-1]))
        for e in STRAINS:
            if e <= strain[-1] + 1e-9:
                fig[f"ridged_{e:g}"] = float(np.interp(e, snap_strain, th["ridged"]))
                fig[f"mean_h_{e:g}"] = float(np.interp(e, snap_strain, th["mean_h"]))
    return fig, rec, final, heat, con


def check(runs):
    ok = sweep.check_by_kind(runs, check_kind)
    for fig, *_ in runs:
        if "ledger_closure" in fig:
            ok &= sweep.say(fig["ledger_closure"] < LEDGER_TOL,
                            f"{sweep.run_label(fig)}: the energy ledger closes with the walls' "
                            f"work, total within {fig['ledger_closure']:.2g} of "
                            f"{fig['wall_work']:.4g} J (< {LEDGER_TOL:g})")
        if not fig["redistribute"]:
            continue
        ok &= sweep.say(fig["volume_change"] < VOLUME_TOL,
                        f"{sweep.run_label(fig)}: ice volume kept to {fig['volume_change']:.2g} "
                        f"(< {VOLUME_TOL:g})")
        ok &= sweep.say(fig["mean_h_end"] > 1.0 + 1e-6 and fig["ridged_end"] > 0,
                        f"{sweep.run_label(fig)}: thicker ice, mean {fig['mean_h_end']:.4f} m, "
                        f"ridged area fraction {fig['ridged_end']:.3f}")
        for other, *_ in runs:
            if (other["kic"] == fig["kic"] and other["wall"] == fig["wall"]
                    and not other["redistribute"]):
                ok &= sweep.say(fig["overlap_end"] < other["overlap_end"],
                                f"{sweep.run_label(fig)}: overlap {fig['overlap_end']:.4f} "
                                f"below {other['overlap_end']:.4f} without redistribution")
    print("check:", "passed" if ok else "FAILED")
    return 0 if ok else 1


def check_kind(runs):
    ok = True
    zero = [r for r in runs if r[0]["kic"] == 0]
    ridged = sorted((r for r in runs if r[0]["kic"] > 0), key=lambda r: r[0]["kic"])
    for fig, rec, *_ in runs:
        print(f"{sweep.run_kind(fig)}: K_Ic {fig['kic']:.4g}: strain {fig['strain_end']:.3f}, "
              f"stress {fig['stress_end']:.4g}"
              f" Pa (peak {fig['stress_peak']:.4g}), failed fraction "
              f"{fig['failed_fraction_end']:.3f} of {fig['contacts_end']} contacts, failures "
              f"{fig['failures']}, overlap {fig['overlap_end']:.4f}, drops {fig['drops']}")
    ok &= sweep.failure_checks(runs)
    for fz, rz, *_ in zero:
        for fr, rr, *_ in ridged:
            e = min(rz["strain"][-1], rr["strain"][-1])
            sz = float(np.interp(e, rz["strain"], rz["stress"]))
            sr = float(np.interp(e, rr["strain"], rr["stress"]))
            ok &= sweep.say(sz > STRESS_RATIO * sr,
                            f"stress at strain {e:.3f}: {sz:.4g} Pa without ridging > "
                            f"{STRESS_RATIO:g} x {sr:.4g} Pa with K_Ic = {fr['kic']:.4g}")
    for (fa, *_), (fb, *_) in zip(ridged, ridged[1:]):
        ok &= sweep.say(fa["failed_fraction_end"] > fb["failed_fraction_end"],
                   f"failed fraction {fa['failed_fraction_end']:.3f} (K_Ic {fa['kic']:.4g}) > "
                   f"{fb['failed_fraction_end']:.3f} (K_Ic {fb['kic']:.4g})")
    return ok


def plots(runs, prefix=""):
    labels = [sweep.run_label(f) for f, *_ in runs]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (f, r, *_), lab in zip(runs, labels):
        ax.plot(r["strain"], np.maximum(r["stress"], 1e-1), lw=0.8, label=lab)
    ax.set_yscale("log")
    ax.set_xlabel("strain (-)")
    ax.set_ylabel("stress on the moving wall (Pa)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + "stress_strain.png", dpi=130)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for (f, r, *_), lab in zip(runs, labels):
        a1.plot(r["strain"], r["ffail"], lw=0.8, label=lab)
        a2.plot(r["snap_strain"], r["overlap"], "o-", ms=2, lw=0.8, label=lab)
    a1.set_xlabel("strain (-)")
    a1.set_ylabel("failed contacts / contacts (-)")
    a2.set_xlabel("strain (-)")
    a2.set_ylabel("overlap area / floe area (-)")
    a1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + "failed_overlap.png", dpi=130)
    plt.close(fig)

    snapshot.plan_view_panels(prefix + "snapshots.png", [
        (final, heat, con, None, (0, r["ly"]), f"{lab}, strain {f['strain_end']:.2f}")
        for (f, r, final, heat, con), lab in zip(runs, labels)])
    written = ["stress_strain.png", "failed_overlap.png", "snapshots.png"]

    loc = [(f, r, final, heat, con, lab) for (f, r, final, heat, con), lab in zip(runs, labels)
           if r["last"] is not None]
    if loc:
        snapshot.strain_panels(prefix + "localisation.png", [
            (final, heat, con, (0, r["ly"]),
             localisation.picture_fields(f, r["last"], r["last_floe"]),
             (float(np.min(final["x"] - final["radius"])), 0.0),
             f"{lab}, strain {f['strain_end']:.2f}")
            for f, r, final, heat, con, lab in loc])
        written.append("localisation.png")

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for (f, r, *_), lab in zip(runs, labels):
        d = r["drops"]
        plot.exceedance(a1, d[:, 1], lab)
        plot.exceedance(a2, d[:, 1] / d[:, 0], lab)
    a1.set_xlabel("stress drop (Pa)")
    a2.set_xlabel("stress drop / stress before it (-)")
    a1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + "drops.png", dpi=130)
    plt.close(fig)
    written.append("drops.png")

    red = [(f, r, lab) for (f, r, *_), lab in zip(runs, labels) if f["redistribute"]]
    if red:
        fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.2))
        for f, r, lab in red:
            th, frames = r["thick"], r["frames"]
            hmax = max(float(fr["d_thickness"].max()) for _, fr in frames)
            edges = np.linspace(1.0, max(hmax, 1.1), 25)
            for e in (0.15, 0.3, 0.45):
                if e <= f["strain_end"] + 1e-9:
                    k = int(np.argmin(np.abs(r["snap_strain"] - e)))
                    fr = frames[k][1]
                    g = localisation.thickness_distribution(fr["d_thickness"], fr["radius"],
                                                            edges)
                    a1.step(edges[:-1], np.maximum(g, 1e-4), where="post", lw=0.8,
                            label=f"{lab}, strain {r['snap_strain'][k]:.2f}")
            a2.plot(r["snap_strain"], th["mean_h"], lw=0.9, label=f"{lab}: V / A of the floes")
            a2.plot(r["snap_strain"], th["balance_h"], "--", lw=0.9,
                    label=f"{lab}: V_0 / box area")
            a3.plot(r["snap_strain"], th["ridged"], lw=0.9, label=lab)
        a1.set_yscale("log")
        a1.set_xlabel("floe thickness h (m)")
        a1.set_ylabel("g(h), area weighted (1/m)")
        a2.set_xlabel("strain (-)")
        a2.set_ylabel("mean thickness (m)")
        a3.set_xlabel("strain (-)")
        a3.set_ylabel("ridged area fraction (-)")
        for ax in (a1, a2, a3):
            ax.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(prefix + "thickness.png", dpi=130)
        plt.close(fig)
        written.append("thickness.png")
    return [prefix + n for n in written]


def check_same(ref, run="."):
    """The records of RUN (stress_NAME.dat) against REF's of the same NAME: strain, stress,
    failed contacts, contacts and failures on every recorded step, to SAME_TOL."""
    import glob
    ok, names = True, sorted(os.path.basename(p) for p in glob.glob(os.path.join(run, "stress_*.dat")))
    for name in names:
        one = lammpsio.read_avetime(os.path.join(ref, name))
        other = lammpsio.read_avetime(os.path.join(run, name))
        cols = [c for c in one if c != "TimeStep"]
        diff, rows = analysis.record_difference(one, other, cols)
        good = rows == len(one["TimeStep"]) == len(other["TimeStep"]) and max(diff.values()) <= SAME_TOL
        ok &= sweep.say(good, f"{name}: {rows} recorded steps of {len(one['TimeStep'])}, largest "
                              f"difference {max(diff.values()):.3g} of a column's range <= {SAME_TOL} "
                              f"(failures {other['c_rp[5]'][-1]:g} and {one['c_rp[5]'][-1]:g})")
    return 0 if ok and names else 1


def main(argv):
    if "--same" in argv:
        rest = [a for a in argv[argv.index("--same") + 1:] if not a.startswith("--")]
        return check_same(rest[0], rest[1] if len(rest) > 1 else ".")
    return sweep.example_main(argv, figures, check, plots, "uniaxial.csv", "in.uniaxial")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
