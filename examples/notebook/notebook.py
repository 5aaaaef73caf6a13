#!/usr/bin/env python3
# %% [markdown]
# # Floes drifting in the wind, driven from Python
#
# A notebook-style script (cells marked `# %%`, as Jupyter, VS Code and jupytext read them):
# LAMMPS 4Feb2025 through its own Python module (`lammps`), the SEAICE styles loaded into it
# as a plugin, the SEAICE tools (`seaice`) on the data that LAMMPS hands back as numpy
# arrays.  Five floes of 10 m to 400 m, 1 m thick, start at rest in a 15 m/s wind; each one
# speeds up until the ocean drag on it equals the wind drag, at the speed
#
#     v = u sqrt(k_a) / (sqrt(k_a) + sqrt(k_o)),   k = rho (c_form 2 pi r h_side + c_skin pi r^2)
#
# (fix buoyancy/drag plan's drag law, ocean on the draft 0.9 h, air on the freeboard 0.1 h):
# the larger the floe, the more its skin drags weigh against the form drags, and the faster
# it drifts (0.82% of the wind at r = 5 m, 1.00% at r = 200 m).
#
#     python3 notebook.py [--check] [--plugin PATH]      (writes drift.png)
#
# Needs: PYTHONPATH with LAMMPS 4Feb2025's python/ folder and LD_LIBRARY_PATH with its
# liblammps.so (examples/notebook/README.md says where tools/setup.sh puts them), and the
# plugin (build-current/seaiceplugin.so, or $SEAICE_PLUGIN, or --plugin).

# %% the tools and the paths
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))  # or: pip install ./tools
from seaice import analysis  # noqa: E402

argv = sys.argv[1:]
plugin = (argv[argv.index("--plugin") + 1] if "--plugin" in argv else
          os.environ.get("SEAICE_PLUGIN") or
          os.path.join(here, "..", "..", "build-current", "seaiceplugin.so"))
check = "--check" in argv

# %% LAMMPS 4Feb2025 through its Python module, with the SEAICE plugin
from lammps import lammps  # noqa: E402

lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
print("LAMMPS", lmp.version(), "from", lmp.lib._name)
lmp.command(f"plugin load {plugin}")

# %% the scene: five floes far apart (no contacts), the wind along +x
radii = np.array([5.0, 20.0, 50.0, 100.0, 200.0])    # m
h, rho_i, u = 1.0, 916.0, 15.0                          # m, kg/m^3, m/s
lmp.commands_string("""
units si
dimension 2
atom_style sphere
atom_modify map array
boundary f f p
region box block -1000 30000 -3000 3000 -0.5 0.5
create_box 1 box
fix th all property/atom d_thickness
""")
for i, r in enumerate(radii):
    lmp.command(f"create_atoms 1 single 0 {-2000 + 1000 * i} 0")
    lmp.command(f"set atom {i + 1} diameter {2 * r}")
    lmp.command(f"set atom {i + 1} mass {rho_i * math.pi * r * r * h}")
lmp.commands_string(f"""
set group all d_thickness {h}
fix nve all nve/sphere disc
fix drag all buoyancy/drag plan wind {u} 0
fix 2d all enforce2d
timestep 2.0
""")

# %% run in chunks, reading the velocities as numpy arrays between them
times, speeds = [], []
for chunk in range(60):
    lmp.command("run 50 pre no post no" if chunk else "run 50")
    v = lmp.numpy.extract_atom("v")          # a view on LAMMPS's own array (nlocal x 3)
    ids = lmp.numpy.extract_atom("id")
    times.append(lmp.get_thermo("time"))
    speeds.append(v[np.argsort(ids), 0].copy())
times, speeds = np.array(times), np.array(speeds)

# %% the drift speeds against the closed form (seaice.analysis.steady: the last quarter)
rho_w, rho_a = 1000.0, 1.2754
ko = rho_w * (0.85 * 2 * math.pi * radii * 0.9 * h + 5e-4 * math.pi * radii**2)
ka = rho_a * (0.4 * 2 * math.pi * radii * 0.1 * h + 2.5e-4 * math.pi * radii**2)
expect = u * np.sqrt(ka) / (np.sqrt(ka) + np.sqrt(ko))
errors = []
for k, r in enumerate(radii):
    s = analysis.steady(times, speeds[:, k])
    errors.append(abs(s["mean"] / expect[k] - 1))
    print(f"r = {r:5.0f} m: drift {s['mean']:.5f} m/s, closed form {expect[k]:.5f} m/s "
          f"({100 * s['mean'] / u:.2f}% of the wind), error {errors[-1]:.1e}")
lmp.close()

# %% the check, or the figure
if check:
    ok = max(errors) < 1e-4
    print(f"  {'ok  ' if ok else 'FAIL'} drift speeds within 1e-4 of the closed form")
    sys.exit(0 if ok else 1)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
for k, r in enumerate(radii):
    line, = ax.plot(times, speeds[:, k], label=f"r = {r:g} m")
    ax.axhline(expect[k], color=line.get_color(), ls=":", lw=1)
ax.set_xlabel("time (s)")
ax.set_ylabel("floe speed (m/s)")
ax.set_title(f"floes in a {u:g} m/s wind; dotted: the closed-form drift speed")
ax.legend()
fig.savefig("drift.png", dpi=110)
print("wrote drift.png")
