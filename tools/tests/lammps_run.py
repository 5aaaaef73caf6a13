"""Run a LAMMPS deck with the build target's LAMMPS (SEAICE_LMP, plus SEAICE_PLUGIN when the
styles come from the plugin), as ctest's python_tools sets them."""

import os
import pathlib
import subprocess


def run_deck(folder, text):
    """Write `text` to folder/in.read, run it there; returns (process, log text)."""
    pathlib.Path(folder, "in.read").write_text(text)
    cmd = [os.environ["SEAICE_LMP"], "-in", "in.read", "-log", "log.lammps"]
    if os.environ.get("SEAICE_PLUGIN"):
        cmd += ["-var", "plugin", "yes", "-var", "so", os.environ["SEAICE_PLUGIN"]]
    run = subprocess.run(cmd, cwd=folder, capture_output=True, text=True)
    log = pathlib.Path(folder, "log.lammps")
    return run, log.read_text() if log.exists() else ""
