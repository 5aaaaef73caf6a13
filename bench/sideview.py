#!/usr/bin/env python3
"""Time bond_style seaice_beam in the 2d side-view scene (bench/in.sideview: two floating
floes of about 500 disks each crushed into each other) with and without its dampers and its
breaking criterion: median Bond time per bond-step (ns) over alternating runs.  With --base,
a second launcher (e.g. an earlier build) runs the same variants, alternating with the first.
The variant damped-elastic-ledger adds compute seaice/energy (the bonds then tally their
dampers' work and the energy of broken bonds every step); it runs with --lmp only.

  bench/sideview.py --lmp build/lmp_seaice [--base OTHER_LMP] [--steps 6000] [--repeat 5]
      [--variants damped-elastic,damped-never,elastic,never]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
VARIANTS = {"damped-elastic": ("0.1", "elastic", "no"), "damped-never": ("0.1", "never", "no"),
            "elastic": ("0.0", "elastic", "no"), "never": ("0.0", "never", "no"),
            "damped-elastic-ledger": ("0.1", "elastic", "yes")}


def run(lmp, variant, steps, plugin=None):
    zeta, crit, ledger = VARIANTS[variant]
    cmd = lmp.split() + ["-in", os.path.join(HERE, "in.sideview"), "-log", "none",
                         "-var", "steps", str(steps), "-var", "zeta", zeta, "-var", "crit", crit]
    if ledger == "yes":
        cmd += ["-var", "ledger", "yes"]
    if plugin:
        cmd += ["-var", "plugin", "yes", "-var", "so", plugin]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    m = re.search(r"^Bond\s*\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)\s*\|\s*[\d.e+-]+\s*\|\s*[\d.]+\s*\|"
                  r"\s*([\d.]+)", out, re.M)
    bond, cpu = float(m.group(1)), float(m.group(2)) / 100    # wall time, its CPU fraction
    loop = float(re.search(r"Loop time of ([\d.e+-]+)", out).group(1))
    rows = re.findall(r"^\s+\d+\s+\d+\s+(\d+)\s+\S+\s+(\d+)\s*$", out, re.M)
    bonds = statistics.mean(int(r[0]) for r in rows)    # bonds, averaged over the thermo rows
    builds = int(re.search(r"Neighbor list builds = (\d+)", out).group(1))
    return {"ns": bond / steps / bonds * 1e9, "cpu_ns": bond * cpu / steps / bonds * 1e9,
            "bond": bond, "loop": loop,
            "broken": int(rows[-1][1]), "builds": builds}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--base")
    ap.add_argument("--plugin")
    ap.add_argument("--steps", type=int, default=6000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--variants", default="damped-elastic,damped-never,elastic,never")
    a = ap.parse_args()
    variants = a.variants.split(",")
    runs = {}
    for _ in range(a.repeat):
        for v in variants:
            for who, lmp in (("new", a.lmp), ("base", a.base)):
                if lmp and (who == "new" or VARIANTS[v][2] == "no"):
                    runs.setdefault((who, v), []).append(run(lmp, v, a.steps, a.plugin))
    print(f"{a.steps} steps, {a.repeat} alternating runs, medians (Bond wall and CPU ns per "
          f"bond-step, loop s, bonds broken, neighbor list builds):")
    for v in variants:
        line = f"  {v:15s}"
        for who in ("new", "base"):
            r = runs.get((who, v))
            if not r:
                continue
            med = {k: statistics.median(x[k] for x in r) for k in r[0]}
            line += (f"  {who}: {med['ns']:6.1f} ns (CPU {med['cpu_ns']:5.1f}) {med['loop']:6.2f} s "
                     f"broken {med['broken']:.0f} builds {med['builds']:.0f}")
        if ("base", v) in runs:
            pairs = list(zip(runs[("new", v)], runs[("base", v)]))
            ratio = statistics.median(b["ns"] / n["ns"] for n, b in pairs)
            cratio = statistics.median(b["cpu_ns"] / n["cpu_ns"] for n, b in pairs)
            line += f"  base/new {ratio:.2f} (CPU {cratio:.2f})"
        print(line)


if __name__ == "__main__":
    sys.exit(main())
