"""Every example deck takes every one of its documented parameters (its index variables) from
the command line: each deck is read to the end with all of them given at once (-skiprun: the
runs are set up, not stepped), numbers as other spellings of their defaults and words as the
other values their comments document, so that a deck that only works with its defaults fails
here (two_floe's `-var dt 1e-3` and `-var h_thick 0.8` stopped in an if command)."""

import concurrent.futures
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"

# set by the harness, as ctest's example runs set them
HARNESS = {"plugin", "so", "short", "seaice", "examples"}

# the value tried for each variable whose default is a word (or an expression), per deck: the
# other documented values, numbers where 'auto' stands for one; '@field ARGS' is a field file
# made beforehand by `seaice build field ARGS`, given by its absolute path.  A number given
# here replaces the default's other spelling
WORDS = {
    "two_floe/in.two_floe": {"h_thick": "0.8", "dt": "4e-5", "crit": "plastic", "edge": "pinned",
                             "refreeze": "yes", "images": "yes", "ends": "lattice", "part": "first",
                             "length_thick": "12.0", "balance": "yes",
                             "drag_where": "yes"},
    "two_floe/in.refreeze": {"refreeze": "no"},
    "two_floe/in.ridge": {"length": "30.0", "length_thick": "10.0", "edge": "guided",
                          "cd": "0.004"},
    "two_floe_3d/in.two_floe_3d": {"h_thick": "0.8", "lateral": "free", "crit": "plastic",
                                   "edge": "level", "gap": "0.002", "length_thick": "3.0",
                                   "images": "no", "ledger": "no"},
    "compression/in.compression": {"name": "test"},
    "compression/in.compression_noridge": {"name": "test"},
    "elastic_sheet/in.elastic_sheet": {"crit": "plastic"},
    "elastic_sheet_3d/in.elastic_sheet_3d": {"crit": "plastic"},
    "shear/in.shear": {"name": "test", "dist": "powerlaw", "wall": "plane", "redistribute": "yes",
                       "field": "@field --periodic x --walls none",
                       "wall_stress": "1e5"},  # 0 takes the compaction's stress: -skiprun has none
    "shear/in.shear_plane": {"wall": "rows"},
    "shear/in.shear_servo": {"wall": "rows"},
    "uniaxial/in.uniaxial": {"name": "test", "dist": "powerlaw", "wall": "plane",
                             "redistribute": "yes", "field": "@field --periodic y --walls none"},
    "uniaxial/in.uniaxial_plane": {"wall": "rows"},
    "uniaxial/in.uniaxial_redistribute": {"wall": "rows", "redistribute": "no"},
    "wind/in.wind": {"field": "random"},
    "wind/in.wind_random": {"field": "lattice"},
}

# values that need what a target's LAMMPS may lack (the 4Feb2025 build has neither RIGID nor PNG
# images): tried only where `lmp -h` lists that style or compile-time flag
NEEDS = {("two_floe/in.two_floe", "edge"): "rigid/nve",
         ("two_floe/in.two_floe", "images"): "-DLAMMPS_PNG"}

INDEX = re.compile(r"^variable\s+(\w+)\s+index\s+(\S+)", re.M)


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def respelled(text):
    """The same number written another way (1.285e6 -> 1285000.0, 5 -> 5.0 stays an int)."""
    if re.fullmatch(r"[+-]?\d+", text):
        return str(int(text))
    return repr(float(text)) if repr(float(text)) != text else "%.10e" % float(text)


def lammps_styles():
    """The words of `lmp -h`: the styles and compile-time flags this LAMMPS has."""
    run = subprocess.run([os.environ["SEAICE_LMP"], "-h"], capture_output=True, text=True)
    return set(run.stdout.split())


def deck_values(deck, styles):
    rel = "%s/%s" % (deck.parent.name, deck.name)
    words = WORDS.get(rel, {})
    values = {}
    for name, default in INDEX.findall(deck.read_text()):
        need = NEEDS.get((rel, name))
        if name in HARNESS or name in values or (need and need not in styles):
            continue
        if name in words:
            values[name] = words[name]
        elif is_number(default):
            values[name] = respelled(default)
        else:
            raise AssertionError("examples/%s: no value to try for its documented variable %s "
                                 "(default %s): add one to WORDS" % (rel, name, default))
    return values


def read_deck(deck, values):
    """Reads DECK to its end (-skiprun) in a copy of its folder with VALUES given; returns the
    exit code and the output."""
    scene = deck.parent.name
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp, scene)
        shutil.copytree(deck.parent, work, ignore=shutil.ignore_patterns("*.png", "*.csv"))
        cmd = [os.environ["SEAICE_LMP"], "-skiprun", "-in", deck.name, "-log", "log.lammps",
               "-var", "short", "1", "-var", "seaice", str(ROOT / "tools/bin/seaice"),
               "-var", "examples", str(EXAMPLES)]
        if os.environ.get("SEAICE_PLUGIN"):
            cmd += ["-var", "plugin", "yes", "-var", "so", os.environ["SEAICE_PLUGIN"]]
        for name, value in values.items():
            if value.startswith("@field"):
                value = str(work.parent / "given.field.data")
                subprocess.run([sys.executable, str(ROOT / "tools/bin/seaice"), "build",
                                "field", "--number", "60", "--seed", "1",
                                *values[name].split()[1:], "-o", value], check=True,
                               capture_output=True)
            cmd += ["-var", name, value]
        run = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=600)
    return run.returncode, run.stdout + run.stderr


@unittest.skipUnless(os.environ.get("SEAICE_LMP"), "SEAICE_LMP (an lmp_seaice) not set")
class TestExampleDecks(unittest.TestCase):
    def test_every_documented_variable(self):
        decks = sorted(EXAMPLES.glob("*/in.*"))
        styles = lammps_styles()
        self.assertGreater(len(decks), 10)
        values = [deck_values(deck, styles) for deck in decks]
        # two decks at a time (the machine's 2 cores): each is mostly its set-up
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            runs = list(pool.map(read_deck, decks, values))
        for deck, (code, out) in zip(decks, runs):
            with self.subTest(deck=str(deck.relative_to(ROOT))):
                errors = [l for l in out.splitlines() if "ERROR" in l]
                self.assertEqual(code, 0, "\n".join(errors[:3]) or out[-2000:])
                self.assertEqual(errors, [])


if __name__ == "__main__":
    unittest.main()
