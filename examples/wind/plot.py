#!/usr/bin/env python3
"""Wind-driven floes against a coast: the force on the coast against the wind stress times
the fetch.

  python3 plot.py [RUN_DIR] [--check | --json]
  python3 plot.py --sweep FETCH_CSV SPEED_CSV    sweep.png and the power-law fits: the coast
                                                 force against fetch and against wind speed

RUN_DIR (default .) holds the run's wind.txt and params.txt (written by in.wind).  The steady
values are the means over the last quarter of the run (seaice.analysis.steady).  The wind force
on a floe at rest is the drag law of fix buoyancy/drag plan with v = 0,

  F_a = rho_a (c_form 2 pi r (h - h_d) + c_skin pi r^2) u^2,

so the wind force on the field per unit length of coast is rho_a u^2 (c_skin A + c_form
(h - h_d) P) with A and P the floes' area and perimeter per unit length of coast.  That is the
wind stress tau = rho_a C u^2 times the fetch L times the ice concentration c = A / L, with the
field's effective coefficient C = c_skin + c_form (h - h_d) P / A (per unit ice area).  The
fetch is the length of the field's lattice, from x = 0 to the coast's column (xcoast, nx
lattice cells: the ice before it is compacted); fetch_end, that length less the distance the
upwind edge has moved downwind (after compaction).

Without options: writes wind.png (the force on the coast and the drag on the floes against
time, with the expected force).  --check exits 1 unless the steady force on the coast is within
TOLERANCE of the wind force and the drift over the window is below DRIFT of it.  --json prints
the figures (what the sweeps record).
"""
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, lammpsio  # noqa: E402

# steady force on the coast against the wind force: the means of every run measured (README)
# are within 4e-4 of it, while the force itself swings by up to 3% about them (modes of the
# packed field that the contact damping leaves ringing); 2% fails on the skin drag left out
# (6%), a contact lost or a drag law off by a factor, and stays clear of the swing
TOLERANCE = 0.02
DRIFT = 0.01


def figures(run="."):
    t = lammpsio.read_avetime(os.path.join(run, "wind.txt"))
    p = lammpsio.read_params(os.path.join(run, "params.txt"))
    time = t["v_t"]
    coast = analysis.steady(time, t["v_fcoast"])
    drag = analysis.steady(time, t["v_fdrag"])
    area, perim = t["v_area"][-1], t["v_perim"][-1]   # per unit length of coast (m, -)
    rho_u2 = p["rho_a"] * p["u"] ** 2
    freeboard = p["h"] * (1 - p["draft"])
    wind = rho_u2 * (p["ca_skin"] * area + p["ca_form"] * freeboard * perim)
    fetch = p["xcoast"]    # the field's lattice runs from x = 0 to the coast's at xcoast
    c_eff = p["ca_skin"] + p["ca_form"] * freeboard * perim / area
    return dict(u=p["u"], fetch=fetch, fetch_end=fetch - (t["v_xup"][-1] - t["v_xup"][0]),
                concentration=area / fetch, C_eff=c_eff, tau=rho_u2 * c_eff,
                wind=wind, coast=coast["mean"], coast_std=coast["std"],
                coast_drift=coast["drift"], drag=drag["mean"], ocean=drag["mean"] - wind,
                ratio=coast["mean"] / wind, stress=coast["mean"] / p["h"],
                t_steady=coast["t_start"], vmax_end=float(t["c_vmax"][-1]),
                failures=float(t["c_rp[5]"][-1]), failed_end=float(t["c_rp[3]"][-1]))


def check(fig):
    tests = [("coast / wind force", abs(fig["ratio"] - 1), TOLERANCE),
             ("drift / wind force", abs(fig["coast_drift"]) / fig["wind"], DRIFT)]
    ok = True
    for name, value, limit in tests:
        good = value < limit
        ok &= good
        print(f"{name}: off by {value:.3g} (limit {limit}): {'ok' if good else 'FAILED'}")
    return ok


