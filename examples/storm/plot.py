#!/usr/bin/env python3
"""A storm crossing a floe field against a coast: pictures and checks of in.storm's run.

  python3 plot.py [RUN_DIR] [--check | --json]

RUN_DIR (default .) holds the run's params.txt, drag0.txt, start.dump, storm.txt and
snap.dump.  The check: the wind force on the floes at rest at t = 0 (fix buoyancy/drag plan
reading storm.nc, bilinear in space and linear in time) equals the drag law summed over the
floes with the cyclone's own wind at their centres (seaice.forcing.Cyclone),

  F_a = rho_a (c_form 2 pi r (h - h_d) + c_skin pi r^2) |u| u,

within INTERP (the bilinear interpolation on a grid of rmax/6 of a vortex that curves on the
scale r: a relative error of order (dx/r)^2); and the storm drives the ice onto the coast
(a positive force on it once the storm's southern half, whose wind blows east, is over the
field).  Without options: writes storm.png (three plan views,
floes coloured by speed, with the storm's centre and radius of maximum wind) and
storm_series.png (the force on the coast, the wind force and the failures against time).
"""

import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import forcing, lammpsio, movie, snapshot  # noqa: E402

INTERP = 0.01
RHO_A, CA_FORM, CA_SKIN, DRAFT = 1.2754, 0.4, 2.5e-4, 0.9   # fix buoyancy/drag's defaults


def cyclone(p):
    return forcing.Cyclone((p["xstart"], p["ystorm"]), (p["vc"], 0.0), p["rmax"], p["vmax"])


def figures(run="."):
    p = lammpsio.read_params(os.path.join(run, "params.txt"))
    with open(os.path.join(run, "drag0.txt")) as f:
        drag0 = np.array(f.read().split()[1:3], float)
    start = snapshot.read_dump(os.path.join(run, "start.dump"))[0][1]
    r = start["radius"]
    u, v = cyclone(p).wind(start["x"], start["y"], 0.0)
    k = RHO_A * (CA_FORM * 2 * math.pi * r * p["h"] * (1 - DRAFT) + CA_SKIN * math.pi * r * r)
    expect = np.array([np.sum(k * np.hypot(u, v) * u), np.sum(k * np.hypot(u, v) * v)])
    t = lammpsio.read_avetime(os.path.join(run, "storm.txt"))
    coast = t["v_fcoast"]
    i = int(np.argmax(coast))
    return dict(floes=int(len(r)), drag0_x=float(drag0[0]), drag0_y=float(drag0[1]),
                expect0_x=float(expect[0]), expect0_y=float(expect[1]),
                drag0_error=float(np.hypot(*(drag0 - expect)) / np.hypot(*expect)),
                coast_peak=float(coast[i]), t_coast_peak=float(t["v_t"][i]),
                xc_coast_peak=float(t["v_xc"][i]), xcoast=p["xcoast"],
                failures=float(t["c_rp[5]"][-1]), failed_end=float(t["c_rp[3]"][-1]),
                vmax_ice=float(np.max(t["c_vmx"])), t_end=float(t["v_t"][-1]))


def check(fig):
    tests = [(f"wind force at t = 0 against the cyclone's formula: {fig['drag0_error']:.2e} "
              f"< {INTERP}", fig["drag0_error"] < INTERP),
             (f"the storm pushes the ice onto the coast: peak {fig['coast_peak']:.3g} N/m > 0",
              fig["coast_peak"] > 0)]
    for what, good in tests:
        print(f"  {'ok  ' if good else 'FAIL'} {what}")
    return all(good for _, good in tests)


def plots(run, fig):
    from seaice.plot import plt
    from matplotlib.patches import Circle

    p = lammpsio.read_params(os.path.join(run, "params.txt"))
    frames = snapshot.read_dump(os.path.join(run, "snap.dump"))
    picks = movie.pick(frames, [0, 0.5, -1])
    style = movie.Style(view="plan", color="v_speed", clim=(0, fig["vmax_ice"]),
                        cmap="magma", dt=p["dt"], label="floe speed (m/s)")
    xlim, ylim = movie.framing([frames[k] for k in picks])
    storm = cyclone(p)
    out, axes = plt.subplots(1, len(picks), figsize=(6 * len(picks), 6.5), layout="constrained")
    for ax, k in zip(axes, picks):
        step, frame = frames[k]
        disks = style.draw(ax, step, frame, xlim, ylim)
        t = step * p["dt"]
        cx, cy = storm.centre(t)
        gx, gy = np.meshgrid(np.linspace(*xlim, 12), np.linspace(*ylim, 12))
        wu, wv = storm.wind(gx, gy, t)
        ax.quiver(gx, gy, wu, wv, color="tab:cyan", scale=25 * 15, width=0.003)
        ax.add_patch(Circle((cx, cy), p["rmax"], fill=False, color="tab:cyan", lw=1.2, ls="--"))
        ax.plot([cx], [cy], "x", color="tab:cyan", ms=10)
        ax.axvline(p["xcoast"], color="k", lw=1.5)
    out.colorbar(disks, ax=list(axes), shrink=0.8, label="floe speed (m/s)")
    out.savefig(os.path.join(run, "storm.png"), dpi=90)
    plt.close(out)

    t = lammpsio.read_avetime(os.path.join(run, "storm.txt"))
    out, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, layout="constrained")
    a1.plot(t["v_t"], t["v_fcoast"], label="ice on the coast (N per m of coast)")
    a1.plot(t["v_t"], t["f_drag[2]"] / p["ly"], label="drag on the ice, x (N per m of coast)")
    a1.set_ylabel("force per unit length (N/m)")
    a1.legend()
    landfall = (p["xcoast"] - p["xstart"]) / p["vc"]
    for a in (a1, a2):
        a.axvline(landfall, color="grey", ls=":", lw=1)
    a2.plot(t["v_t"], t["c_rp[5]"], label="contact failures so far")
    a2.plot(t["v_t"], t["c_rp[3]"], label="failed contacts now")
    a2.set_xlabel("time (s); dotted: the storm's centre at the coast")
    a2.set_ylabel("contacts")
    a2.legend()
    out.savefig(os.path.join(run, "storm_series.png"), dpi=100)
    plt.close(out)
    return ["storm.png", "storm_series.png"]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    run = args[0] if args else "."
    fig = figures(run)
    if "--json" in sys.argv:
        print(json.dumps(fig, indent=1))
        return 0
    print(json.dumps(fig, indent=1))
    if "--check" in sys.argv:
        return 0 if check(fig) else 1
    print("wrote " + ", ".join(plots(run, fig)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
