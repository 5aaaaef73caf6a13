#!/bin/sh
# The scan of floe_coulomb's neighbor pairs (src/SEAICE/seaice_scan.h) built by the other
# compilers users have: GCC 11 (before GCC 12's __builtin_shufflevector, the header's other
# branch) and Clang, with the options of pair_floe_coulomb.cpp, each run against the loop for
# one pair (unittest/test_floe_coulomb_scan.cpp).  Exits 77 (ctest: skipped) where neither is
# installed (tools/setup.sh --debs installs g++-11 and clang).
#
#   compilers_scan.sh SOURCE_DIR WORK_DIR COMPILE_OPTION...
set -eu
src=$1
work=$2
shift 2
mkdir -p "$work"
ran=0
for cxx in g++-11 clang++; do
  command -v "$cxx" > /dev/null 2>&1 || { echo "$cxx not found: not tried"; continue; }
  exe=$work/test_floe_coulomb_scan_$cxx
  "$cxx" -O3 -std=c++17 -Wall -Wextra -Werror "$@" -I"$src/src/SEAICE" \
    "$src/unittest/test_floe_coulomb_scan.cpp" -o "$exe"
  printf '%s: ' "$cxx"
  "$exe"
  ran=$((ran + 1))
done
[ "$ran" -gt 0 ] || { echo "no g++-11 or clang++: skipped"; exit 77; }
