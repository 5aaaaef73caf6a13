"""Readers of LAMMPS output (fix ave/time files, thermo blocks of log files) and CSV tables.

Each reader returns a dict {column name: numpy array}, in file order (dicts keep it).
"""

import csv
import os

import numpy as np


def read_avetime(path):
    """A `fix ave/time` file (scalar mode): '#' comment lines, the last of which names the
    columns ('# TimeStep v_strain v_stress'), then one row of numbers per output step."""
    names, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                names = line[1:].split()
            elif line.strip():
                rows.append(line.split())
    if not names:
        raise ValueError(f"{path}: no '#' header line naming the columns")
    if any(len(r) != len(names) for r in rows):
        raise ValueError(f"{path}: rows do not have the {len(names)} columns {names} "
                         "(a fix ave/time in vector mode is not supported)")
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return {n: data[:, k] for k, n in enumerate(names)}


def read_log(path, run=-1):
    """Thermo output of a log.lammps: the block under a header line starting with 'Step'
    up to 'Loop time'.  `run` picks the block (0-based, -1 the last) or 'all' joins every
    block (which must have the same columns), dropping a step repeated at a block's start."""
    blocks, names, rows = [], None, None
    with open(path) as f:
        for line in f:
            words = line.split()
            if words and words[0] == "Step":
                names, rows = words, []
            elif names is not None and line.startswith("Loop time"):
                blocks.append((names, rows))
                names = None
            elif names is not None and len(words) == len(names):
                try:
                    rows.append([float(w) for w in words])
                except ValueError:  # a warning line with as many words
                    pass
    if names is not None:  # an unfinished run (interrupted or still running)
        blocks.append((names, rows))
    if not blocks:
        raise ValueError(f"{path}: no thermo block (a line starting with 'Step')")
    if run == "all":
        names = blocks[0][0]
        if any(b[0] != names for b in blocks):
            raise ValueError(f"{path}: thermo blocks have different columns; pick one run")
        rows = []
        for _, r in blocks:
            rows += r[1:] if rows and r and r[0][0] == rows[-1][0] else r
    else:
        try:
            names, rows = blocks[int(run)]
        except (IndexError, ValueError):
            raise ValueError(f"{path}: run '{run}' asked: give 0 .. {len(blocks) - 1}, -1 (the "
                             "last) or 'all'") from None
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return {n: data[:, k] for k, n in enumerate(names)}


def read_table(path, run=-1):
    """A log.lammps (recognised by a thermo header line or its 'LAMMPS (' banner) through
    read_log, a .csv through read_csv, anything else through read_avetime."""
    if str(path).endswith(".csv"):
        return read_csv(path)
    with open(path) as f:
        head = f.read(4096)
    if head.startswith("LAMMPS (") or any(l.split()[:1] == ["Step"] for l in head.splitlines()):
        return read_log(path, run)
    return read_avetime(path)


def read_csv(path):
    """A CSV table with a header row: numeric columns as float arrays (empty cells nan),
    other columns as arrays of strings."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    out = {}
    for name in rows[0]:
        values = [r[name] for r in rows]
        try:
            out[name] = np.array([float(v) if v != "" else np.nan for v in values])
        except ValueError:
            out[name] = np.array(values)
    return out


def column(table, name, path="the table"):
    """table[name], where name may also be a 1-based column number; an unknown name is an
    error that lists the columns there are."""
    if name not in table and str(name).isdigit() and 1 <= int(name) <= len(table):
        name = list(table)[int(name) - 1]
    if name not in table:
        raise ValueError(f"no column '{name}' in {path}; columns: {', '.join(table)}")
    return table[name]


def xy(table, x=None, y=None, path="the table"):
    """Columns x and y of a table (names or 1-based numbers; default the first and the
    second column).  Returns (x name, x values, y name, y values)."""
    names = list(table)
    x = x or names[0]
    y = y or names[min(1, len(names) - 1)]
    return x, column(table, x, path), y, column(table, y, path)


def read_local(path):
    """The last frame of a `dump local` text file as a 2d array (one row per entry)."""
    with open(path) as f:
        lines = f.read().splitlines()
    heads = [k for k, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")]
    if not heads:
        raise ValueError(f"{path}: no 'ITEM: ENTRIES' frame")
    ncol = len(lines[heads[-1]].split()) - 2
    rows = [line.split() for line in lines[heads[-1] + 1:] if line.strip()]
    return np.array(rows, dtype=float).reshape(-1, ncol)


def read_local_all(path):
    """Every entry of every frame of a `dump local` text file, as one 2d array (a fix's store
    of broken bonds: each bond once, in the frame of the window it broke in)."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: NUMBER OF ENTRIES"):
                n = int(next(f))
                head = next(f)
                while not head.startswith("ITEM: ENTRIES"):
                    head = next(f)
                ncol = len(head.split()) - 2
                rows += [next(f).split() for _ in range(n)]
    return np.array(rows, dtype=float).reshape(-1, ncol if rows else 0)


def write_rows(path, rows):
    """A CSV table of dicts (one row each; the columns: every key, in the order first seen)."""
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(path, "w", newline="") as out:
        w = csv.DictWriter(out, keys)
        w.writeheader()
        w.writerows(rows)


def read_params(path):
    """'name value' pairs (a deck's `print ... file params.txt`) as a dict of floats."""
    with open(path) as f:
        words = f.read().split()
    return {k: float(v) for k, v in zip(words[::2], words[1::2])}