def report(fig):
    print(f"wind {fig['u']:g} m/s, fetch {fig['fetch']:.0f} m (ends at {fig['fetch_end']:.0f} m), "
          f"concentration {fig['concentration']:.3f}, C_eff {fig['C_eff']:.4g}, "
          f"tau {fig['tau']:.4g} Pa")
    print(f"force on the coast {fig['coast']:.5g} N/m (std {fig['coast_std']:.3g}, drift "
          f"{fig['coast_drift']:.3g}) = {fig['stress']:.5g} Pa over the thickness; "
          f"tau c L = {fig['wind']:.5g} N/m; ratio {fig['ratio']:.5f}")
    print(f"drag on the floes {fig['drag']:.5g} N/m: ocean drag {fig['ocean']:.3g} N/m; "
          f"failures {fig['failures']:.0f}, failed now {fig['failed_end']:.0f}")


def plot_run(run):
    from seaice.plot import plt

    t = lammpsio.read_avetime(os.path.join(run, "wind.txt"))
    fig = figures(run)
    f, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 6.0), sharex=True)
    a1.plot(t["v_t"], t["v_fcoast"], label="force of the ice on the coast")
    a1.plot(t["v_t"], t["v_fdrag"], "--", label="wind + ocean drag on the floes")
    a1.axhline(fig["wind"], color="k", ls=":", label=r"$\tau_a\, c\, L$ (floes at rest)")
    a1.axvspan(fig["t_steady"], t["v_t"][-1], color="0.9", label="steady window")
    a1.set_ylabel("force per length of coast (N/m)")
    a1.set_ylim(0, 1.6 * fig["wind"])
    a1.legend(fontsize=8)
    a2.semilogy(t["v_t"], np.maximum(t["c_vmax"], 1e-9))
    a2.set_ylabel("fastest floe (m/s)")
    a2.set_xlabel("time (s)")
    f.suptitle(f"wind {fig['u']:g} m/s over {fig['fetch'] / 1000:.2f} km of ice: "
               f"coast / wind = {fig['ratio']:.4f}")
    f.tight_layout()
    out = os.path.join(run, "wind.png")
    f.savefig(out, dpi=120)
    print("wrote", out)


def plot_sweep(fetch_csv, speed_csv):
    from seaice.plot import plt

    f, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, path, x, label in ((axes[0], fetch_csv, "fetch", "fetch L (m)"),
                               (axes[1], speed_csv, "u", "wind speed u (m/s)")):
        t = lammpsio.read_table(path)
        xs, coast, wind = t[x], t["coast"], t["wind"]
        fit = analysis.powerlaw_fit(xs, coast)
        print(f"{path}: coast = a {x}^b, b = {fit['b']:.5f} "
              f"(95% {fit['b_lo']:.5f} .. {fit['b_hi']:.5f}); coast / wind "
              f"{np.min(coast / wind):.5f} .. {np.max(coast / wind):.5f}")
        line = np.geomspace(xs.min(), xs.max(), 50)
        ax.loglog(xs, coast, "o", label="force on the coast (runs)")
        ax.loglog(xs, wind, "k+", ms=10, label=r"$\tau_a c L$")
        ax.loglog(line, fit["a"] * line ** fit["b"], "-", lw=0.8,
                  label=f"fit: exponent {fit['b']:.4f}")
        ax.set_xlabel(label)
        ax.set_ylabel("force per length of coast (N/m)")
        ax.legend(fontsize=8)
    f.tight_layout()
    f.savefig("sweep.png", dpi=120)
    print("wrote sweep.png")


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if "--sweep" in sys.argv:
        plot_sweep(*args[:2])
        return 0
    run = args[0] if args else "."
    fig = figures(run)
    if "--json" in sys.argv:
        print(json.dumps({k: (v if math.isfinite(v) else None) for k, v in fig.items()}))
        return 0
    report(fig)
    if "--check" in sys.argv:
        ok = check(fig)
        print("check:", "passed" if ok else "FAILED")
        return 0 if ok else 1
    plot_run(run)
    return 0


if __name__ == "__main__":
    sys.exit(main())
