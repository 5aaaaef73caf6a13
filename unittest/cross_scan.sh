#!/bin/sh
# The scan of floe_coulomb's neighbor pairs (src/SEAICE/seaice_scan.h) on an AArch64 core:
# unittest/test_floe_coulomb_scan.cpp cross-compiled for AArch64 (NEON) with the options of
# pair_floe_coulomb.cpp, checked to hold the scan's NEON instructions, and run under QEMU's
# user-mode emulator against the loop for one pair.  Exits 77 (ctest: skipped) where the
# cross compiler or QEMU is missing (tools/setup.sh --debs installs them).
#
#   cross_scan.sh SOURCE_DIR WORK_DIR COMPILE_OPTION...
set -eu
src=$1
work=$2
shift 2
for tool in aarch64-linux-gnu-g++ aarch64-linux-gnu-objdump qemu-aarch64; do
  if ! command -v "$tool" > /dev/null 2>&1; then
    echo "$tool not found: skipped (tools/setup.sh --debs installs g++-aarch64-linux-gnu and qemu-user)"
    exit 77
  fi
done
sysroot=/usr/aarch64-linux-gnu
[ -d "$sysroot" ] || { echo "no $sysroot: skipped"; exit 77; }
mkdir -p "$work"
exe=$work/test_floe_coulomb_scan_aarch64
aarch64-linux-gnu-g++ -O3 -std=c++17 -Wall -Wextra -Werror "$@" -I"$src/src/SEAICE" \
  "$src/unittest/test_floe_coulomb_scan.cpp" -o "$exe"
# the scan in NEON: its distance tests 2 doubles per instruction (fcmge; fcmgt for a NaN test
# written the other way), its masks' bits by addv
aarch64-linux-gnu-objdump -d --no-show-raw-insn "$exe" > "$exe.s"
for insn in 'fcm(ge|gt)[[:space:]]+v[0-9]+\.2d' 'addv[[:space:]]+s[0-9]+, v[0-9]+\.4s'; do
  if ! grep -Eq "$insn" "$exe.s"; then
    echo "FAILED: no instruction matching '$insn' in $exe: the scan is not in NEON vectors"
    exit 1
  fi
done
echo "NEON: $(grep -Ec 'fcm(ge|gt)[[:space:]]+v[0-9]+\.2d' "$exe.s") fcmge or fcmgt .2d, $(grep -Ec 'addv[[:space:]]' "$exe.s") addv"
qemu-aarch64 -L "$sysroot" "$exe"
