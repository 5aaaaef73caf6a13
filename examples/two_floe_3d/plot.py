#!/usr/bin/env python3
"""Two slab floes pushed together in 3d: force per metre of ridge against shortening, broken
bonds, the first failure of each strip along the ridge line, and snapshots (a top view
coloured by elevation and cross sections).

  python3 plot.py [RUN_DIR] [--check | --json] [--strips S] [--ridge]
  python3 plot.py --cost LOG [LOG ...] [-o CSV]   the cost of each run of the logs (CPU ns per
                                                  bond-step, s per step, memory per rank)

RUN_DIR (default .) holds the run's stress.txt, broken.dump, snap.dump, ledger.txt and
floes.in.  Without --check: writes two_floe_3d.png (curves and the first failure per strip)
and two_floe_3d_snapshots.png.  With --check: exits 1 unless the run shows what the
experiment is about (tolerances below): the thin slab buckles before a bond breaks, the force
drops by more than 10x after its peak, the first broken bond lies inside the thin slab (its
distance from the driven edge is printed), and the energy ledger closes with the driven
edges' work.  With --json:
prints the run's figures as JSON (what a sweep records).  With --ridge: the ridge's shape on
the last snapshot, strip by strip along y (ridge_by_strip), and the ridging work over the
potential-energy gain (seaice.analysis.ridging_energy), with the figures.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from seaice import analysis, build, lammpsio, snapshot  # noqa: E402

MIN_DROP = 10.0         # peak / median post-failure force
BUCKLE = 0.02           # the thin slab's buckle before the first break, in units of h_min
LEDGER_TOL = 0.02       # the ledger's total within this fraction of the edges' work


def broken_bonds(path):
    """(time, x, y, z) of every broken bond in the dump local file, in the order they broke"""
    b = lammpsio.read_local_all(path)
    b = b[:, 2:6] if len(b) else np.zeros((0, 4))
    return b[np.argsort(b[:, 0], kind="stable")]


def box_y(run):
    """ylo, yhi of the box in the run's snapshots (periodic: the slabs' width)"""
    with open(os.path.join(run, "snap.dump")) as f:
        for line in f:
            if line.startswith("ITEM: BOX BOUNDS"):
                next(f)
                lo, hi = (float(v) for v in next(f).split()[:2])
                return lo, hi
    raise ValueError(f"{run}/snap.dump: no box bounds")


def ridge_by_strip(run, scene, ylo, yhi, nstrips):
    """The ridge's shape on the run's last snapshot in each of nstrips strips of the box's
    y extent [ylo, yhi):
    seaice.analysis.ridge_shape on the x and z of the spheres whose centres lie in the strip
    (their outline in bins one diameter wide), the level ice being the thicker slab's up to its
    starting end and the thinner one's beyond, as in 2d.  Returns the strips' mean and standard
    deviation of sail, keel, keel_over_sail, sail_angle and keel_angle (ridge_sail_mean, ...),
    and how many strips hold a ridge.  Porosity is left out: ridge_shape's is an area
    fraction of disks, not of spheres."""
    step, a = snapshot.read_dump(os.path.join(run, "snap.dump"))[-1]
    k = np.clip(((a["y"] - ylo) // ((yhi - ylo) / nstrips)).astype(int), 0, nstrips - 1)
    level = lambda left, right: lambda x: np.where(x < scene["xhi1"], left, right)  # noqa: E731
    shapes = []
    for s in range(nstrips):
        sel = k == s
        try:
            shapes.append(analysis.ridge_shape(
                a["x"][sel], a["z"][sel], a["radius"][sel], scene["diameter"],
                level(scene["freeboard1"], scene["freeboard2"]),
                level(scene["draft1"], scene["draft2"])))
        except ValueError:  # no ridge in this strip
            pass
    out = {"ridge_step": step, "ridge_strips": len(shapes)}
    for key in ("sail", "keel", "keel_over_sail", "sail_angle", "keel_angle", "x_ridge"):
        v = np.array([sh[key] for sh in shapes], float)
        v = v[np.isfinite(v)]
        out[f"ridge_{key}_mean"] = float(v.mean()) if len(v) else float("nan")
        out[f"ridge_{key}_std"] = float(v.std()) if len(v) else float("nan")
    return out


def figures(run=".", strips=None, ridge=False):
    t = lammpsio.read_avetime(os.path.join(run, "stress.txt"))
    sh, force = t["v_shortening"], t["v_force"]
    fig = analysis.ridging(sh, force)
    fig["force_peak"] = fig.pop("peak")
    scene = build.read_include(os.path.join(run, "floes.in"))
    fig["hmin"], fig["width"] = scene["hmin"], scene["slab_width"]
    fig["stress_peak"] = fig["force_peak"] / scene["hmin"]
    brk = broken_bonds(os.path.join(run, "broken.dump"))
    fig["nbroken"] = len(brk)
    if len(brk) or ridge:  # strips of 2 sphere rows along y, unless given
        ylo, yhi = box_y(run)
        n = strips or max(1, int(round((yhi - ylo) / (2 * scene["diameter"]))))
    if len(brk):
        t0, x0 = brk[0][0], brk[0][1]
        fig["first_break_t"], fig["first_break_x"] = t0, x0
        # the driven edge when the first bond broke (it moved left by the shortening)
        at = np.interp(t0, t["v_time"], sh)
        fig["first_break_edge_distance"] = scene["xhi2"] - at - x0
        fig["first_break_in_thin"] = bool(scene["xlo2"] - scene["diameter"] < x0
                                          < scene["xhi2"] - at + scene["diameter"])
        # the thin slab's buckle (amplitude of its dominant wave) just before the first break
        before = t["v_time"] <= t0
        fig["buckle_before_break"] = float(t["c_buckle[2]"][before][-1]) if before.any() else 0.0
        ff = analysis.first_failure_by_strip(brk[:, 0], brk[:, 1], brk[:, 2], ylo, yhi - ylo, n)
        fig["strips"], fig["strips_broken"] = n, ff["broken"]
        for k in ("t_spread", "x_spread", "t_std", "x_std"):
            fig["first_failure_" + k] = ff[k]
        fig["first_failure"] = {k: [float(v) for v in ff[k]] for k in ("y", "t", "x")}
    # the ridge at the end of the record: sail height and keel depth of the thin slab's ice
    fig["sail"], fig["keel"] = float(t["c_ridge[1]"][-1]), float(t["c_ridge[2]"][-1])
    fig["keel_to_sail"] = fig["keel"] / fig["sail"] if fig["sail"] > 0 else float("nan")
    if ridge:
        fig.update(ridge_by_strip(run, scene, ylo, yhi, n))
    ledger = os.path.join(run, "ledger.txt")
    if os.path.exists(ledger):
        led = lammpsio.read_avetime(ledger)
        b = analysis.ledger_budget(led)
        fig["work"], fig["ledger_closure"] = float(b["work"][-1]), b["closure"]
        if ridge:  # W/dPE and the drag's share (J over the whole slab width)
            e = analysis.ridging_energy(led)
            fig.update({k: v for k, v in e.items() if k not in ("band", "incremental_band",
                                                                  "work")})
    return fig, t, brk


def check(fig):
    tests = [
        ("the thin slab buckles before the first break",
         fig.get("buckle_before_break", 0.0) >= BUCKLE * fig["hmin"],
         f"amplitude {fig.get('buckle_before_break', float('nan')):.3g} m >= "
         f"{BUCKLE} h_min = {BUCKLE * fig['hmin']:.3g} m"),
        ("post-failure drop", fig["drop_ratio"] > MIN_DROP,
         f"peak/level = {fig['drop_ratio']:.3g} > {MIN_DROP} (peak {fig['force_peak']:.4g} N/m, "
         f"level {fig['level']:.4g} N/m)"),
        ("the first break is in the thin slab", fig.get("first_break_in_thin", False),
         f"x = {fig.get('first_break_x', float('nan')):.3g} m, "
         f"{fig.get('first_break_edge_distance', float('nan')):.3g} m from the driven edge"),
        ("the energy ledger closes with the edges' work",
         fig.get("ledger_closure", 1.0) < LEDGER_TOL,
         f"within {fig.get('ledger_closure', float('nan')):.2g} of the work "
         f"{fig.get('work', float('nan')):.4g} J < {LEDGER_TOL}"),
    ]
    return analysis.report(tests)


def plot(run, fig, t, brk):
    from seaice.plot import plt

    f, ax = plt.subplots(1, 3, figsize=(14, 4))
    ax[0].plot(t["v_shortening"], t["v_force"] / 1e3, "k-", lw=1)
    ax[0].set_xlabel("shortening (m)")
    ax[0].set_ylabel("force on the driven edge (kN per m of ridge)")
    ax2 = ax[0].twinx()
    ax2.plot(t["v_shortening"], t["v_nbroken"], "r-", lw=0.8)
    ax2.set_ylabel("broken bonds", color="r")
    ax[1].plot(t["v_shortening"], t["c_buckle[2]"], "b-", lw=1, label="amplitude")
    ax[1].plot(t["v_shortening"], t["c_ridge[1]"], "g-", lw=1, label="sail height")
    ax[1].plot(t["v_shortening"], t["c_ridge[2]"], "m-", lw=1, label="keel depth")
    ax[1].set_xlabel("shortening (m)")
    ax[1].set_ylabel("m")
    ax[1].legend(fontsize=8)
    if "first_failure" in fig:
        ff = fig["first_failure"]
        sc = ax[2].scatter(ff["y"], ff["x"], c=ff["t"], cmap="viridis")
        plt.colorbar(sc, ax=ax[2], label="time of the strip's first break (s)")
        ax[2].set_xlabel("y along the ridge line (m)")
        ax[2].set_ylabel("x of the strip's first broken bond (m)")
    f.tight_layout()
    f.savefig(os.path.join(run, "two_floe_3d.png"), dpi=120)

    frames = snapshot.read_dump(os.path.join(run, "snap.dump"))
    picks = sorted({0, len(frames) // 2, len(frames) - 1})
    f, ax = plt.subplots(2, len(picks), figsize=(5 * len(picks), 7), squeeze=False)
    for c, k in enumerate(picks):
        step, a = frames[k]
        order = np.argsort(a["z"])
        sc = ax[0][c].scatter(a["x"][order], a["y"][order], c=a["z"][order] + a["radius"][order],
                              s=2, cmap="terrain", vmin=-0.2, vmax=0.6)
        ax[0][c].set_title(f"step {step}: top view", fontsize=9)
        ax[0][c].set_xlabel("x (m)")
        ax[0][c].set_ylabel("y (m)")
        ax[0][c].set_aspect("equal")
        ymid = 0.5 * (a["y"].min() + a["y"].max())
        sel = np.abs(a["y"] - ymid) < a["radius"].max()
        ax[1][c].scatter(a["x"][sel], a["z"][sel], c=a["f_SEAICE_BEAM_STATE"][sel], s=4,
                         cmap="viridis", vmin=0, vmax=12)
        ax[1][c].axhline(0.0, color="m", lw=0.6)
        ax[1][c].set_title(f"cross section at y = {ymid:.2f} m (colour: intact bonds)",
                           fontsize=9)
        ax[1][c].set_xlabel("x (m)")
        ax[1][c].set_ylabel("z (m)")
    plt.colorbar(sc, ax=ax[0][-1], label="top of the sphere, z (m)")
    f.tight_layout()
    f.savefig(os.path.join(run, "two_floe_3d_snapshots.png"), dpi=110)
    print(f"wrote {run}/two_floe_3d.png and two_floe_3d_snapshots.png")
    if "ridge_x_ridge_mean" in fig:  # the ridge's stages: cross sections 15 m either side of it
        xr = fig["ridge_x_ridge_mean"]
        picks = sorted({round(q * (len(frames) - 1)) for q in (0, 0.25, 0.5, 0.75, 1)})
        f, ax = plt.subplots(len(picks), 1, figsize=(10, 2.2 * len(picks)), squeeze=False)
        for c, k in enumerate(picks):
            step, a = frames[k]
            ymid = 0.5 * (a["y"].min() + a["y"].max())
            sel = np.abs(a["y"] - ymid) < a["radius"].max()
            ax[c][0].scatter(a["x"][sel], a["z"][sel], c=a["f_SEAICE_BEAM_STATE"][sel],
                             s=6, cmap="viridis", vmin=0, vmax=12)
            ax[c][0].axhline(0.0, color="m", lw=0.6)
            ax[c][0].set_xlim(xr - 15, xr + 15)
            ax[c][0].set_aspect("equal")
            sh = np.interp(step, t["TimeStep"], t["v_shortening"])
            ax[c][0].set_title(f"step {step}, {sh:.1f} m of shortening: cross section at "
                               f"y = {ymid:.2f} m (colour: intact bonds)", fontsize=8)
            ax[c][0].set_ylabel("z (m)")
        ax[-1][0].set_xlabel("x (m)")
        f.tight_layout()
        f.savefig(os.path.join(run, "two_floe_3d_ridge.png"), dpi=110)
        print(f"wrote {run}/two_floe_3d_ridge.png")


def cost(log):
    """The cost of each run of a LAMMPS log: atoms, bonds, ranks, steps, loop wall time, the
    %CPU LAMMPS reports, Bond time, CPU ns per bond-step (Bond time x %CPU / (steps x bonds)),
    CPU s per step and the memory per rank (MB, max), one dict per run of more than 0 steps"""
    rows, bonds, mem = [], None, None
    with open(log) as f:
        lines = f.read().splitlines()
    for k, line in enumerate(lines):
        w = line.split()
        if len(w) == 2 and w[1] == "bonds" and bonds is None:
            bonds = int(w[0])
        if line.startswith("Per MPI rank memory allocation"):
            mem = float(line.split("=")[1].split("|")[2].split()[0])
        if line.startswith("Loop time of") and int(w[8]) > 0:
            run = dict(atoms=int(w[11]), bonds=bonds, ranks=int(w[5]), steps=int(w[8]),
                       loop_s=float(w[3]), memory_mb=mem)
            for later in lines[k + 1:k + 12]:
                if "% CPU use" in later:
                    run["cpu_share"] = float(later.split("%")[0]) / 100
                if later.startswith("Bond "):
                    run["bond_s"] = float(later.split("|")[2])
            share = run["cpu_share"] * run["ranks"]
            run["cpu_ns_per_bond_step"] = run["bond_s"] * share / (run["steps"] * bonds) * 1e9
            run["cpu_s_per_step"] = run["loop_s"] * share / run["steps"]
            rows.append(run)
    return rows


def main(argv):
    if argv and argv[0] == "--cost":
        out = argv[argv.index("-o") + 1] if "-o" in argv else None
        rows = []
        for log in (a for a in argv[1:] if a != "-o" and a != out):
            rows += [dict(log=log, **r) for r in cost(log)]
        for r in rows:
            print(", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                            for k, v in r.items()))
        if out:
            lammpsio.write_rows(out, rows)
        return 0
    strips = None
    if "--strips" in argv:
        i = argv.index("--strips")
        strips = int(argv[i + 1])
        del argv[i:i + 2]
    flags = [a for a in argv if a.startswith("--")]
    args = [a for a in argv if not a.startswith("--")]
    run = args[0] if args else "."
    fig, t, brk = figures(run, strips, "--ridge" in flags)
    if "--json" in flags:
        print(json.dumps(fig))
        return 0
    for k, v in fig.items():
        if not isinstance(v, dict):
            print(f"{k} = {v:.6g}" if isinstance(v, float) else f"{k} = {v}")
    if "--check" in flags:
        return 0 if check(fig) else 1
    plot(run, fig, t, brk)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
