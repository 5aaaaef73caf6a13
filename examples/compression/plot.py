#!/usr/bin/env python3
"""Stress on the moving wall against strain, with and without the ridging cap.

Reads stress_ridge.dat and stress_noridge.dat (fix ave/time of in.compression and
in.compression_noridge): columns step, strain, stress (Pa), failed contacts, contacts,
failures so far.  Writes stress_strain.png.

  python3 plot.py [--check]

--check exits 1 unless: the run without the cap has no failure, the run with it has some,
its stress stays below the bound of 8 wall floes x 3 contacts x K_Ic h^1.5 / (L_y h), and it
is more than 10 times below the jammed stress of the run without the cap.  Whichever run is
missing is skipped (so the check can follow either deck).
"""
import os
import sys

import numpy as np

KIC, H, LY, NWALL = 1.285e6, 1.0, 8 * 40.5, 8


def load(name):
    path = f"stress_{name}.dat"
    if not os.path.exists(path):
        return None
    return np.loadtxt(path, comments="#")


def main():
    ridge, noridge = load("ridge"), load("noridge")
    if ridge is None and noridge is None:
        print("no stress_*.dat: run the decks first")
        return 1
    ok = True
    bound = NWALL * 3 * KIC * H**1.5 / (LY * H)
    if noridge is not None:
        print(f"no cap:   peak stress {noridge[:, 2].max():.4g} Pa, failures {noridge[-1, 5]:.0f}")
        ok &= noridge[-1, 5] == 0
    if ridge is not None:
        print(f"K_Ic cap: peak stress {ridge[:, 2].max():.4g} Pa (bound {bound:.4g}), "
              f"failures {ridge[-1, 5]:.0f}")
        ok &= ridge[-1, 5] > 0 and ridge[:, 2].max() < bound
    if ridge is not None and noridge is not None:
        ok &= ridge[:, 2].max() * 10 < noridge[:, 2].max()
    if "--check" in sys.argv:
        print("check:", "passed" if ok else "FAILED")
        return 0 if ok else 1

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for data, label, colour in ((noridge, "no ridging ($K_{Ic}$ = 0)", "tab:red"),
                                (ridge, "ridging, $K_{Ic}$ = 1.285 MPa m$^{1/2}$", "tab:blue")):
        if data is None:
            continue
        ax.semilogy(data[:, 1], np.maximum(data[:, 2], 1.0), color=colour, label=label)
        ax2.plot(data[:, 1], data[:, 3], color=colour)
    ax.axhline(bound, color="gray", ls=":", label="bound from $K_{Ic} h^{3/2}$")
    ax.set_ylabel("stress on the wall (Pa)")
    ax.legend(fontsize=8)
    ax2.set_xlabel("strain")
    ax2.set_ylabel("failed contacts")
    fig.suptitle("Plan-view compression of 120 floes (pair_style ridge)")
    fig.tight_layout()
    fig.savefig("stress_strain.png", dpi=120)
    print("wrote stress_strain.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
