#!/usr/bin/env python3
"""The paper's Fig. 2 inset as LAMMPS runs: the two-floe stress against shortening of the
bonded model (bonded.txt, from ../two_floe) and of two plan-view particles under pair_style
ridge (stress_plan.txt of in.two_floe_plan), overlaid.

  python3 plot.py [RUN_DIR] [--check | --json]

Without options: inset.png and the figures.  --check tests the plan-view run against the
parameterization's closed forms (pair_ridge.rst): the rise E / R_ij per metre of overlap, the
peak K_Ic h_min^1.5 / (R_ij h_min), and after failure mu (rho_w - rho_i) g (h_1 + h_2) A_h /
(R_ij h_min) with A_h the lens of the two disks at their overlap.
"""
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
from seaice import analysis, lammpsio, sweep  # noqa: E402

G = 9.81
TOL = 0.01  # the plan-view record against the closed forms (relative)


def figures(run="."):
    p = lammpsio.read_params(os.path.join(run, "params.txt"))  # the run's, -var included
    t = lammpsio.read_avetime(os.path.join(run, "stress_plan.txt"))
    s, stress = t["v_shortening"], t["v_stress"]
    r, h1, h2 = p["width"], p["ratio"] * p["h_thin"], p["h_thin"]
    fig = analysis.ridging(s, stress)
    failed = t["c_rp[5]"] > 0
    sigma_n = (p["rho_w"] - p["rho_i"]) * G * (h1 + h2)
    law = np.where(failed, p["mu"] * sigma_n * analysis.lens_area(2 * r - s, r, r) / (r * h2),
                   p["slope"] * s)
    late = failed & (s > fig["x_peak"] + 0.02)
    fig["peak_law"] = p["kic"] * h2 ** 1.5 / (r * h2)
    fig["post_error"] = float(np.max(np.abs(stress[late] / law[late] - 1))) if late.any() else math.nan
    pre = ~failed & (s > 0)
    fig["rise_error"] = float(np.max(np.abs(stress[pre] / law[pre] - 1)))
    b = np.loadtxt(os.path.join(HERE, "bonded.txt"))
    bf = analysis.ridging(b[:, 0], b[:, 1])
    fig["bonded_peak"], fig["bonded_level"] = bf["peak"], bf["level"]
    # the post-failure levels over the same window: the bonded run's 0.1 m after its failure
    w = (s >= fig["x_peak"]) & (s <= fig["x_peak"] + (b[-1, 0] - bf["x_peak"]))
    fig["plan_level_same_window"] = float(np.median(stress[w]))
    return fig, (s, stress, law), b


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    run = args[0] if args else "."
    fig, (s, stress, law), b = figures(run)
    if "--json" in sys.argv:
        print(json.dumps(fig))
        return
    print("  ".join(f"{k} = {v:.4g}" for k, v in fig.items()))
    if "--check" in sys.argv:
        tests = [("elastic rise E / R_ij", fig["rise_error"] < TOL,
                  f"{fig['rise_error']:.2g} < {TOL}"),
                 ("peak K_Ic h^1.5 / (R_ij h)", abs(fig["peak"] / fig["peak_law"] - 1) < TOL,
                  f"{fig['peak']:.5g} against {fig['peak_law']:.5g} Pa"),
                 ("sliding on the lens A_h", fig["post_error"] < TOL,
                  f"{fig['post_error']:.2g} < {TOL}")]
        sys.exit(0 if all([sweep.say(good, f"{name}: {detail}") for name, good, detail in tests])
                 else 1)
    from seaice.plot import plt

    f, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for ax in (a1, a2):
        ax.plot(b[:, 0], np.maximum(b[:, 1], 1.0) / 1e3, "k-", lw=1,
                label="bonded floes (two_floe, 3 rows, 0.0035 m/s, quasi-static)")
        ax.plot(s, np.maximum(stress, 1.0) / 1e3, "-", color="tab:green", lw=1.5,
                label="two plan-view particles, pair_style ridge")
        ax.set_xlabel("shortening (m)")
    a1.set_ylabel("stress (kPa)")
    a2.set_yscale("log")
    a1.legend(fontsize=8)
    f.tight_layout()
    f.savefig("inset.png", dpi=120)
    print("wrote inset.png")


if __name__ == "__main__":
    main()
