#!/usr/bin/env python3
"""LAMMPS's BPM impact scene (bench/in.impact, from examples/bpm/impact) with bpm/rotational
and with bond_style seaice_beam mapped to the same stiffnesses and strengths, in one
invocation, alternating: median Bond time per bond-step (ns), loop time, neighbor list builds
and bonds broken, and the ratios of bpm/rotational and of the others over beam (above 1:
seaice_beam is faster), with each ratio's min and max over the rounds.  With --base, an earlier
seaiceplugin.so (one with the simd keyword) runs the beam scene too; with --simd, the beam scene
runs with each of these settings of seaice_beam's simd keyword (the first is "beam"; the log's
line says which kernels ran).  Needs the current LAMMPS (BPM, PLUGIN).

  bench/impact.py --lmp LMP --plugin seaiceplugin.so [--base OLD.so] [--simd yes,avx2,no]
                  [--steps 1000] [--repeat 3]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(lmp, style, plugin, steps, simd="yes"):
    cmd = [lmp, "-in", os.path.join(HERE, "in.impact"), "-log", "none", "-var", "style", style,
           "-var", "steps", str(steps), "-var", "so", plugin, "-var", "simd", simd]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    kernels = re.search(r"Bond seaice_beam: simd \S+, the kernels compiled for (.*)", out)
    sec, cpu = {}, {}
    for k in ("Pair", "Bond", "Neigh", "Modify"):
        m = re.search(rf"^{k}\s*\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)\s*\|\s*[\d.e+-]+\s*\|\s*[\d.]+\s*\|"
                      r"\s*([\d.]+)", out, re.M)
        sec[k], cpu[k] = float(m.group(1)), float(m.group(2)) / 100    # wall, CPU fraction
    loop = float(re.search(r"Loop time of ([\d.e+-]+)", out).group(1))
    nbonds = int(re.findall(r"new total = (\d+)", out)[-1])
    natoms = int(re.search(r"Loop time of \S+ on \d+ procs for \d+ steps with (\d+) atoms",
                           out).group(1))
    # thermo: step ke pe c_tbond (bonds per atom, both ends, normalised by the atom count)
    last = re.findall(r"^\s+\d+\s+\S+\s+\S+\s+([\d.e+-]+)\s*$", out, re.M)[-1]
    left = round(float(last) * natoms / 2)
    builds = int(re.search(r"Neighbor list builds = (\d+)", out).group(1))
    ucpu = float(re.search(r"([\d.]+)% CPU use", out).group(1)) / 100
    return {"ns": sec["Bond"] / steps / nbonds * 1e9,
            "cpu_ns": sec["Bond"] * cpu["Bond"] / steps / nbonds * 1e9,
            "bond": sec["Bond"], "loop": loop, "cpu_loop": loop * ucpu,
            "neigh": sec["Neigh"], "pair": sec["Pair"], "builds": builds,
            "broken": nbonds - left, "kernels": kernels.group(1) if kernels else "-"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--base")
    ap.add_argument("--simd", default="yes")
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    simd = a.simd.split(",")
    cases = [("beam", a.plugin, simd[0]), ("bpm", a.plugin, "yes")]
    cases += [("simd " + s, a.plugin, s) for s in simd[1:]]
    cases += [("base", a.base, simd[0])] if a.base else []
    runs = {c: [] for c, _, _ in cases}
    for _ in range(a.repeat):
        for c, so, s in cases:
            runs[c].append(run(a.lmp, "bpm" if c == "bpm" else "beam", so, a.steps, s))
    print(f"{a.steps} steps, {a.repeat} alternating runs, medians:")
    for c, _, _ in cases:
        med = {k: statistics.median(x[k] for x in runs[c]) for k in runs[c][0] if k != "kernels"}
        print(f"  {c:5s} Bond {med['ns']:6.1f} ns per bond-step (CPU {med['cpu_ns']:5.1f}), "
              f"loop {med['loop']:6.2f} s (CPU {med['cpu_loop']:5.2f}) "
              f"(Bond {med['bond']:.2f}, Neigh {med['neigh']:.2f}, Pair {med['pair']:.2f}), "
              f"{med['builds']:.0f} neighbor list builds, {med['broken']:.0f} bonds broken, "
              f"kernels: {runs[c][0]['kernels']}")
    for c in [c for c, _, _ in cases if c != "beam"]:
        for k, what in (("ns", "Bond per bond-step"), ("cpu_ns", "Bond CPU"), ("loop", "loop"),
                        ("cpu_loop", "loop CPU")):
            rs = [o[k] / b[k] for b, o in zip(runs["beam"], runs[c])]
            print(f"  ratio {c}/beam, {what}: {statistics.median(rs):.2f} "
                  f"(min {min(rs):.2f}, max {max(rs):.2f})")


if __name__ == "__main__":
    sys.exit(main())
