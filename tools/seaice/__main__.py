"""The `seaice` command: build floes, sweep parameters, analyse and plot LAMMPS output."""

import argparse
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
    floes = [_numbers(f, 3, "--floe X0,LENGTH,H") for f in a.floe]
    scene = build.side_floes(floes, diameter=a.diameter, rows=a.rows, rho_ice=a.rho_ice,
                             rho_water=a.rho_water, poly=a.poly, seed=a.seed,
                             box=_numbers(a.box, 4, "--box") if a.box else None,
                             ylim=_numbers(a.ylim, 2, "--ylim"), single_type=a.single_type)
    include = a.include or a.output + ".in"
    scene.write_data(a.output)
    scene.write_include(include, os.path.basename(a.output))
    print(scene.report())
    print(f"wrote {a.output} and {include}")
    return 0


def _parser():
    fmt = argparse.RawDescriptionHelpFormatter
    p = argparse.ArgumentParser(prog="seaice", formatter_class=fmt, description=(
        "SEAICE tools: build side-view floe scenes for LAMMPS, run parameter sweeps,\n"
        "analyse stress records and plot them.  'seaice COMMAND --help' for each."))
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
        "example: seaice build floes --floe -20,19.5,1.0 --floe 0.5,19.5,0.5 \\\n"
        "             --diameter 0.25 -o two_floes.data"))
    f.add_argument("--floe", action="append", required=True, metavar="X0,LENGTH,H",
                   help="a floe: x of its left end, its length and thickness (m); repeat")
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
    f.add_argument("-o", "--output", required=True, help="data file to write")
    f.add_argument("--include", help="include file to write (default OUTPUT.in)")
    f.set_defaults(run=_cmd_build_floes)
    return p


_NUMBER_LISTS = ("--floe", "--box", "--ylim")


def main(argv=None):
    """Run the command line `argv` (default sys.argv[1:]); returns the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    # lists of numbers may start with a minus sign: '--floe -20,10,1' means '--floe=-20,10,1'
    for i in range(len(argv) - 2, -1, -1):
        if argv[i] in _NUMBER_LISTS and argv[i + 1].startswith("-"):
            argv[i:i + 2] = [argv[i] + "=" + argv[i + 1]]
    args = _parser().parse_args(argv)
    try:
        return args.run(args)
    except (ValueError, KeyError, OSError, argparse.ArgumentTypeError) as e:
        print(f"seaice {args.command}: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
