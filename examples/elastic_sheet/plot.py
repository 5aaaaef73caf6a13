#!/usr/bin/env python3
"""A floating elastic sheet under end compression: its buckling stress and wavelength against
the floating-plate solution (beam on a Winkler foundation k = rho_w g):

  sigma_cr = 2 sqrt(k D) / h = sqrt(rho_w g E h / 3),   Lambda = 2 pi (D / k)^(1/4),
  D = E h^3 / 12  (per metre of width, plane stress).

  python3 plot.py [RUN_DIR] [--check | --json]   one run: figures; --check tests them
  python3 plot.py --sweep sheet.csv              the sweep: sheet.png (peak stress and
                                                 wavelength against h, with the solution)

Each run's figures: the peak stress (Pa), the effective Young's modulus of the packing from the
elastic rise (stress against strain, 20-60% of the peak), the theory with the input E and with
that E_eff, and the dominant wavelength of the deflection (compute seaice/buckling) at the
first sample where the buckle is 5% of the thickness high.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio  # noqa: E402

G = 9.81    # the deck's fix gravity
# --check (the CI run, h = 0.5 m at 0.1 m/s): the peak within this band of the floating-plate
# stress with the packing's own E_eff, the wavelength within this band of the solution's.  The
# sweep (README) measured 1.16-1.77 (0.1 m/s) and 1.01-1.27 (0.025 m/s) for the stress, the
# overshoot of a load passing the buckling load faster than the buckle grows, and 0.78-1.14 for
# the wavelength at h = 0.25-2 m (the FFT resolves it to about 3%: 4 wavelengths, 64 bins, 8x padding)
STRESS_BAND = (1.0, 1.7)
WAVELENGTH_BAND = (0.9, 1.2)


def theory(E, h, rho_w=1025.0):
    """(sigma_cr in Pa, Lambda in m) of a floating sheet of modulus E and thickness h on water
    of density rho_w (seaice.analysis.floating_plate with D = E h^3 / 12)"""
    return analysis.floating_plate(E * h ** 3 / 12.0, h, rho_w, G)


def figures(run="."):
    t = lammpsio.read_avetime(os.path.join(run, "stress.txt"))
    scene = build.read_include(os.path.join(run, "floes.in"))
    h, length = scene["hmin"], scene["xhi1"] - scene["xlo1"]
    # the run's own E and rho_w (the deck's defaults may have been changed with -var)
    p = lammpsio.read_params(os.path.join(run, "params.txt"))
    E, rho_w = p["E"], p["rho_w"]
    sh, stress, amp, lam = t["v_shortening"], t["v_stress"], t["c_buckle[2]"], t["c_buckle[1]"]
    peak, x_peak = analysis.peak(sh, stress)
    slope, r2 = analysis.elastic_rise(sh / length, stress)
    up = np.flatnonzero(amp > 0.05 * h)
    fig = dict(h=h, length=length, peak=peak, strain_peak=x_peak / length, E_eff=slope,
               rise_r2=r2, wavelength=float(lam[up[0]]) if len(up) else math.nan)
    fig["E"] = E
    fig["sigma_cr"], fig["Lambda"] = theory(E, h, rho_w)
    fig["sigma_cr_eff"], fig["Lambda_eff"] = theory(slope, h, rho_w)
    fig["peak_ratio"] = peak / fig["sigma_cr"]
    fig["peak_ratio_eff"] = peak / fig["sigma_cr_eff"]
    fig["wavelength_ratio"] = fig["wavelength"] / fig["Lambda"]
    return fig


def check(fig):
    return analysis.report([
        analysis.in_band("peak / sigma_cr(E_eff)", STRESS_BAND, fig["peak_ratio_eff"]),
        analysis.in_band("wavelength / Lambda(E)", WAVELENGTH_BAND, fig["wavelength_ratio"]),
    ])


def plot_sweep(csv):
    from seaice.plot import plt

    t = lammpsio.read_csv(csv)
    ok = t["status"] == "ok"
    hs = np.geomspace(0.2, 2.5, 50)
    f, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.loglog(hs, [theory(1e8, h)[0] for h in hs], "k-", label="floating plate, E = 1e8 Pa")
    a2.loglog(hs, [theory(1e8, h)[1] for h in hs], "k-", label="floating plate, E = 1e8 Pa")
    for v, mk in zip(sorted(set(t["v"][ok])), "os^v"):
        sel = ok & (t["v"] == v)
        a1.loglog(t["h"][sel], t["peak"][sel], mk, label=f"DEM, v = {v:g} m/s")
        a2.loglog(t["h"][sel], t["wavelength"][sel], mk, label=f"DEM, v = {v:g} m/s")
    a1.set_xlabel("sheet thickness h (m)")
    a1.set_ylabel("peak compressive stress (Pa)")
    a2.set_xlabel("sheet thickness h (m)")
    a2.set_ylabel("buckling wavelength (m)")
    for a in (a1, a2):
        a.legend(fontsize=8)
    f.tight_layout()
    f.savefig("sheet.png", dpi=120)
    print("wrote sheet.png")


def main():
    if "--sweep" in sys.argv:
        plot_sweep(sys.argv[sys.argv.index("--sweep") + 1])
        return 0
    return analysis.figures_main(sys.argv[1:], figures, check)


if __name__ == "__main__":
    sys.exit(main())
