#!/usr/bin/env python3
"""Draft of floating disks against rho_i/rho_w: the run (draft.dump) beside Archimedes.

A disk of radius r floats where its submerged circular segment of depth d holds the
fraction rho_i/rho_w of its area:  (r^2 acos((r-d)/r) - (r-d) sqrt(2rd-d^2)) / (pi r^2).

  python3 plot.py [draft.dump] [--check]   writes draft.png; --check exits 1 when a draft
                                           is off the analytic one by more than 1e-6 relative
  python3 plot.py [draft.dump] --json      prints {"draft_error": ...} (for seaice sweep)
  python3 plot.py --errors                 error_runtime.png: error against CPU time of the
                                           timestep and simulated-time ladders (timestep.csv,
                                           settle.csv; seaice plot runtime)
"""
import json
import math
import os
import subprocess
import sys

import numpy as np


def submerged_fraction(d):
    """submerged area fraction of a unit-radius disk whose lowest point is d deep"""
    d = np.clip(d, 0.0, 2.0)
    return (np.arccos(1.0 - d) - (1.0 - d) * np.sqrt(np.maximum(2.0 * d - d * d, 0.0))) / math.pi


def draft_for(ratio):
    lo, hi = 0.0, 2.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if submerged_fraction(mid) < ratio else (lo, mid)
    return 0.5 * (lo + hi)


def read_dump(path, rho_w=1025.0):
    with open(path) as f:
        lines = f.readlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    data = np.array([[float(v) for v in l.split()] for l in lines[start:] if l.strip()])
    _, _, y, r, m = data.T
    ratio = m / (rho_w * math.pi * r * r)
    return ratio, (r - y) / r


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if "--errors" in sys.argv:
        here = os.path.dirname(os.path.abspath(__file__))
        seaice = os.path.join(here, "..", "..", "tools", "bin", "seaice")
        return subprocess.call([sys.executable, seaice, "plot", "runtime",
                                os.path.join(here, "timestep.csv"),
                                os.path.join(here, "settle.csv"), "--y", "draft_error", "--label",
                                "dt", "--label", "time", "--name", "timestep ladder (dt, s)",
                                "--name", "simulated time ladder (s)", "--ylabel",
                                "max relative draft error", "-o",
                                os.path.join(here, "error_runtime.png")])
    ratio, draft = read_dump(args[0] if args else "draft.dump")
    expect = np.array([draft_for(q) for q in ratio])
    err = float(np.max(np.abs(draft / expect - 1.0)))
    if "--json" in sys.argv:
        print(json.dumps({"draft_error": err if np.isfinite(err) else 1e300}))
        return 0
    print(f"max relative draft error: {err:.3e} over {len(ratio)} disks")
    if "--check" in sys.argv:
        sys.exit(0 if err < 1e-6 else 1)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    q = np.linspace(0.0, 1.0, 201)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(q, [draft_for(v) for v in q], "k-", label="Archimedes (circular segment)")
    ax.plot(ratio, draft, "o", color="tab:blue", label="fix buoyancy/drag")
    ax.set_xlabel(r"$\rho_i / \rho_w$")
    ax.set_ylabel("draft / radius")
    ax.set_title("Floating disks (side view, 2d)")
    ax.legend()
    fig.tight_layout()
    fig.savefig("draft.png", dpi=120)
    print("wrote draft.png")


if __name__ == "__main__":
    sys.exit(main())
