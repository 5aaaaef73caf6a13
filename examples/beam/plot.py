#!/usr/bin/env python3
"""Deflection of the bonded beams of in.cantilever and in.threepoint beside beam theory.

Section of a 2d seaice_beam bond between particles of radius r (lambda = 1): a rectangle of
height 2r and width 1 m: A = 2r, I = (2r)^3/12, shear factor 5/6; G = E / (2(1+nu)).
  cantilever, tip load P at x = L:  w(x) = P x^2 (3L - x) / (6EI) + P x / (k G A)
  three-point, load P at mid-span:  w(x) = P x (3L^2 - 4x^2) / (48EI) + P x / (2 k G A),
                                    x <= L/2 (and symmetric)
  python3 plot.py [--check]   writes beam.png; --check: deflections within 2% of the curves
  python3 plot.py --json      prints {"cantilever_error": ..., ...} (for seaice sweep)
  python3 plot.py --errors    error_runtime.png: the cantilever's error against CPU time of
                              the timestep and simulated-time ladders (timestep.csv,
                              settle.csv; seaice plot runtime)
"""
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import lammpsio  # noqa: E402

E, NU, R = 1.0e9, 0.3, 0.5
G, A, I, K = E / (2 * (1 + NU)), 2 * R, (2 * R) ** 3 / 12, 5.0 / 6.0


def read(path):
    with open(path) as f:
        lines = f.readlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    data = np.array([[float(v) for v in l.split()] for l in lines[start:] if l.strip()])
    return data[:, 1], data[:, 2]


def cantilever(x, p, length):
    return -(p * x * x * (3 * length - x) / (6 * E * I) + p * x / (K * G * A))


def threepoint(x, p, length):
    s = np.minimum(x, length - x)
    return -(p * s * (3 * length**2 - 4 * s * s) / (48 * E * I) + p * s / (2 * K * G * A))


def main():
    if "--errors" in sys.argv:
        here = os.path.dirname(os.path.abspath(__file__))
        seaice = os.path.join(here, "..", "..", "tools", "bin", "seaice")
        return subprocess.call([sys.executable, seaice, "plot", "runtime",
                                os.path.join(here, "timestep.csv"),
                                os.path.join(here, "settle.csv"), "--y", "cantilever_error", "--label",
                                "dt", "--label", "time", "--name", "timestep ladder (dt, s)",
                                "--name", "simulated time ladder (s)", "--ylabel",
                                "max deflection error / peak deflection", "-o",
                                os.path.join(here, "error_runtime.png")])
    ok, curves, errors = True, [], {}
    for name, law in (("cantilever", cantilever), ("threepoint", threepoint)):
        if not os.path.exists(f"{name}.dump"):
            continue
        x, y = read(f"{name}.dump")
        x = x - x[0]
        # the run's load and length (params_NAME.txt: -var load, -var n included)
        run = lammpsio.read_params(f"params_{name}.txt")
        p, length = run["load"], (run["n"] - 1) * 2 * R   # n disks of diameter 2 R in a row
        exact = law(x, p, length)
        peak = np.abs(exact).max()
        err = float(np.abs(y - exact).max() / peak)
        errors[f"{name}_error"] = err if np.isfinite(err) else 1e300
        if "--json" not in sys.argv:
            print(f"{name}: max deflection {np.abs(y).max():.6g} m, analytic {peak:.6g} m, "
                  f"max error {err:.2e} of the peak")
        ok &= err < 0.02
        curves.append((name, x, y, lambda s, law=law, p=p, length=length: law(s, p, length)))
    if not curves:
        print("no dump files: run the decks first")
        return 1
    if "--json" in sys.argv:
        print(json.dumps(errors))
        return 0
    if "--check" in sys.argv:
        return 0 if ok else 1

    from seaice.plot import plt

    fig, axes = plt.subplots(len(curves), 1, figsize=(6, 3 * len(curves)))
    for ax, (name, x, y, law) in zip(np.atleast_1d(axes), curves):
        xs = np.linspace(0, x.max(), 400)
        ax.plot(xs, 1000 * law(xs), "k-", label="Timoshenko beam")
        ax.plot(x, 1000 * y, "o", ms=3, label="bond_style seaice_beam")
        ax.set_title(name)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("deflection (mm)")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("beam.png", dpi=120)
    print("wrote beam.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
