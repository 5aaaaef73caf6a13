#!/usr/bin/env python3
"""A floating elastic slab under end compression in 3d: its buckling stress and wavelength
against the floating-plate solution (a plate on a Winkler foundation k = rho_w g):

  sigma_cr = 2 sqrt(k D) / h,   Lambda = 2 pi (D / k)^(1/4),

with D = E h^3 / (12 (1 - nu^2)) of the bonds' E and nu, and with D = E' h^3 / 12 of the
slab's own plane-strain modulus E' = E_eff / (1 - nu_eff^2), measured in the run from the
elastic rise of the stress (20-60% of the peak).

  python3 plot.py [RUN_DIR] [--check | --json]

The wavelength is compute seaice/buckling's dominant wavelength along x (averaged over y) at
the first record where the buckle is 5% of the thickness high; its spread over the y strips
is printed beside it.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio  # noqa: E402

G = 9.81    # the deck's fix gravity
# --check: the peak stress within this band of the floating-plate stress with the slab's own
# E' (README: measured), the wavelength within this band of Lambda with the bonds' E and nu
STRESS_BAND = (1.0, 1.5)
WAVELENGTH_BAND = (0.85, 1.2)


def figures(run="."):
    t = lammpsio.read_avetime(os.path.join(run, "stress.txt"))
    scene = build.read_include(os.path.join(run, "floes.in"))
    p = lammpsio.read_params(os.path.join(run, "params.txt"))
    E, nu, rho_w = p["E"], p["nu"], p["rho_w"]
    h, length = scene["hmin"], scene["xhi1"] - scene["xlo1"]
    sh, stress, amp, lam = t["v_shortening"], t["v_stress"], t["c_buckle[2]"], t["c_buckle[1]"]
    peak, x_peak = analysis.peak(sh, stress)
    slope, r2 = analysis.elastic_rise(sh / length, stress)
    up = [i for i, a in enumerate(amp) if a > 0.05 * h]
    i = up[0] if up else None
    fig = dict(h=h, length=length, width=scene["slab_width"], E=E, nu=nu, peak=peak,
               strain_peak=x_peak / length, E_plane=slope, E_plane_over_bonds=slope * (1 - nu**2) / E,
               rise_r2=r2, wavelength=float(lam[i]) if up else math.nan,
               wavelength_strip_spread=float(t["c_buckle[5]"][i]) if up else math.nan)
    D, D_eff = E * h**3 / (12 * (1 - nu**2)), slope * h**3 / 12
    fig["sigma_cr"], fig["Lambda"] = analysis.floating_plate(D, h, rho_w, G)
    fig["sigma_cr_eff"], fig["Lambda_eff"] = analysis.floating_plate(D_eff, h, rho_w, G)
    fig["peak_ratio"] = peak / fig["sigma_cr"]
    fig["peak_ratio_eff"] = peak / fig["sigma_cr_eff"]
    fig["wavelength_ratio"] = fig["wavelength"] / fig["Lambda"]
    fig["wavelength_ratio_eff"] = fig["wavelength"] / fig["Lambda_eff"]
    return fig


def check(fig):
    return analysis.report([
        analysis.in_band("peak / sigma_cr(E')", STRESS_BAND, fig["peak_ratio_eff"]),
        analysis.in_band("wavelength / Lambda(E, nu)", WAVELENGTH_BAND, fig["wavelength_ratio"]),
    ])


def main():
    return analysis.figures_main(sys.argv[1:], figures, check)


if __name__ == "__main__":
    sys.exit(main())
