#!/usr/bin/env python3
"""MPI scaling: the same scene on 1 and 2 ranks, alternating, --repeat times each, in this one
invocation.  Scenes (--scene):
  floes     in.floes, a plan-view field of n x n floes (pair ridge, fix buoyancy/drag plan)
  sideview  in.sideview with --len (m): two bonded floes of 8 rows (seaice_beam, floe_coulomb,
            fix buoyancy/drag side); len 1600 gives about 1e5 particles

Reported, medians: loop time, steps per second, the shares of Pair, Bond, Neigh, Comm and
Modify in the loop (LAMMPS's timer), the CPU use of the loop, LAMMPS's own memory estimate
per rank and, on 1 rank, the peak resident memory of the process (from /usr/bin/time) per
particle; the 2-rank speed-up as the median of the pairwise ratios of the loop times.
Timings are never asserted.

  bench/scaling.py --scene floes --n 1000 --steps 50 [--repeat 3] [--lmp build/lmp_seaice]
  bench/scaling.py --scene sideview --len 1600 --steps 500
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MPIRUN = ["mpirun", "--oversubscribe", "--allow-run-as-root"]
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Modify")


def run(a, np):
    deck = {"floes": "in.floes", "sideview": "in.sideview"}[a.scene]
    cmd = [a.lmp, "-in", os.path.join(HERE, deck), "-log", "none", "-var", "steps", str(a.steps)]
    cmd += ["-var", "n", str(a.n)] if a.scene == "floes" else ["-var", "len", str(a.len)]
    if np == 1:
        cmd = ["/usr/bin/time", "-f", "maxrss %M"] + cmd
    else:
        cmd = MPIRUN + ["-np", str(np)] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, check=True)
    out = p.stdout + p.stderr
    m = re.search(r"Loop time of ([\d.e+-]+) on \d+ procs for \d+ steps with (\d+) atoms", out)
    r = {"loop": float(m.group(1)), "atoms": int(m.group(2))}
    m = re.search(r"([\d.]+)% CPU use with", out)
    r["cpu"] = float(m.group(1)) if m else float("nan")
    for s in SECTIONS:
        m = re.search(rf"^{s}\s*\|(?:\s*[\d.e+-]+\s*\|){{3}}\s*[\d.e+-]+\s*\|\s*([\d.]+)\s*$", out,
                      re.M)
        if not m:    # timer full adds %CPU columns
            m = re.search(rf"^{s}\s*\|(?:\s*[\d.e+-]+\s*\|){{3}}\s*[\d.e+-]+\s*\|\s*[\d.]+\s*\|"
                          r"\s*([\d.]+)", out, re.M)
        r[s] = float(m.group(1)) if m else 0.0
    m = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| \S+ \| ([\d.]+) Mbytes",
                  out)
    r["lmp_mb"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"maxrss (\d+)", out)
    r["rss_kb"] = int(m.group(1)) if m else None
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", choices=("floes", "sideview"), default="floes")
    ap.add_argument("--lmp", default=os.path.join(HERE, "..", "build", "lmp_seaice"))
    ap.add_argument("--n", type=int, default=1000, help="floes per side (floes)")
    ap.add_argument("--len", type=float, default=1600.0, help="floe length, m (sideview)")
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    res = {1: [], 2: []}
    for _ in range(a.repeat):
        for np in (1, 2):
            res[np].append(run(a, np))
    atoms = res[1][0]["atoms"]
    print(f"scene {a.scene}: {atoms} particles, {a.steps} steps, {a.repeat} alternating repeats, "
          "medians")
    for np in (1, 2):
        rs = res[np]
        loop = statistics.median(r["loop"] for r in rs)
        shares = ", ".join(f"{s} {statistics.median(r[s] for r in rs):.1f}%" for s in SECTIONS)
        loops = ", ".join(f"{r['loop']:.3f}" for r in rs)
        cpu = statistics.median(r["cpu"] for r in rs)
        mb = statistics.median(r["lmp_mb"] for r in rs)
        print(f"  {np} rank(s): loop {loop:.3f} s ({a.steps / loop:.1f} steps/s; all: {loops}), "
              f"CPU use {cpu:.0f}%; {shares}; LAMMPS memory {mb:.1f} MB per rank")
    rss = [r["rss_kb"] for r in res[1] if r["rss_kb"]]
    if rss:
        kb = statistics.median(rss)
        print(f"  1 rank peak resident memory {kb / 1024:.0f} MB, {kb * 1024 / atoms:.0f} bytes "
              "per particle (the whole process: LAMMPS, MPI and libraries included)")
    ratio = statistics.median(r1["loop"] / r2["loop"] for r1, r2 in zip(res[1], res[2]))
    print(f"  speed-up on 2 ranks (median of pairs): {ratio:.2f}")


if __name__ == "__main__":
    sys.exit(main())
