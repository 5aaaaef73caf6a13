"""The `seaice` command: build floes, sweep parameters, analyse and plot LAMMPS output."""

import argparse
import json
import os
import sys


def _numbers(text, count, what):
    """Parse 'a,b,...' into `count` floats, or fail with a message naming `what`."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != count:
        raise argparse.ArgumentTypeError(f"{what}: expected {count} comma-separated numbers, "
                                         f"got '{text}'")
    return values


def _cmd_build_floes(a):
    from . import build
    floes = []
    for f in a.floe:  # X0 may be +G: G beyond the right end of the previous floe
        after = f.startswith("+")
        x0, length, h = _numbers(f[1:] if after else f, 3, "--floe X0,LENGTH,H")
        floes.append((f"+{x0!r}" if after else x0, length, h))
    box = _numbers(a.box, 4, "--box") if a.box else None
    if a.width is not None:  # 3d slabs, z vertical
        from . import slab
        scene = slab.slab_floes(floes, a.width, diameter=a.diameter, rows=a.rows,
                                rho_ice=a.rho_ice, rho_water=a.rho_water, poly=a.poly,
                                seed=a.seed, box=box, zlim=_numbers(a.ylim, 2, "--ylim"),
                                periodic=not a.free_edges, single_type=a.single_type)
    elif a.free_edges:
        raise ValueError("--free-edges: only with --width (3d slabs)")
    else:
        scene = build.side_floes(floes, diameter=a.diameter, rows=a.rows, rho_ice=a.rho_ice,
                                 rho_water=a.rho_water, poly=a.poly, seed=a.seed, box=box,
                                 ylim=_numbers(a.ylim, 2, "--ylim"), single_type=a.single_type,
                                 ends=a.ends)
    return _write_scene(scene, a)


def _write_scene(scene, a):
    """Write a scene's data file (a.output) and include file (a.include or OUTPUT.in)."""
    include = a.include or a.output + ".in"
    scene.write_data(a.output)
    scene.write_include(include, os.path.basename(a.output))
    print(scene.report())
    print(f"wrote {a.output} and {include}")
    return 0


def _cmd_build_field(a):
    from . import field
    thick = [float(v) for v in a.thickness.split(",")]
    if len(thick) not in (1, 2):
        raise ValueError(f"--thickness: H or LO,HI, got '{a.thickness}'")
    periodic = (("x" in a.periodic), ("y" in a.periodic))
    if a.periodic not in ("", "x", "y", "xy", "none"):
        raise ValueError(f"--periodic: x, y, xy or none, got '{a.periodic}'")
    walls = tuple(side in a.walls.split(",") for side in field.Field.WALLS)
    unknown = set(a.walls.split(",")) - set(field.Field.WALLS) - {"", "none"}
    if unknown:
        raise ValueError(f"--walls: sides are xlo, xhi, ylo, yhi, got '{a.walls}'")
    f = field.field(fraction=a.fraction, number=a.number,
                    box=_numbers(a.box, 2, "--box") if a.box else None, aspect=a.aspect,
                    dmin=a.dmin, dmax=a.dmax, dist=a.dist, alpha=a.alpha,
                    thickness=(thick[0], thick[-1]), periodic=periodic, walls=walls,
                    wall_width=a.wall_width, rho_ice=a.rho_ice, gap=a.gap, seed=a.seed)
    return _write_scene(f, a)


def _print_figures(figures, as_json):
    """Print a dict of figures as JSON or as 'key = value' lines."""
    if as_json:
        print(json.dumps(figures, indent=1))
    else:
        for k, v in figures.items():
            print(f"{k} = {v:.10g}" if isinstance(v, float) else f"{k} = {v}")


def _cmd_analyze_ridging(a):
    from . import analysis, lammpsio
    out = {}
    for path in a.file:
        t = lammpsio.read_table(path, a.run)
        _, x, _, y = lammpsio.xy(t, a.x, a.y, path)
        out[path] = analysis.ridging(x, y, a.fraction, a.offset)
    if len(out) == 1:
        _print_figures(out[a.file[0]], a.json)
    elif a.json:
        print(json.dumps(out, indent=1))
    else:
        for path, figures in out.items():
            print(f"{path}:")
            _print_figures(figures, False)
    return 0


