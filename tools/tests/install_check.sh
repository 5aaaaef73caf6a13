#!/usr/bin/env bash
# `pip install ./tools` in a venv gives the `seaice` command and package, and an example's
# plot.py copied out of the source tree runs with it (ctest python_install):
#   install_check.sh RUN_DIR     RUN_DIR: a finished run of examples/wind (its CI variant)
# Offline (CI has no Python package index): a venv with Debian's numpy, matplotlib and
# setuptools (--system-site-packages), built without isolation from a copy of tools/.
set -euo pipefail
tools=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
run=$1
work=$(mktemp -d /tmp/seaice-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$tools/seaice" "$tools/pyproject.toml" "$tools/README.md" "$work/"
mkdir "$work/elsewhere"
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install -q --no-build-isolation --no-index "$work"
rm -rf "$work/seaice"    # only the installed copy is left
"$work/venv/bin/seaice" --help | grep -q "sweep"
"$work/venv/bin/python" -c "import seaice.sweep, seaice.analysis; print('import seaice:', seaice.__file__)"
cp "$tools/../examples/wind/plot.py" "$work/elsewhere/plot.py"
cd "$run"
"$work/venv/bin/python" "$work/elsewhere/plot.py" --check
echo "python_install: seaice installed in a venv; examples/wind/plot.py ran from $work/elsewhere"
