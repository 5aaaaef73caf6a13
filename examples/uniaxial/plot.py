#!/usr/bin/env python3
"""Uniaxial compression of a floe field over K_Ic (Fig. 4 and S3): stress on the moving wall,
fraction of failed contacts and overlap (ridged) area against strain, stress drops, and the
last state's floes coloured by their frictional heat with their contacts, intact or failed.

  python3 plot.py [DIR ...] [--check | --json] [--csv CSV] [--prefix P]

Each DIR (default .) is a run folder (stress_NAME.dat, snap_NAME.dump, final_NAME.dump,
pairs_NAME.dump, flags_NAME.dump, field.data.in of in.uniaxial) or a folder of run folders (a
sweep's kic.runs).  K_Ic is read from NAME = k<K_Ic> or from the folder name kic=<K_Ic>.
Without --check: writes stress_strain.png, failed_overlap.png, snapshots.png (named P*.png
with --prefix P) and the figures of every run as CSV (--csv, default uniaxial.csv) into the
current folder.  With --json: the
figures of the one run in DIR (a sweep's analyze step).  With --check: exits 1 unless the
runs show what the experiment is about (the short variants: in.uniaxial*, -var short 1):
no failure without ridging, failures with it; the stress without ridging above STRESS_RATIO
times the stress of every run with it at the same strain; the fraction of failed contacts
falling with K_Ic.  Runs that are not there yet are left out of the comparisons.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio, snapshot, sweep  # noqa: E402

STRESS_RATIO = 5.0      # jammed (K_Ic = 0) over ridging stress at the same strain, at least
DROP = 0.1              # a stress drop: a fall of at least 10% of the stress where it starts
STRAINS = (0.05, 0.1, 0.2, 0.3, 0.45)


def figures(kic, folder, name):
    """The run's records and figures: (figures dict, records dict, final frame, contacts)."""
    t = lammpsio.read_avetime(os.path.join(folder, f"stress_{name}.dat"))
    strain, stress = t["v_strain"], t["v_stress"]
    failed, ncont = t["c_rp[3]"], t["c_rp[4]"]
    with np.errstate(invalid="ignore", divide="ignore"):
        ffail = np.where(ncont > 0, failed / ncont, np.nan)
    ly = build.read_include(os.path.join(folder, "field.data.in"))["field_ly"]
    frames = snapshot.read_dump(os.path.join(folder, f"snap_{name}.dump"))
    steps = np.array([s for s, _ in frames], dtype=float)
    snap_strain = np.interp(steps, t["TimeStep"], strain)
    overlap = np.array([analysis.overlap_fraction(f["x"], f["y"], f["radius"], (None, ly))
                        for _, f in frames])
    final = snapshot.read_dump(os.path.join(folder, f"final_{name}.dump"))[-1][1]
    heat = final["c_q[1]"] + final["c_q[2]"]
    con = analysis.contact_flags(
        final, lammpsio.read_local(os.path.join(folder, f"pairs_{name}.dump")),
        lammpsio.read_local(os.path.join(folder, f"flags_{name}.dump")), (None, ly))
    loaded = strain > 0.02  # after the first contacts with the walls
    drops = analysis.stress_drops(stress[loaded], DROP)
    fig = dict(kic=kic, floes=len(final["x"]), strain_end=float(strain[-1]),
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
    rec = dict(strain=strain, stress=stress, ffail=ffail, snap_strain=snap_strain,
               overlap=overlap, ly=ly)
    return fig, rec, final, heat, con


def check(runs):
    ok = True
    zero = [r for r in runs if r[0]["kic"] == 0]
    ridged = sorted((r for r in runs if r[0]["kic"] > 0), key=lambda r: r[0]["kic"])
    for fig, rec, *_ in runs:
        print(f"K_Ic {fig['kic']:.4g}: strain {fig['strain_end']:.3f}, stress {fig['stress_end']:.4g}"
              f" Pa (peak {fig['stress_peak']:.4g}), failed fraction "
              f"{fig['failed_fraction_end']:.3f} of {fig['contacts_end']} contacts, failures "
              f"{fig['failures']}, overlap {fig['overlap_end']:.4f}, drops {fig['drops']}")
    for fig, *_ in zero:
        ok &= _say(fig["failures"] == 0, "no failure without ridging")
    for fig, *_ in ridged:
        ok &= _say(fig["failures"] > 0, f"failures with K_Ic = {fig['kic']:.4g}")
    for fz, rz, *_ in zero:
        for fr, rr, *_ in ridged:
            e = min(rz["strain"][-1], rr["strain"][-1])
            sz = float(np.interp(e, rz["strain"], rz["stress"]))
            sr = float(np.interp(e, rr["strain"], rr["stress"]))
            ok &= _say(sz > STRESS_RATIO * sr, f"stress at strain {e:.3f}: {sz:.4g} Pa without "
                       f"ridging > {STRESS_RATIO:g} x {sr:.4g} Pa with K_Ic = {fr['kic']:.4g}")
    for (fa, *_), (fb, *_) in zip(ridged, ridged[1:]):
        ok &= _say(fa["failed_fraction_end"] > fb["failed_fraction_end"],
                   f"failed fraction {fa['failed_fraction_end']:.3f} (K_Ic {fa['kic']:.4g}) > "
                   f"{fb['failed_fraction_end']:.3f} (K_Ic {fb['kic']:.4g})")
    print("check:", "passed" if ok else "FAILED")
    return 0 if ok else 1


def _say(cond, what):
    print(f"  {'ok  ' if cond else 'FAIL'} {what}")
    return bool(cond)


def plots(runs, prefix=""):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    label = [f"K_Ic = {f['kic']:.4g} Pa m$^{{1/2}}$" if f["kic"] else "K_Ic = 0 (no ridging)"
             for f, *_ in runs]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (f, r, *_), lab in zip(runs, label):
        ax.plot(r["strain"], np.maximum(r["stress"], 1e-1), lw=0.8, label=lab)
    ax.set_yscale("log")
    ax.set_xlabel("strain (-)")
    ax.set_ylabel("stress on the moving wall (Pa)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + "stress_strain.png", dpi=130)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for (f, r, *_), lab in zip(runs, label):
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
        for (f, r, final, heat, con), lab in zip(runs, label)])


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    opt = {}
    for key, default in (("--csv", "uniaxial.csv"), ("--prefix", "")):
        opt[key] = argv[argv.index(key) + 1] if key in argv else default
        if key in argv:
            args.remove(opt[key])
    csv_path = opt["--csv"]
    found = sweep.find_runs(args or ["."])
    if not found:
        print("no stress_*.dat: run in.uniaxial first")
        return 1
    runs = [figures(*r) for r in found]
    if "--json" in argv:
        print(json.dumps(runs[0][0], indent=1))
        return 0
    if "--check" in argv:
        return check(runs)
    plots(runs, opt["--prefix"])
    lammpsio.write_rows(csv_path, [f for f, *_ in runs])
    print(f"wrote {opt['--prefix']}stress_strain.png, failed_overlap.png, snapshots.png, "
          f"{csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
