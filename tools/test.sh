#!/usr/bin/env bash
# The whole SEAICE test suite, against both LAMMPS targets:
#   1. Debian's LAMMPS 29Sep2021 (styles registered by the launcher), in build/
#   2. LAMMPS 4Feb2025 built from Debian trixie's source (styles from seaiceplugin.so), in
#      build-current/.  When that source cannot be fetched, this target alone is SKIPPED
#      (said loudly); every other failure fails the suite.
# Checks the C++ sources' format (clang-format) first.  Installs what it needs first
# (tools/setup.sh).  Exit code 0 only when all that ran passed.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=$(nproc 2> /dev/null || echo 2)

bash tools/setup.sh --debs --headers || { echo "SEAICE test: set-up failed" >&2; exit 1; }

run_target() { # target builddir
  local target=$1 dir=$2
  echo "=== SEAICE: LAMMPS target '$target' ($dir) ==="
  mkdir -p "$dir"
  cmake -S . -B "$dir" -DSEAICE_LAMMPS="$target" -DSEAICE_WERROR=ON > "$dir/configure.log" 2>&1 \
    || { cat "$dir/configure.log"; return 1; }
  cmake --build "$dir" -j"$jobs" || return 1
  (cd "$dir" && ctest --output-on-failure -j"$jobs")
}

status=0

# the C++ sources in the repository's clang-format style (.clang-format, LAMMPS's)
format_check() {
  local files bad
  files=$(find src unittest bench -name '*.cpp' -o -name '*.h' | sort)
  bad=$(for f in $files; do clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || echo "$f"; done)
  if [ -n "$bad" ]; then
    echo "SEAICE test: not in the clang-format style (run clang-format -i on them):" $bad >&2
    return 1
  fi
  echo "=== SEAICE: clang-format: $(echo "$files" | wc -w) files in style ==="
}
format_check || status=1

run_target debian build || status=1

# the manual as HTML (doc/*.rst), warnings as errors: open build/doc/html/index.html
echo "=== SEAICE: the manual (Sphinx, build/doc/html) ==="
sphinx-build -W --keep-going -q -b html doc build/doc/html || { echo "SEAICE test: the manual has warnings or errors" >&2; status=1; }

bash tools/setup.sh --lammps-current
rc=$?
if [ $rc -eq 2 ]; then
  echo "!!! SKIPPED: LAMMPS target 'current' (4Feb2025): its Debian source package could not be fetched (see the set-up messages above)" >&2
elif [ $rc -ne 0 ]; then
  echo "SEAICE test: building LAMMPS 4Feb2025 failed" >&2
  status=1
else
  run_target current build-current || status=1
fi

[ $status -eq 0 ] && echo "=== SEAICE: all tests passed ===" || echo "=== SEAICE: FAILURES ===" >&2
exit $status
