#!/usr/bin/env bash
# Sets everything up (Debian packages, LAMMPS headers, the package built against Debian's
# LAMMPS) and runs the package's main example, examples/float, with its plot.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash tools/setup.sh --debs --headers
cmake -S . -B build -DSEAICE_LAMMPS=debian > /dev/null
cmake --build build -j"$(nproc 2> /dev/null || echo 2)"
mkdir -p build/run/float
cd build/run/float
"$root/build/lmp_seaice" -in "$root/examples/float/in.float" -log log.float
/usr/bin/python3 "$root/examples/float/plot.py"
echo "SEAICE quick start: see $(pwd)/draft.png"