def _cmd_fit_powerlaw(a):
    from . import analysis, lammpsio
    t = lammpsio.read_table(a.csv)
    fit = analysis.powerlaw_fit(lammpsio.column(t, a.x, a.csv), lammpsio.column(t, a.y, a.csv),
                                a.confidence)
    if a.json:
        print(json.dumps(fit, indent=1))
    else:
        pct = round(100 * a.confidence)
        print(f"{a.y} = a {a.x}^b:  a = {fit['a']:.6g}, b = {fit['b']:.6g} "
              f"({pct}% CI {fit['b_lo']:.6g} .. {fit['b_hi']:.6g}), r^2 = {fit['r2']:.6f}, "
              f"n = {fit['n']}")
    return 0


def _cmd_sweep(a):
    from . import slurm, sweep
    s = sweep.Sweep(a.grid, out=a.out, csv_path=a.csv, jobs=a.jobs, np=a.np, lmp=a.lmp,
                    retry_failed=a.retry_failed)
    if a.slurm_task:
        return slurm.run_task(s, a.slurm_task)
    if a.dry_run:
        if a.scheduler == "slurm":
            names = [c["name"] for c in s.todo()]
            if names:
                print(slurm.batch_script(s, names, os.path.join(s.out, "slurm", "cases.txt")),
                      end="")
            print("cases: " + " ".join(names) if names else "nothing to do")
        else:
            sweep.dry_run(s)
        return 0
    try:
        if a.scheduler == "slurm":
            return 1 if slurm.run_slurm(s, wait=not a.no_wait) else 0
        return 1 if s.run() else 0
    except KeyboardInterrupt:
        return 130
    except sweep.Stopped as e:
        return 128 + e.signum


def _movie_style(a):
    from . import movie, snapshot
    frames = snapshot.read_dump(a.dump)[::a.every]
    clim = _numbers(a.clim, 2, "--clim") if a.clim else None
    style = movie.Style(view=a.view, color=a.color, clim=clim, cmap=a.cmap,
                        exaggeration=a.exaggeration, sea_level=a.sea_level, dt=a.dt,
                        width=a.width, label=a.label, log=a.log)
    lims = [_numbers(v, 2, n) if v else None for v, n in ((a.xlim, "--xlim"), (a.ylim, "--ylim"))]
    return movie, frames, style, lims


def _cmd_movie(a):
    movie, frames, style, (xlim, ylim) = _movie_style(a)
    n = movie.movie(frames, a.output, style, fps=a.fps, xlim=xlim, ylim=ylim)
    print(f"wrote {a.output} ({n} frames, {n / a.fps:.1f} s at {a.fps} frames/s)")
    return 0


def _cmd_snapshot(a):
    movie, frames, style, (xlim, ylim) = _movie_style(a)
    movie.snapshots(frames, _numbers(a.frames, len(a.frames.split(",")), "--frames"), a.output,
                    style, xlim=xlim, ylim=ylim)
    print(f"wrote {a.output}")
    return 0


def _cmd_forcing_cyclone(a):
    import numpy as np
    from . import forcing
    x0, x1, nx, y0, y1, ny = _numbers(a.grid, 6, "--grid X0,X1,NX,Y0,Y1,NY")
    t0, t1, nt = _numbers(a.times, 3, "--times T0,T1,NT")
    if min(nx, ny) < 2 or nt < 1 or x1 <= x0 or y1 <= y0:
        raise ValueError("--grid needs X1 > X0, Y1 > Y0 and 2 or more points on each axis; "
                         "--times 1 or more records")
    c = forcing.Cyclone(_numbers(a.start, 2, "--start X,Y"),
                        _numbers(a.velocity, 2, "--velocity U,V"), a.rmax, a.vmax,
                        decay=a.decay, inflow=a.inflow, hemisphere=a.hemisphere)
    forcing.write_cyclone(a.output, c, np.linspace(x0, x1, int(nx)), np.linspace(y0, y1, int(ny)),
                          np.linspace(t0, t1, int(nt)))
    print(f"wrote {a.output}: u10, v10 on {int(nx)} x {int(ny)} points, {int(nt)} records")
    return 0


def _cmd_plot_stress(a):
    from . import plot
    plot.stress(a.file, a.output, a.x, a.y, a.label, a.xlabel, a.ylabel, a.logy, a.run, a.title)
    print(f"wrote {a.output}")
    return 0


def _cmd_plot_runtime(a):
    from . import plot
    rows = plot.runtime(a.csv, a.output, a.y, a.label, a.name, a.ylabel, a.title)
    for path, r in zip(a.csv, rows):
        print(path + ": " + ", ".join(f"{v:g}: {c:.3g} s, {e:.3g}" for v, c, e in r))
    return 0


