#!/usr/bin/env python3
"""Side-by-side timing of the package's contact styles and LAMMPS's gran/hooke/history.

Scenes (--scene):
  packing  in.contacts, a dense 2d packing of polydisperse disks (floe_coulomb against
           gran/hooke/history with the same law), and the cost of each floe_coulomb feature
  chute    in.chute, LAMMPS's bench/in.chute (32,000 spheres, 3d, newton off; --data names
           the source's bench/data.chute), floe_coulomb against gran/hooke/history
  floes    in.floes, a plan-view floe field: pair ridge against floe_coulomb with the same
           pre-failure law (ridge's contacts fail and slide: its full cost per contact)

Each variant runs --repeat times, alternating, in this one invocation; each round prints the
host's load average (1, 5 and 15 min, at its end) and its variants' CPU times.  Reported: the
median Pair time per neighbor pair and step, in wall time and in CPU time (wall times the %CPU
of LAMMPS's `timer full`: on a loaded machine the wall time counts the waits), and the first
variant's CPU time over each variant's, the median of the rounds' ratios with their min and
max (above 1: the variant is faster than the first; with gran first, "gran over floe");
where the deck counts its contacts (in.floes: a c_ncs thermo column), also the CPU time per
contact and step, for styles whose contacts differ in number (ridge's failed floes override and
stay in contact).
Timings are never asserted.

  bench/contacts.py --scene packing [--lmp build/lmp_seaice] [--n 100] [--steps 2000] [--repeat 5]
  bench/contacts.py --scene chute --data ~/.cache/seaice/lammps-*/src/bench/data.chute
  bench/contacts.py --scene floes --n 200 --steps 400
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# variant name: in.<deck> variables
PACKING = {
    "floe": {"style": "floe", "dissipation": "no"},
    "floe+tally": {"style": "floe", "dissipation": "yes"},
    "gran": {"style": "gran"},
    "floe bare": {"style": "floe", "mu": "0.0", "zeta": "0.0"},
    "floe +damp": {"style": "floe", "mu": "0.0"},
    "floe +fric": {"style": "floe", "zeta": "0.0"},
    "floe bare+tally": {"style": "floe", "mu": "0.0", "zeta": "0.0", "dissipation": "yes"},
    "floe simd no": {"style": "floe", "dissipation": "no", "simd": "no"},
    "floe+tally simd no": {"style": "floe", "dissipation": "yes", "simd": "no"},
}
CHUTE = {
    "floe": {"style": "floe", "dissipation": "no"},
    "floe+tally": {"style": "floe", "dissipation": "yes"},
    "gran": {"style": "gran"},
    "floe bare": {"style": "floe", "mu": "0.0", "zeta": "0.0"},
    "floe hertz": {"style": "floe", "normal": "hertz"},
    "floe simd no": {"style": "floe", "dissipation": "no", "simd": "no"},
    "floe+tally simd no": {"style": "floe", "dissipation": "yes", "simd": "no"},
    # as users run them: floe_coulomb's defaults (zeta_t = zeta_n, the tally on) against gran
    # with its tangential dashpot (the same law, in.chute -var tdamp yes)
    "floe defaults": {"style": "floe", "dissipation": "yes", "tdamp": "yes"},
    "gran tdamp": {"style": "gran", "tdamp": "yes"},
    "floe defaults simd no": {"style": "floe", "dissipation": "yes", "tdamp": "yes", "simd": "no"},
    "floe defaults simd avx2": {"style": "floe", "dissipation": "yes", "tdamp": "yes",
                                "simd": "avx2"},
}
FLOES = {
    "floe+tally": {"style": "floe", "dissipation": "yes"},
    "floe": {"style": "floe"},
    "ridge": {"style": "ridge"},
    "ridge no failure": {"style": "ridge", "kic": "0"},
    "floe+tally simd no": {"style": "floe", "dissipation": "yes", "simd": "no"},
}
SCENES = {"packing": ("in.contacts", PACKING), "chute": ("in.chute", CHUTE),
          "floes": ("in.floes", FLOES)}


def run(lmp, deck, variables, extra):
    cmd = [lmp, "-in", os.path.join(HERE, deck), "-log", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    out = subprocess.run(cmd + extra, capture_output=True, text=True, check=True).stdout
    m = re.search(r"^Pair\s*\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)\s*\|\s*[\d.e+-]+\s*\|\s*[\d.]+\s*\|"
                  r"\s*([\d.]+)", out, re.M)
    pair, cpu = float(m.group(1)), float(m.group(2)) / 100
    neighs = float(re.search(r"Total # of neighbors = (\d+)", out).group(1))
    return pair, pair * cpu, neighs, mean_contacts(out)


def mean_contacts(out):
    """The mean number of contacts over the thermo rows, from a c_ncs column (twice the
    contacts: compute contact/atom summed over the atoms), or None."""
    lines = out.splitlines()
    for k, line in enumerate(lines):
        cols = line.split()
        if cols[:1] == ["Step"] and "c_ncs" in cols:
            col, rows = cols.index("c_ncs"), []
            for row in lines[k + 1:]:
                if row.startswith("Loop time"):
                    break
                rows.append(0.5 * float(row.split()[col]))
            return statistics.mean(rows)
    return None


def over_base(base, times):
    """The base's time over the variant's, round by round, and their median, min and max."""
    ratios = [b / t for b, t in zip(base, times)]
    return ratios, statistics.median(ratios), min(ratios), max(ratios)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", choices=SCENES, default="packing")
    ap.add_argument("--lmp", default=os.path.join(HERE, "..", "build", "lmp_seaice"))
    ap.add_argument("--plugin", default=None, help="seaiceplugin.so, for a LAMMPS with PLUGIN")
    ap.add_argument("--data", default="data.chute", help="bench/data.chute of the LAMMPS source")
    ap.add_argument("--n", type=int, default=None, help="disks or floes per side")
    ap.add_argument("--steps", type=int, default=None)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--variants", default=None, help="comma-separated subset, first is the base")
    a = ap.parse_args()
    deck, variants = SCENES[a.scene]
    names = a.variants.split(",") if a.variants else list(variants)
    extra = ["-var", "plugin", "yes", "-var", "so", a.plugin] if a.plugin else []
    common = {}
    if a.n:
        common["n"] = a.n
    if a.steps:
        common["steps"] = a.steps
    if a.scene == "chute":
        common["data"] = os.path.expanduser(a.data)
    if a.scene == "floes":
        common["contacts"] = "yes"
    steps = a.steps or {"packing": 2000, "chute": 500, "floes": 200}[a.scene]
    wall = {s: [] for s in names}
    cpu = {s: [] for s in names}
    contact = {s: [] for s in names}    # CPU ns per contact and step, where the deck counts them
    loads = []    # the 1-minute load average at the end of each round
    for k in range(a.repeat):
        for s in names:
            pair, pcpu, neighs, ncontacts = run(a.lmp, deck, {**variants[s], **common}, extra)
            wall[s].append(pair / steps / neighs * 1e9)    # ns per neighbor pair and step
            cpu[s].append(pcpu / steps / neighs * 1e9)
            if ncontacts:
                contact[s].append(pcpu / steps / ncontacts * 1e9)
        load = os.getloadavg()
        loads.append(load[0])
        print(f"round {k + 1}: load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; CPU ns "
              + ", ".join(f"{s} {cpu[s][-1]:.2f}" for s in names), flush=True)
    print(f"scene {a.scene} ({deck}), {steps} steps, {a.repeat} alternating rounds (load average "
          f"{min(loads):.2f} to {max(loads):.2f}), medians of the Pair time per neighbor pair and "
          "step:")
    base = names[0]
    for s in names:
        mw, mc = statistics.median(wall[s]), statistics.median(cpu[s])
        _, med, lo, hi = over_base(cpu[base], cpu[s])
        print(f"  {s:16s} {mw:7.2f} ns wall, {mc:7.2f} ns CPU, {base} over it (CPU, median of the "
              f"rounds' ratios) {med:.2f} (min {lo:.2f}, max {hi:.2f})"
              f"   (CPU all: {', '.join(f'{t:.2f}' for t in cpu[s])})")
    if all(contact[s] for s in names):
        print("per contact and step (CPU; the deck's mean number of contacts over its thermo rows):")
        for s in names:
            _, med, lo, hi = over_base(contact[base], contact[s])
            print(f"  {s:16s} {statistics.median(contact[s]):7.2f} ns CPU, {base} over it "
                  f"{med:.2f} (min {lo:.2f}, max {hi:.2f})")


if __name__ == "__main__":
    sys.exit(main())
