#!/usr/bin/env python3
"""Stress on the moving wall against strain, with and without the ridging cap.

Reads stress_ridge.dat and stress_noridge.dat (fix ave/time of in.compression and
in.compression_noridge): columns step, strain, stress (Pa), failed contacts, contacts,
failures so far; and ledger_ridge.dat, ledger_noridge.dat: the strain and compute
seaice/energy's 16 columns, with the walls' work (fix seaice/work) in column 16.  Writes
stress_strain.png and energy_budget.png (where the walls' work went, against strain) and
prints the budget at the end.

  python3 plot.py [--check | --json]
  python3 plot.py --errors dt.csv dt_seeds.csv   error_runtime.png and the README's table:
                                                 peak and residual stress against CPU time
                                                 over the timestep ladder

--check exits 1 unless: the run without the cap has no failure, the run with it has some,
its stress stays below the bound of the wall floes x 3 contacts x K_Ic h^1.5 / (L_y h) (the run's
own, params_ridge.txt), and it
is more than 10 times below the jammed stress of the run without the cap; and in each run the
ledger's total stays within LEDGER_TOL of the walls' work.  Whichever run is missing is skipped
(so the check can follow either deck).

--json prints the figures of the one stress_*.dat in the folder (what the timestep sweep
dt.toml records): peak stress (Pa) and the strain there, the residual stress (the mean over
the last quarter of the strain record, seaice.analysis.steady) and the failures.
"""
import glob
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, lammpsio  # noqa: E402

LEDGER_TOL = 0.01    # largest change of the ledger's total, as a fraction of the work put in


def budget(name):
    """The ledger of one run (seaice.analysis.ledger_budget) with its strain, or None without
    the file."""
    path = f"ledger_{name}.dat"
    if not os.path.exists(path):
        return None
    t = lammpsio.read_avetime(path)
    return dict(analysis.ledger_budget(t), strain=t["v_strain"])


def print_budget(name, b):
    parts = ", ".join(f"{label} {100 * v:.1f}%" for label, v in b["shares"].items())
    print(f"{name}: walls' work {b['work'][-1]:.4g} J, of it: {parts}; ledger total within "
          f"{b['closure']:.2g} of the work")


def load(name):
    path = f"stress_{name}.dat"
    if not os.path.exists(path):
        return None
    return np.loadtxt(path, comments="#")


def figures(path):
    t = lammpsio.read_avetime(path)
    strain, stress = t["v_strain"], t["v_stress"]
    peak, strain_peak = analysis.peak(strain, stress)
    residual = analysis.steady(strain, stress)
    return dict(peak=peak, strain_peak=strain_peak, residual=residual["mean"],
                residual_std=residual["std"], strain_end=float(strain[-1]),
                failures=float(t["c_rp[5]"][-1]))