def _cmd_plot_fit(a):
    from . import plot
    f = plot.fit(a.csv, a.output, a.x, a.y, a.xlabel, a.ylabel, a.confidence, a.title)
    print(f"b = {f['b']:.6g} ({f['b_lo']:.6g} .. {f['b_hi']:.6g}); wrote {a.output}")
    return 0


def _parser():
    fmt = argparse.RawDescriptionHelpFormatter
    p = argparse.ArgumentParser(prog="seaice", formatter_class=fmt, description=(
        "SEAICE tools: build side-view floe scenes for LAMMPS, run parameter sweeps,\n"
        "analyse stress records and plot them.  'seaice COMMAND WHAT --help' for each."),
        epilog=(
        "typical use:\n"
        "  seaice build floes --floe -20,19.5,1 --floe 0.5,19.5,0.5 --diameter 0.25 -o s.data\n"
        "  seaice sweep thickness.toml -j 2              # -> results.csv\n"
        "  seaice analyze ridging stress.txt --x v_strain --y v_stress\n"
        "  seaice fit powerlaw results.csv --x hmin --y peak\n"
        "  seaice plot stress a/stress.txt b/stress.txt --x v_strain --y v_stress -o s.png\n"
        "  seaice plot fit results.csv --x hmin --y peak -o peak.png\n"
        "  seaice plot runtime timestep.csv --y draft_error --label dt -o error_runtime.png\n"
        "More in tools/README.md."))
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    b = sub.add_parser("build", help="write LAMMPS input scenes").add_subparsers(
        dest="what", required=True, metavar="WHAT")
    f = b.add_parser("floes", formatter_class=fmt, help="side-view bonded floes (2d data file)",
                     description=(
        "Write a LAMMPS data file (atom_style hybrid sphere bond) of side-view floes: 2d,\n"
        "x horizontal, y vertical, sea level at y = 0, per metre out of plane.  Each floe is a\n"
        "triangular packing of disks of diameter d (rows d sin60 apart, odd rows shifted d/2),\n"
        "every pair of neighbours bonded (bond type 1), floating at its own equilibrium\n"
        "(Archimedes on the actual disks).  Floe k has atom type k and molecule ID k.\n"
        "Rows per floe: n = max(1, round((h - d)/(d sin60)) + 1); real thickness\n"
        "d + (n-1) d sin60 (reported, with draft, freeboard and mass per metre).\n\n"
        "Also writes an include file (default OUTPUT.in) to include right after read_data:\n"
        "it sets the disc masses (set group all density/disc RHO_ICE, as read_data makes\n"
        "sphere masses), groups floe<k>, edge_left (outermost particle of every row at the\n"
        "left end of the first floe), edge_right (same, right end of the last floe), and\n"
        "variables nfloes, diameter, rho_ice, rho_water, hmin, h<k>, draft<k>, freeboard<k>,\n"
        "m<k> (kg/m), xlo<k>, xhi<k>.\n\n"
        "With --width W: 3d slab floes (x along the compression, y along the ridge line, z\n"
        "vertical, sea level z = 0), W wide: close-packed spheres in layers across the\n"
        "thickness (face-centred cubic, layers sqrt(2/3) d apart; --rows counts layers; real\n"
        "thickness d + (n-1) sqrt(2/3) d), every pair of lattice neighbours bonded, each floe\n"
        "floating at its own equilibrium on sphere caps.  y is periodic (an even number of\n"
        "rows >= 4 fills W = ny d sin60, bonds cross the boundary) unless --free-edges.  The\n"
        "same groups and variables, the masses m<k> per metre of width, and slab_width (m),\n"
        "periodic_y.\n\n"
        "example: seaice build floes --floe -20,19.5,1.0 --floe 0.5,19.5,0.5 \\\n"
        "             --diameter 0.25 -o two_floes.data"))
    f.add_argument("--floe", action="append", required=True, metavar="X0,LENGTH,H",
                   help="a floe: x of its left end, its length and thickness (m); repeat. "
                        "X0 = +G places it G beyond the right end of the floe before")
    g = f.add_mutually_exclusive_group(required=True)
    g.add_argument("--diameter", type=float, metavar="D", help="particle diameter (m)")
    g.add_argument("--rows", type=int, metavar="N",
                   help="rows across the thinnest floe instead (sets D from its thickness)")
    f.add_argument("--rho-ice", type=float, default=917.0, help="ice density (kg/m^3; 917)")
    f.add_argument("--rho-water", type=float, default=1025.0,
                   help="water density (kg/m^3; 1025)")
    f.add_argument("--poly", type=float, default=0.0, metavar="P",
                   help="polydispersity: radii uniform in [r(1-P), r(1+P)] (0)")
    f.add_argument("--seed", type=int, help="random seed for --poly")
    f.add_argument("--box", metavar="XLO,XHI,YLO,YHI",
                   help="simulation box (m); default 2 D beyond the floes in x and --ylim in y")
    f.add_argument("--ylim", default="-10,10", metavar="YLO,YHI",
                   help="default vertical box extent (m; -10,10), widened to 4 D beyond the "
                        "particles")
    f.add_argument("--single-type", action="store_true", help="all particles atom type 1")
    f.add_argument("--width", type=float, metavar="W",
                   help="3d slab floes W wide along y (m); --box is then XLO,XHI,ZLO,ZHI and "
                        "--ylim the vertical (z) extent")
    f.add_argument("--free-edges", action="store_true",
                   help="with --width: free lateral edges instead of periodic in y")
    f.add_argument("--ends", choices=("flat", "lattice"), default="flat",
                   help="side view: flat: every row reaches the floe's end lines (end disks of radius D/4 "
                        "fill the short rows); lattice: toothed ends, every other row D/2 "
                        "short (flat)")
    f.add_argument("-o", "--output", required=True, help="data file to write")
    f.add_argument("--include", help="include file to write (default OUTPUT.in)")
    f.set_defaults(func=_cmd_build_floes)
    fd = b.add_parser("field", formatter_class=fmt, help="plan-view random floe field (2d data "
                      "file for pair_style ridge)", description=(
        "Write a LAMMPS data file (atom_style sphere, one particle per floe, with a Thickness\n"
        "section) of a random non-overlapping field of disks in the box [0,LX] x [0,LY]:\n"
        "diameters uniform or power-law in [DMIN, DMAX], filled to an area fraction (up to\n"
        "about 0.8; overlaps removed by a vectorised relaxation).  Floes whose disks reach\n"
        "within --wall-width of a closed side form its wall group (atom type 2).  The\n"
        "density column is 3 rho_i h/(4 r), so that read_data's mass 4/3 pi r^3 density is\n"
        "the floe's rho_i pi r^2 h.  Read it with\n"
        "  fix h all property/atom d_thickness\n"
        "  read_data field.data fix h NULL Thickness\n"
        "  include field.data.in\n"
        "The include file defines groups field, walls, wall_<side> and variables field_n,\n"
        "field_nfield, field_fraction, field_dmin, _dmax, _hmin, _hmax, _rho_ice, _lx, _ly.\n\n"
        "example: seaice build field --number 2000 --fraction 0.7 --walls xlo,xhi \\\n"
        "             --periodic y --seed 1 -o field.data"))
    size = fd.add_mutually_exclusive_group(required=True)
    size.add_argument("--number", type=int, metavar="N", help="number of floes (sets the box)")
    size.add_argument("--box", metavar="LX,LY", help="box (m), filled to --fraction")
    fd.add_argument("--fraction", type=float, default=0.7, help="area fraction (0.7)")
    fd.add_argument("--aspect", type=float, default=1.0, help="LY/LX with --number (1)")
    fd.add_argument("--dmin", type=float, default=40.0, help="smallest diameter (m; 40)")
    fd.add_argument("--dmax", type=float, default=200.0, help="largest diameter (m; 200)")
    fd.add_argument("--dist", choices=("uniform", "powerlaw"), default="uniform",
                    help="diameter distribution: uniform in D, or p(D) ~ D^-ALPHA (uniform)")
    fd.add_argument("--alpha", type=float, default=3.0, help="power-law exponent (3)")
    fd.add_argument("--thickness", default="1", metavar="H|LO,HI",
                    help="floe thickness (m): constant H, or uniform in [LO, HI] (1)")
    fd.add_argument("--periodic", default="y", help="periodic directions: x, y, xy, none (y)")
    fd.add_argument("--walls", default="xlo,xhi",
                    help="closed sides with a wall group: xlo,xhi,ylo,yhi or none (xlo,xhi)")
    fd.add_argument("--wall-width", type=float, metavar="W",
                    help="floes reaching within W of a walled side are its wall (DMAX)")
    fd.add_argument("--rho-ice", type=float, default=917.0, help="ice density (kg/m^3; 917)")
    fd.add_argument("--gap", type=float, default=1e-3,
                    help="floes end at least (1 + GAP/2)(r_i + r_j) apart (1e-3)")
    fd.add_argument("--seed", type=int, help="random seed")
    fd.add_argument("-o", "--output", required=True, help="data file to write")
    fd.add_argument("--include", help="include file to write (default OUTPUT.in)")
    fd.set_defaults(func=_cmd_build_field)

    sw = sub.add_parser("sweep", formatter_class=fmt, help="run a parameter sweep of LAMMPS runs",
                        description=(
        "Run a LAMMPS deck once per case of a grid file (TOML), K runs at a time, each in its\n"
        "own folder GRIDDIR/GRIDNAME.runs/<case>/, named from its parameters\n"
        "('hmin=0.5_dt=1e-05'), as\n"
        "    [mpirun -np N] LMP -in DECK -log log.lammps -var NAME VALUE ...\n"
        "with stdout.txt and stderr.txt beside.  A case is done when its folder has\n"
        "done.json (parameters, status, figures, cpu_s = user+sys CPU seconds of all its\n"
        "processes, wall_s, and lammps_wall_s = LAMMPS's 'Total wall time'); a rerun skips\n"
        "done cases, so an interrupted sweep resumes.  A case fails on a nonzero exit, an ERROR line in its log,\n"
        "or a failing analyze command; failures never stop the others and are listed at the\n"
        "end with the tail of their log.  Every sweep ends by rewriting results.csv (beside\n"
        "the grid file) from all done.json: one row per case, its parameters, status, times\n"
        "and figures.\n\n"
        "LMP: --lmp, else $SEAICE_LMP, else lmp_seaice on PATH; with $SEAICE_PLUGIN set (a\n"
        "seaiceplugin.so) every run also gets -var plugin yes -var so $SEAICE_PLUGIN.\n\n"
        "Grid file (paths relative to it):\n"
        '  deck = "in.two_floe"          # the LAMMPS input, copied into every case folder\n'
        '  copy = ["floes.data"]         # other files to copy there\n'
        "  np = 1                        # MPI ranks per run\n"
        "  jobs = 2                      # runs at once\n"
        '  analyze = "seaice analyze ridging stress.txt --x v_strain --y v_stress --json"\n'
        "                                # optional, run in the case folder after a good run;\n"
        "                                # prints JSON or 'key = value' lines: the figures\n"
        "  [vars]                        # -var values common to every case\n"
        "  short = 1\n"
        "  [grid]                        # every combination of these lists is a case\n"
        "  hmin = [0.25, 0.5, 1.0]\n"
        "  dt = [1e-5, 2e-5]\n"
        "  [[case]]                      # optional extra cases, one table of -var values each\n"
        "  hmin = 2.0\n"
        "  dt = 1e-5\n"
        "  [slurm]                       # optional, for --scheduler slurm\n"
        '  sbatch = ["--time=02:00:00", "--partition=compute"]   # #SBATCH lines\n'
        '  srun = ["--mpi=pmix"]         # options of the srun that starts each case\n\n'
        "--scheduler slurm submits the cases still to do as one job array (a task per case,\n"
        "--ntasks=NP; -j K lets K tasks run at once), waits for it and writes the same\n"
        "results.csv; failed and unfinished tasks are listed with the tails of their logs.\n"
        "SIGTERM or Ctrl-C stops the running cases (with slurm: scancel); a case stopped\n"
        "mid-run is never counted done and reruns next time."))
    sw.add_argument("grid", metavar="GRID.toml", help="the grid file")
    sw.add_argument("-j", "--jobs", type=int, help="runs at once (default: the grid's jobs, or 1)")
    sw.add_argument("--np", type=int, help="MPI ranks per run (default: the grid's np, or 1)")
    sw.add_argument("--lmp", help="LAMMPS executable (default $SEAICE_LMP or lmp_seaice)")
    sw.add_argument("--out", help="folder of the case folders (default GRIDDIR/GRIDNAME.runs)")
    sw.add_argument("--csv", help="results table (default GRIDDIR/results.csv)")
    sw.add_argument("--retry-failed", action="store_true", help="rerun the failed cases too")
    sw.add_argument("--dry-run", action="store_true",
                    help="print the command of every case still to do (with --scheduler slurm: "
                         "the batch script), run nothing")
    sw.add_argument("--scheduler", choices=("local", "slurm"), default="local",
                    help="local processes (default), or a Slurm job array: one task per case, "
                         "srun for its ranks")
    sw.add_argument("--no-wait", action="store_true",
                    help="slurm: submit and return; the same command later gathers the CSV")
    sw.add_argument("--slurm-task", metavar="LIST", help=argparse.SUPPRESS)
    sw.set_defaults(func=_cmd_sweep)

    def pictures(sp):
        sp.add_argument("dump", metavar="DUMP", help="a LAMMPS dump custom file with x y radius")
        sp.add_argument("-o", "--output", required=True, help="file to write")
        sp.add_argument("--view", choices=("side", "plan"), default="side",
                        help="side: a vertical section with the sea level; plan: from above")
        sp.add_argument("--color", metavar="COLUMN",
                        help="per-atom column that colours the floes (default: one colour)")
        sp.add_argument("--clim", metavar="LO,HI", help="its colour limits (default: its range)")
        sp.add_argument("--label", help="colour bar label (default: the column name)")
        sp.add_argument("--log", action="store_true",
                        help="colours on a log scale (from 1e-6 of the top when LO <= 0)")
        sp.add_argument("--cmap", default="viridis", help="matplotlib colour map (viridis)")
        sp.add_argument("--exaggeration", type=float, default=1.0,
                        help="side view: vertical scale factor (1)")
        sp.add_argument("--sea-level", type=float, default=0.0, help="side view (m; 0)")
        sp.add_argument("--dt", type=float, help="timestep (s): titles give the time")
        sp.add_argument("--every", type=int, default=1, help="use every N-th frame (1)")
        sp.add_argument("--xlim", metavar="LO,HI", help="x range (m; default: the floes)")
        sp.add_argument("--ylim", metavar="LO,HI", help="y range (m; default: the floes)")
        sp.add_argument("--width", type=int, default=1280, help="image width in pixels (1280)")

    mv = sub.add_parser("movie", formatter_class=fmt, help="a movie (mp4, gif) from a dump",
                        description=(
        "Draw every frame of a LAMMPS 'dump custom' file (columns x y radius, and the one of\n"
        "--color) on the same axes and join them with ffmpeg into an .mp4 (H.264) or .gif.\n"
        "The axes hold every floe of every frame (their extent plus 5%), the figure has the\n"
        "data's shape (times --exaggeration in the side view).\n\n"
        "examples:\n"
        "  seaice movie snap.dump -o two_floe.mp4 --color f_SEAICE_BEAM_STATE --clim 0,6 \\\n"
        "      --label 'intact bonds' --exaggeration 4 --dt 8.3e-5\n"
        "  seaice movie snap_k0.dump -o uniaxial.mp4 --view plan --fps 15"))
    pictures(mv)
    mv.add_argument("--fps", type=int, default=10, help="frames per second (10)")
    mv.set_defaults(func=_cmd_movie)
    sn = sub.add_parser("snapshot", formatter_class=fmt, help="snapshots from a dump (PNG)",
                        description=(
        "A column of frames of a LAMMPS 'dump custom' file in one PNG, framed as 'seaice\n"
        "movie' frames them.  --frames: indices (negative from the end) or shares of the run\n"
        "(0.5: the middle frame).\n\n"
        "example: seaice snapshot snap.dump -o snaps.png --frames 0,0.5,-1 --exaggeration 4"))
    pictures(sn)
    sn.add_argument("--frames", default="0,-1", help="frames to show (0,-1: first and last)")
    sn.set_defaults(func=_cmd_snapshot)

    fo = sub.add_parser("forcing", help="write forcing files (NetCDF) for fix buoyancy/drag"
                        ).add_subparsers(dest="what", required=True, metavar="WHAT")
    cy = fo.add_parser("cyclone", formatter_class=fmt, help="a moving cyclone's wind field",
                       description=(
        "Write the 10 m wind (u10, v10, m s-1) of a cyclone moving in a straight line as a\n"
        "CF NetCDF file on a regular x/y grid (m) and a time axis (seconds since the start),\n"
        "for 'fix buoyancy/drag plan wind netcdf FILE u10 v10'.  The vortex: tangential\n"
        "wind VMAX r/RMAX inside RMAX, VMAX (RMAX/r)^DECAY outside, turned INFLOW degrees\n"
        "towards the centre (anticlockwise in the north), plus the translation velocity\n"
        "weighted by v(r)/VMAX.\n\n"
        "example: seaice forcing cyclone --grid -20e3,20e3,201,-15e3,15e3,151 \\\n"
        "             --times 0,3600,13 --start -15e3,0 --velocity 8,0 --rmax 3e3 --vmax 25 \\\n"
        "             -o storm.nc"))
    cy.add_argument("--grid", required=True, metavar="X0,X1,NX,Y0,Y1,NY",
                    help="grid extent (m) and points along x and y")
    cy.add_argument("--times", required=True, metavar="T0,T1,NT",
                    help="first and last record (s) and the number of records")
    cy.add_argument("--start", required=True, metavar="X,Y", help="centre at t = 0 (m)")
    cy.add_argument("--velocity", required=True, metavar="U,V", help="its velocity (m/s)")
    cy.add_argument("--rmax", type=float, required=True, help="radius of maximum wind (m)")
    cy.add_argument("--vmax", type=float, required=True, help="maximum tangential wind (m/s)")
    cy.add_argument("--decay", type=float, default=0.6, help="outer decay exponent (0.6)")
    cy.add_argument("--inflow", type=float, default=20.0, help="inflow angle (degrees; 20)")
    cy.add_argument("--hemisphere", choices=("north", "south"), default="north")
    cy.add_argument("-o", "--output", required=True, help="NetCDF file to write")
    cy.set_defaults(func=_cmd_forcing_cyclone)

    columns = ("Columns are named as in the file (the last '#' line of a fix ave/time file, the\n"
               "'Step ...' header of a log's thermo block, the header row of a CSV) or numbered\n"
               "from 1.")
    an = sub.add_parser("analyze", help="figures of LAMMPS output").add_subparsers(
        dest="what", required=True, metavar="WHAT")
    r = an.add_parser("ridging", formatter_class=fmt, help="peak and post-failure stress",
                      description=(
        "Figures of a stress (or force) record y(x) from fix ave/time files or log.lammps:\n"
        "  peak        the largest y;   x_peak  the x where it is first reached\n"
        "  level       post-failure level: the median of y from the first sample after the\n"
        "              peak where y < FRACTION * peak (or, with --offset DX, from the first\n"
        "              sample with x >= x_peak + DX) to the end of the record\n"
        "  x_level     the x where that part starts\n"
        "  drop_ratio  peak / level\n"
        "level, x_level and drop_ratio are nan when the record never drops that far.\n" +
        columns + "\n\n"
        "example: seaice analyze ridging stress.txt --x v_strain --y v_stress --json"))
    r.add_argument("file", nargs="+", metavar="FILE", help="fix ave/time output or log.lammps")
    r.add_argument("--x", help="column of x, e.g. strain or time (default: the first)")
    r.add_argument("--y", help="column of the stress or force (default: the second)")
    r.add_argument("--fraction", type=float, default=0.5,
                   help="post-failure part starts where y < FRACTION * peak (0.5)")
    r.add_argument("--offset", type=float, metavar="DX",
                   help="post-failure part starts at x_peak + DX instead")
    r.add_argument("--run", default=-1, help="thermo block of a log: 0, 1, ..., -1 the last "
                                              "(default), or 'all' joined")
    r.add_argument("--json", action="store_true", help="print JSON instead of key = value lines")
    r.set_defaults(func=_cmd_analyze_ridging)

    ft = sub.add_parser("fit", help="fit results tables").add_subparsers(
        dest="what", required=True, metavar="WHAT")
    pw = ft.add_parser("powerlaw", formatter_class=fmt, help="fit y = a x^b",
                       description=(
        "Least-squares fit of log y = log a + b log x to two columns of a table (a sweep's\n"
        "results.csv, or any file 'analyze' reads); rows with a missing value are skipped.\n"
        "Prints a, b, the confidence interval of b (Student t with n-2 degrees of freedom)\n"
        "and r^2 of the log-log fit.  " + columns +
        "\n\nexample: seaice fit powerlaw results.csv --x hmin --y peak"))
    pw.add_argument("csv", metavar="CSV", help="table with a header row")
    pw.add_argument("--x", required=True, help="column of x (> 0)")
    pw.add_argument("--y", required=True, help="column of y (> 0)")
    pw.add_argument("--confidence", type=float, default=0.95, help="of the interval (0.95)")
    pw.add_argument("--json", action="store_true", help="print JSON")
    pw.set_defaults(func=_cmd_fit_powerlaw)
    pl = sub.add_parser("plot", help="plot stress records and fits (PNG, PDF, SVG)"
                        ).add_subparsers(dest="what", required=True, metavar="WHAT")
    ps = pl.add_parser("stress", formatter_class=fmt, help="y against x from LAMMPS output",
                       description=(
        "Plot a stress (or force) record against strain, shortening or time from one or more\n"
        "fix ave/time files or log.lammps files, one curve per file.  " + columns + "\n\n"
        "example: seaice plot stress a/stress.txt b/stress.txt --x v_strain --y v_stress \\\n"
        "             --label 'h = 0.5 m' --label 'h = 1 m' --xlabel 'strain (-)' \\\n"
        "             --ylabel 'stress (Pa)' --logy -o stress.png"))
    ps.add_argument("file", nargs="+", metavar="FILE", help="fix ave/time output or log.lammps")
    ps.add_argument("-o", "--output", required=True, help="image to write (.png, .pdf, .svg)")
    ps.add_argument("--x", help="column on the x axis (default: the first)")
    ps.add_argument("--y", help="column on the y axis (default: the second)")
    ps.add_argument("--label", action="append", help="legend entry of each FILE, in order")
    ps.add_argument("--xlabel", help="x axis label with its unit (default: the column name)")
    ps.add_argument("--ylabel", help="y axis label with its unit (default: the column name)")
    ps.add_argument("--logy", action="store_true", help="logarithmic y axis")
    ps.add_argument("--run", default=-1, help="thermo block of a log (as for analyze)")
    ps.add_argument("--title", help="title above the plot")
    ps.set_defaults(func=_cmd_plot_stress)
    pf = pl.add_parser("fit", formatter_class=fmt, help="points and fitted power law, log-log",
                       description=(
        "Plot two columns of a table (a sweep's results.csv) on log-log axes with the power\n"
        "law y = a x^b fitted to them (as 'seaice fit powerlaw'); the legend gives b and its\n"
        "confidence interval.\n\n"
        "example: seaice plot fit results.csv --x hmin --y peak --xlabel 'h_min (m)' \\\n"
        "             --ylabel 'peak stress (Pa)' -o peak.png"))
    pf.add_argument("csv", metavar="CSV", help="table with a header row")
    pf.add_argument("-o", "--output", required=True, help="image to write")
    pf.add_argument("--x", required=True, help="column of x (> 0)")
    pf.add_argument("--y", required=True, help="column of y (> 0)")
    pf.add_argument("--xlabel", help="x axis label with its unit (default: the column name)")
    pf.add_argument("--ylabel", help="y axis label with its unit (default: the column name)")
    pf.add_argument("--confidence", type=float, default=0.95, help="of the interval (0.95)")
    pf.add_argument("--title", help="title above the plot")
    pf.set_defaults(func=_cmd_plot_fit)
    pr = pl.add_parser("runtime", formatter_class=fmt, help="error against CPU time of sweeps",
                       description=(
        "Plot an error column against the CPU time (cpu_s) of one or more sweeps' tables on\n"
        "log-log axes, each point annotated with its value of a column (--label, one per\n"
        "table, e.g. dt); cases that failed are listed in the legend.\n\n"
        "example: seaice plot runtime timestep.csv --y draft_error --label dt \\\n"
        "             --ylabel 'relative draft error' -o error_runtime.png"))
    pr.add_argument("csv", nargs="+", metavar="CSV", help="a sweep's table (results.csv)")
    pr.add_argument("-o", "--output", required=True, help="image to write")
    pr.add_argument("--y", required=True, help="column of the error (> 0)")
    pr.add_argument("--label", action="append", required=True,
                    help="column annotating the points of each CSV, in order")
    pr.add_argument("--name", action="append", help="legend entry of each CSV, in order")
    pr.add_argument("--ylabel", help="y axis label with its unit (default: the column name)")
    pr.add_argument("--title", help="title above the plot")
    pr.set_defaults(func=_cmd_plot_runtime)
    return p


_NUMBER_LISTS = ("--floe", "--box", "--ylim", "--xlim", "--clim", "--grid", "--start",
                 "--velocity")


def main(argv=None):
    """Run the command line `argv` (default sys.argv[1:]); returns the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    # lists of numbers may start with a minus sign: '--floe -20,10,1' means '--floe=-20,10,1'
    for i in range(len(argv) - 2, -1, -1):
        if argv[i] in _NUMBER_LISTS and argv[i + 1].startswith("-"):
            argv[i:i + 2] = [argv[i] + "=" + argv[i + 1]]
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, KeyError, OSError, argparse.ArgumentTypeError) as e:
        print(f"seaice {args.command}: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
