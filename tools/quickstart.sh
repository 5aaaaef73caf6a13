#!/usr/bin/env bash
# Sets everything up (Debian packages, LAMMPS headers, the package built against Debian's
# LAMMPS) and runs the package's main example, examples/two_floe (two floes that buckle, break
# and ridge), in its short variant (under a minute), with its plots.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash tools/setup.sh --debs --headers
cmake -S . -B build -DSEAICE_LAMMPS=debian > /dev/null
cmake --build build -j"$(nproc 2> /dev/null || echo 2)"
mkdir -p build/run/two_floe
cd build/run/two_floe
"$root/build/lmp_seaice" -in "$root/examples/two_floe/in.two_floe" -var short 1 \
  -var seaice "$root/tools/bin/seaice" -log log.lammps -screen none
/usr/bin/python3 "$root/examples/two_floe/plot.py"
echo "SEAICE quick start: see $(pwd)/two_floe.png and two_floe_snapshots.png"
