#!/usr/bin/env bash
# SEAICE set-up: installs the Debian packages the project needs, fetches the full LAMMPS headers
# of the installed Debian LAMMPS, and (optionally) builds a current LAMMPS (4Feb2025) with PLUGIN.
# Idempotent: every step is skipped when its result is already there.
#
#   tools/setup.sh [--debs] [--headers] [--lammps-current] [--all]   (default: --all)
#
# Everything downloaded or built goes under SEAICE_CACHE (default: $HOME/.cache/seaice), outside
# the source tree, so that it is done once per machine.
set -euo pipefail

CACHE=${SEAICE_CACHE:-$HOME/.cache/seaice}
CURRENT_VERSION=20250204+dfsg.1-2
CURRENT_SUITE=trixie
DEBS=(build-essential cmake lammps liblammps-dev libopenmpi-dev openmpi-bin libeigen3-dev
      libfftw3-dev libgtest-dev googletest python3-numpy python3-matplotlib dpkg-dev xz-utils
      ca-certificates
      libnetcdf-dev netcdf-bin       # gridded forcing (optional in the build, tested in CI)
      munge slurmctld slurmd         # the single-node Slurm that the sweep_slurm test starts
      python3-sphinx                 # the manual as HTML (doc/, tools/test.sh)
      ffmpeg                         # seaice movie
      python3-venv python3-pip python3-wheel   # pip install ./tools in a venv (tested)
      clang-format                   # the C++ sources' style (tools/test.sh)
      qemu-user                      # the kernels on an emulated core without AVX-512 or on AArch64 (ctest)
      g++-aarch64-linux-gnu          # floe_coulomb's scan cross-compiled for AArch64 (ctest, under qemu-aarch64)
      g++-11 clang                   # floe_coulomb's scan built by GCC 11 and Clang too (ctest)
      )

log() { printf '[seaice-setup] %s\n' "$*" >&2; }
die() { printf '[seaice-setup] ERROR: %s\n' "$*" >&2; exit 1; }

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@";
  elif command -v sudo > /dev/null 2>&1; then sudo "$@";
  else die "need root (or sudo) to run: $*"; fi
}

install_debs() {
  local missing=()
  for p in "${DEBS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then log "Debian packages: all present"; return; fi
  command -v apt-get > /dev/null || die "apt-get not found: install by hand: ${missing[*]}"
  log "installing: ${missing[*]}"
  as_root apt-get update -qq || die "apt-get update failed (no network or no root?); install by hand: ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" \
    || die "apt-get install failed; install by hand: ${missing[*]}"
}

# A private apt state (lists, cache, sources) so that the system's lists stay untouched.
private_apt() { # suite dir
  local suite=$1 dir=$2
  mkdir -p "$dir/lists/partial" "$dir/cache/archives/partial"
  echo "deb-src http://deb.debian.org/debian $suite main" > "$dir/sources.list"
  APT_OPTS=(-o "Dir::Etc::SourceList=$dir/sources.list" -o "Dir::Etc::SourceParts=/dev/null"
            -o "Dir::State::Lists=$dir/lists" -o "Dir::Cache=$dir/cache"
            -o "Debug::NoLocking=1")
  apt-get "${APT_OPTS[@]}" update -qq || return 1
}

# Downloads (and unpacks) the Debian source package $1=version of suite $2 into $3.
fetch_source() {
  local version=$1 suite=$2 dest=$3
  mkdir -p "$dest"
  private_apt "$suite" "$dest/apt" || return 1
  (cd "$dest" && apt-get "${APT_OPTS[@]}" source --download-only "lammps=$version" > apt-source.log 2>&1) || true
  local up=${version%-*}; up=${up#*:}
  local orig; orig=$(ls "$dest"/lammps_"${up}".orig.tar.* 2> /dev/null | head -n1 || true)
  # Known quirk: the .dsc may answer 404 while both tarballs arrive (apt checked their sums).
  [ -n "$orig" ] || { cat "$dest/apt-source.log" >&2; return 1; }
  if [ ! -d "$dest/src" ]; then
    mkdir -p "$dest/src.tmp"
    tar -xf "$orig" -C "$dest/src.tmp" --strip-components=1
    mv "$dest/src.tmp" "$dest/src"
  fi
}

installed_lammps_version() { dpkg-query -W -f='${Version}' liblammps-dev 2> /dev/null; }

fetch_headers() {
  local v; v=$(installed_lammps_version) || true
  [ -n "$v" ] || die "liblammps-dev is not installed (run tools/setup.sh --debs)"
  local dest="$CACHE/lammps-debian-$v"
  v=${v%+b*} # binNMU suffix is not part of the source version
  if [ -f "$dest/src/src/neigh_request.h" ]; then log "LAMMPS headers: $dest/src/src"; return; fi
  log "fetching the Debian source of lammps $v for its full headers"
  fetch_source "$v" bookworm "$dest" || die "could not fetch the source of lammps $v"
  log "LAMMPS headers: $dest/src/src"
}

build_current() {
  local dest="$CACHE/lammps-$CURRENT_VERSION"
  local prefix="$dest/install"
  if [ -x "$prefix/bin/lmp" ] && [ -f "$prefix/.complete" ]; then log "current LAMMPS: $prefix"; return; fi
  if [ ! -d "$dest/src" ]; then
    log "fetching the Debian ($CURRENT_SUITE) source of lammps $CURRENT_VERSION"
    fetch_source "$CURRENT_VERSION" "$CURRENT_SUITE" "$dest" || { log "fetch failed"; return 2; }
  fi
  log "building LAMMPS $CURRENT_VERSION (PLUGIN MOLECULE GRANULAR BPM MC EXTRA-FIX); takes minutes"
  cmake -S "$dest/src/cmake" -B "$dest/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_RPATH="$prefix/lib" -DBUILD_MPI=yes -DBUILD_OMP=no -DBUILD_SHARED_LIBS=yes \
    -DLAMMPS_EXCEPTIONS=yes -DPKG_PLUGIN=yes -DPKG_MOLECULE=yes -DPKG_GRANULAR=yes -DPKG_BPM=yes \
    -DPKG_MC=yes -DPKG_EXTRA-FIX=yes -DWITH_JPEG=no -DWITH_PNG=no -DWITH_FFMPEG=no \
    -DWITH_GZIP=no -DDOWNLOAD_POTENTIALS=no -DBUILD_TOOLS=no > "$dest/cmake.log" 2>&1 \
    || { tail -30 "$dest/cmake.log" >&2; die "cmake of LAMMPS $CURRENT_VERSION failed"; }
  cmake --build "$dest/build" -j"$(nproc)" > "$dest/build.log" 2>&1 \
    || { tail -30 "$dest/build.log" >&2; die "build of LAMMPS $CURRENT_VERSION failed"; }
  cmake --install "$dest/build" > "$dest/install.log" 2>&1 || die "install of LAMMPS failed"
  touch "$prefix/.complete"
  log "current LAMMPS: $prefix"
}

what=("$@"); [ ${#what[@]} -gt 0 ] || what=(--all)
for w in "${what[@]}"; do
  case "$w" in
    --debs) install_debs ;;
    --headers) fetch_headers ;;
    --lammps-current) build_current ;;
    --all) install_debs; fetch_headers; build_current || log "current LAMMPS: SKIPPED (source not fetched)";;
    --print-cache) echo "$CACHE" ;;
    *) die "unknown option '$w' (use --debs, --headers, --lammps-current, --all)";;
  esac
done
