#!/usr/bin/env python3
"""Membrane and flexural stiffness of bonded slabs of 3, 4 and 5 close-packed layers against
plate theory (in.slab_flexure: cantilevers periodic in y, cylindrical bending, plane strain).

  python3 plot.py [RUN_DIR] [--check | --json]

Per slab of n layers and thickness h = d (1 + (n-1) sqrt(2/3)):
- the membrane stiffness A = Fx / strain (N/m), the strain the slope of the axial displacement
  against x over the slab's middle half; E' = A / h, the plane-strain modulus E / (1 - nu^2) of
  the bonded lattice (its effective moduli in one number, which is what cylindrical bending sees);
- the flexural stiffness D from the cubic term of the deflection w(x) = c0 + c1 x + c2 x^2 + c3 x^3
  fitted from one thickness past the clamp to one thickness before the tip: D = -Fz / (6 c3)
  (a cantilever's w''' = -F / D; shear and the clamp's compliance add only constant and
  linear terms);
- against plate theory with the measured E' (D_plate = E' h^3 / 12) and with the bonds' E, nu
  (E h^3 / (12 (1 - nu^2))), and against the layer sum of a lattice whose layers only stretch:
  n layers s = sqrt(2/3) d apart, each of membrane stiffness A / n, give
  D_layers = (A / n) s^2 n (n^2 - 1) / 12 = A s^2 (n^2 - 1) / 12.
  The continuum plate spreads the same A evenly over h = (n-1) s + d, the layer sum puts it at
  the layers' mid-planes and leaves out the bonds' own bending: D_layers < D < D_plate is what
  --check asks, with D / D_plate growing with n (towards the continuum).
"""
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import build, lammpsio, snapshot  # noqa: E402

LAYER = math.sqrt(2.0 / 3.0)
# --check: the cubic fits' rms residual below this fraction of the tip deflection
FIT_RMS = 0.01


def read_run(run):
    words = open(os.path.join(run, "params.txt")).read().split()
    p = {}
    k = 0
    while k < len(words):  # 'name v' pairs, and 'name v1 v2 v3' for the three slabs
        name, vals = words[k], []
        k += 1
        while k < len(words) and not words[k][0].isalpha():
            vals.append(float(words[k]))
            k += 1
        p[name] = vals[0] if len(vals) == 1 else vals
    return p


def frame(run, name):
    f = snapshot.read_dump(os.path.join(run, name))[-1][1]
    order = np.argsort(f["id"])
    return {c: v[order] for c, v in f.items()}


def figures(run="."):
    p = read_run(run)
    scene = build.read_include(os.path.join(run, "slabs.in"))
    ref, st, bd = (frame(run, f"slab_{s}.dump") for s in ("ref", "stretch", "bend"))
    E, nu, d = p["E"], p["nu"], p["d"]
    out = []
    for k in (1, 2, 3):
        sel = ref["mol"] == k
        x = ref["x"][sel]
        xlo, xhi, h = scene[f"xlo{k}"], scene[f"xhi{k}"], scene[f"h{k}"]
        n = round((h - d) / (LAYER * d)) + 1
        length = xhi - xlo
        mid = (x > xlo + 0.25 * length) & (x < xhi - 0.25 * length)
        strain = np.polyfit(x[mid], (st["x"] - ref["x"])[sel][mid], 1)[0]
        A = p["fx"][k - 1] / strain
        clamp = xlo + 2 * d
        fit = (x > clamp + h) & (x < xhi - h)
        w = (bd["z"] - ref["z"])[sel]
        c = np.polyfit(x[fit], w[fit], 3)
        resid = w[fit] - np.polyval(c, x[fit])
        D = -p["fz"][k - 1] / (6 * c[0])
        Ep = A / h
        r = dict(layers=n, h=h, A=A, E_plane=Ep, E_plane_over_bonds=Ep / (E / (1 - nu**2)), D=D,
                 D_plate=Ep * h**3 / 12, D_bonds=E * h**3 / (12 * (1 - nu**2)),
                 D_layers=A * (LAYER * d) ** 2 * (n * n - 1) / 12,
                 tip=float(np.max(np.abs(w))), fit_rms=float(np.sqrt(np.mean(resid**2))),
                 stretch_bend=float(np.max(np.abs((st["z"] - ref["z"])[sel]))))
        r["D_over_plate"] = D / r["D_plate"]
        r["D_over_bonds"] = D / r["D_bonds"]
        r["D_over_layers"] = D / r["D_layers"]
        out.append(r)
    return out


def check(rows):
    ok = True
    for r in rows:
        good = r["D_layers"] < r["D"] < r["D_plate"] and r["fit_rms"] < FIT_RMS * r["tip"]
        print(f"{r['layers']} layers: D_layers < D < D_plate: {r['D_layers']:.4g} < "
              f"{r['D']:.4g} < {r['D_plate']:.4g} N m (D / D_plate = {r['D_over_plate']:.3f}), "
              f"cubic fit rms {r['fit_rms'] / r['tip']:.2e} of the tip: {'ok' if good else 'FAIL'}")
        ok &= good
    ratios = [r["D_over_plate"] for r in rows]
    mono = all(a < b for a, b in zip(ratios, ratios[1:]))
    print(f"D / D_plate grows with the layers ({', '.join(f'{x:.3f}' for x in ratios)}): "
          f"{'ok' if mono else 'FAIL'}")
    return ok and mono


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    rows = figures(args[0] if args else ".")
    if "--json" in argv:
        print(json.dumps(rows, indent=1))
        return 0
    if "--check" in argv:
        return 0 if check(rows) else 1
    print(f"{'n':>2} {'h':>6} {'E_plane':>10} {'/E_bonds':>8} {'D':>10} {'D/plate':>8} "
          f"{'D/bonds':>8} {'D/layers':>8} {'fit rms':>8}")
    for r in rows:
        print(f"{r['layers']:>2} {r['h']:>6.3f} {r['E_plane']:>10.4g} "
              f"{r['E_plane_over_bonds']:>8.4f} {r['D']:>10.4g} {r['D_over_plate']:>8.4f} "
              f"{r['D_over_bonds']:>8.4f} {r['D_over_layers']:>8.4f} {r['fit_rms'] / r['tip']:>8.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
