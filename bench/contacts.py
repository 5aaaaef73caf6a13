#!/usr/bin/env python3
"""Side-by-side timing of pair_style floe_coulomb and LAMMPS's gran/hooke/history.

Runs in.contacts alternately with floe_coulomb (without and with its dissipated-energy
tally) and gran/hooke/history, `--repeat` times each, in this one invocation, and reports the
median Pair time per neighbor pair and step and the ratios (gran / floe: above 1 means
floe_coulomb is faster).  Timings are never asserted.

  bench/contacts.py [--lmp build/lmp_seaice] [--n 100] [--steps 2000] [--repeat 5]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(lmp, style, n, steps, extra):
    tally = "yes" if style == "floe+tally" else "no"
    cmd = [lmp, "-in", os.path.join(HERE, "in.contacts"), "-log", "none", "-var", "style",
           style.split("+")[0], "-var", "n", str(n), "-var", "steps", str(steps),
           "-var", "dissipation", tally] + extra
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    pair = float(re.search(r"^Pair\s*\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)", out, re.M).group(1))
    neighs = float(re.search(r"Total # of neighbors = (\d+)", out).group(1))
    return pair, neighs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", default=os.path.join(HERE, "..", "build", "lmp_seaice"))
    ap.add_argument("--plugin", default=None, help="seaiceplugin.so, for a LAMMPS with PLUGIN")
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    extra = ["-var", "plugin", "yes", "-var", "so", a.plugin] if a.plugin else []
    times = {"floe": [], "floe+tally": [], "gran": []}
    for _ in range(a.repeat):
        for style in times:
            pair, neighs = run(a.lmp, style, a.n, a.steps, extra)
            times[style].append(pair / a.steps / neighs * 1e9)    # ns per neighbor pair-step
    med = {s: statistics.median(v) for s, v in times.items()}
    print(f"{a.n * a.n} disks, {a.steps} steps, {a.repeat} repeats, medians:")
    for s in times:
        print(f"  {s:10s} pair time per neighbor pair and step: {med[s]:.2f} ns "
              f"(all: {', '.join(f'{t:.2f}' for t in times[s])})")
    print(f"  ratio gran/floe: {med['gran'] / med['floe']:.2f} (same physics), "
          f"gran/floe+tally: {med['gran'] / med['floe+tally']:.2f} (with the energy tally)")


if __name__ == "__main__":
    sys.exit(main())
