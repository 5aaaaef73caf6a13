#!/usr/bin/env python3
"""Side-by-side timing of bond_style seaice_beam and BPM's bpm/rotational (3d, no damping, no
breaking) in one invocation: median Bond time per bond and step, and the ratio bpm/beam
(above 1: seaice_beam is faster).  Needs the current LAMMPS (PLUGIN and BPM) and the plugin.

  bench/bonds.py --lmp LMP --plugin seaiceplugin.so [--n 16] [--steps 1000] [--repeat 5]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(lmp, plugin, style, n, steps):
    cmd = [lmp, "-in", os.path.join(HERE, "in.bonds"), "-log", "none", "-var", "style", style,
           "-var", "n", str(n), "-var", "steps", str(steps), "-var", "plugin", "yes",
           "-var", "so", plugin]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    bond = float(re.search(r"^Bond\s*\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)", out, re.M).group(1))
    nbonds = float(re.search(r"(\d+) bonds", out).group(1)) if re.search(r"(\d+) bonds", out) \
        else 3 * n * n * (n - 1)
    return bond / steps / nbonds * 1e9


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--n", type=int, default=16)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    times = {"beam": [], "bpm": []}
    for _ in range(a.repeat):
        for style in ("beam", "bpm"):
            times[style].append(run(a.lmp, a.plugin, style, a.n, a.steps))
    med = {s: statistics.median(v) for s, v in times.items()}
    print(f"{a.n**3} spheres, {3 * a.n * a.n * (a.n - 1)} bonds, {a.steps} steps, medians:")
    for s in ("beam", "bpm"):
        print(f"  {s:5s} bond time per bond and step: {med[s]:.1f} ns "
              f"(all: {', '.join(f'{t:.1f}' for t in times[s])})")
    print(f"  ratio bpm/beam: {med['bpm'] / med['beam']:.2f}")


if __name__ == "__main__":
    sys.exit(main())