def plot_errors(ladder, seeds):
    """Relative errors against the smallest dt: of the run without the cap (deterministic: the
    peak), and of the ensemble means of the ridging runs (chaotic: peak and residual, with the
    standard error of the difference of two ensemble means as the noise floor)."""
    from seaice.plot import plt

    t = lammpsio.read_csv(ladder)
    jam = (t["kic"] == 0) & (t["status"] == "ok")
    dts, cpu, peak = t["dt"][jam], t["cpu_s"][jam], t["peak"][jam]
    o = np.argsort(dts)
    dts, cpu, jam_err = dts[o], cpu[o], np.abs(peak[o] / peak[o][0] - 1)
    e = lammpsio.read_csv(seeds)
    ok = e["status"] == "ok"
    levels = np.unique(e["dt"][ok])
    stats = {}
    for col in ("peak", "residual"):
        v = [e[col][ok & (e["dt"] == d)] for d in levels]
        mean = np.array([x.mean() for x in v])
        se = np.array([x.std(ddof=1) / np.sqrt(len(x)) for x in v])
        stats[col] = (mean, np.abs(mean / mean[0] - 1), np.hypot(se, se[0]) / mean[0])
    ecpu = np.array([e["cpu_s"][ok & (e["dt"] == d)].mean() for d in levels])
    nseed = int(np.sum(ok & (e["dt"] == levels[0])))
    print("| dt (s) | CPU (s), K_Ic = 0 | peak, K_Ic = 0 (MPa) | error | CPU (s), ridging "
          "| peak (kPa) | error (noise) | residual (kPa) | error (noise) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k, d in enumerate(levels):
        i = int(np.flatnonzero(dts == d)[0])
        pm, pe, pn = (x[k] for x in stats["peak"])
        rm, re_, rn = (x[k] for x in stats["residual"])
        print(f"| {d:g} | {cpu[i]:.2f} | {peak[o][i] / 1e6:.4f} | {jam_err[i]:.1e} | "
              f"{ecpu[k]:.2f} | {pm / 1e3:.2f} | {pe:.1%} ({pn:.1%}) | {rm / 1e3:.2f} | "
              f"{re_:.1%} ({rn:.1%}) |")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.loglog(cpu[1:], np.maximum(jam_err[1:], 1e-7), "s-", label="peak, $K_{Ic}$ = 0")
    for (col, mark), colour in zip((("peak", "o"), ("residual", "^")), ("C1", "C2")):
        mean, err, noise = stats[col]
        a1.loglog(ecpu[1:], np.maximum(err[1:], 1e-7), mark + "-", color=colour,
                  label=f"{col}, ridging (mean of {nseed} fields)")
        a1.loglog(ecpu[1:], noise[1:], ":", color=colour, label=f"its noise (standard error)")
    for x, d in zip(cpu[1:], dts[1:]):
        a1.annotate(f"{d:g} s", (x, 2e-7), fontsize=7, rotation=90)
    a1.set_xlabel("CPU time per run (s)")
    a1.set_ylabel("relative error against dt = %g s" % dts[0])
    a1.legend(fontsize=8)
    for col, mark in (("peak", "o"), ("residual", "^")):
        v = [e[col][ok & (e["dt"] == d)] / 1e3 for d in levels]
        a2.errorbar(levels, [x.mean() for x in v], yerr=[x.std(ddof=1) for x in v],
                    fmt=mark + "-", capsize=3, label=f"{col} (mean, sd of {nseed} fields)")
    a2.set_xscale("log")
    a2.set_xlabel("timestep (s)")
    a2.set_ylabel("stress on the wall, ridging (kPa)")
    a2.axvline(0.17, color="gray", ls=":", label="critical timestep (0.17 s)")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("error_runtime.png", dpi=120)
    print("wrote error_runtime.png")


def main():
    if "--errors" in sys.argv:
        plot_errors(*sys.argv[sys.argv.index("--errors") + 1:][:2])
        return 0
    if "--json" in sys.argv:
        paths = glob.glob("stress_*.dat")
        if len(paths) != 1:
            print(f"--json needs one stress_*.dat here, found {paths}")
            return 1
        print(json.dumps(figures(paths[0])))
        return 0
    ridge, noridge = load("ridge"), load("noridge")
    if ridge is None and noridge is None:
        print("no stress_*.dat: run the decks first")
        return 1
    ok = True
    # the bound from the ridging run's own parameters (params_ridge.txt: -var kic included)
    p = lammpsio.read_params("params_ridge.txt") if ridge is not None else None
    bound = p["nwall"] * 3 * p["kic"] * p["h"] ** 1.5 / (p["ly"] * p["h"]) if p else None
    if noridge is not None:
        print(f"no cap:   peak stress {noridge[:, 2].max():.4g} Pa, failures {noridge[-1, 5]:.0f}")
        ok &= noridge[-1, 5] == 0
    if ridge is not None:
        print(f"K_Ic cap: peak stress {ridge[:, 2].max():.4g} Pa (bound {bound:.4g}), "
              f"failures {ridge[-1, 5]:.0f}")
        ok &= ridge[-1, 5] > 0 and ridge[:, 2].max() < bound
    if ridge is not None and noridge is not None:
        ok &= ridge[:, 2].max() * 10 < noridge[:, 2].max()
    budgets = {name: budget(name) for name in ("ridge", "noridge")}
    for name, b in budgets.items():
        if b is not None:
            print_budget(name, b)
            ok &= b["closure"] < LEDGER_TOL
    if "--check" in sys.argv:
        print("check:", "passed" if ok else "FAILED")
        return 0 if ok else 1

    from seaice.plot import plt

    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for data, label, colour in ((noridge, "no ridging ($K_{Ic}$ = 0)", "tab:red"),
                                (ridge, f"ridging, $K_{{Ic}}$ = {p['kic'] / 1e6:.4g} MPa m$^{{1/2}}$"
                                 if p else "", "tab:blue")):
        if data is None:
            continue
        ax.semilogy(data[:, 1], np.maximum(data[:, 2], 1.0), color=colour, label=label)
        ax2.plot(data[:, 1], data[:, 3], color=colour)
    if bound is not None:
        ax.axhline(bound, color="gray", ls=":", label="bound from $K_{Ic} h^{3/2}$")
    ax.set_ylabel("stress on the wall (Pa)")
    ax.legend(fontsize=8)
    ax2.set_xlabel("strain")
    ax2.set_ylabel("failed contacts")
    fig.suptitle("Plan-view compression of 120 floes (pair_style ridge)")
    fig.tight_layout()
    fig.savefig("stress_strain.png", dpi=120)
    print("wrote stress_strain.png")

    shown = [(name, b) for name, b in budgets.items() if b is not None]
    if shown:
        # the same terms in the same colours in both panels
        labels = [lab for lab, _ in analysis.LEDGER_TERMS if any(lab in b["terms"] for _, b in shown)]
        colours = {lab: f"C{k}" for k, lab in enumerate(labels)}
        fig, axes = plt.subplots(1, len(shown), figsize=(5.5 * len(shown), 4), squeeze=False)
        for ax, (name, b) in zip(axes[0], shown):
            w = np.where(b["work"] > 0, b["work"], np.nan)
            zero = np.zeros_like(w)
            ax.stackplot(b["strain"], *[b["terms"].get(lab, zero) / w for lab in labels],
                         labels=labels, colors=[colours[lab] for lab in labels])
            ax.set_ylim(0, 1.05)
            ax.set_xlabel("strain")
            ax.set_ylabel("fraction of the walls' work")
            ax.set_title("ridging" if name == "ridge" else "no ridging ($K_{Ic}$ = 0)")
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=len(labels))
        fig.suptitle("Where the walls' work goes (compute seaice/energy, fix seaice/work)")
        fig.tight_layout(rect=(0, 0.07, 1, 1))
        fig.savefig("energy_budget.png", dpi=120)
        print("wrote energy_budget.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
