# Finds the LAMMPS the package builds against and the full headers of that very version.
#
#   SEAICE_LAMMPS=debian   (default) Debian's LAMMPS 29Sep2021 (lammps, liblammps-dev), with the
#                          headers of its Debian source package (tools/setup.sh --headers)
#   SEAICE_LAMMPS=current  LAMMPS 4Feb2025 built by tools/setup.sh --lammps-current
#
# Sets SEAICE_LAMMPS_HEADERS (include dirs), SEAICE_LAMMPS_BIN (its lmp) and the imported
# target LAMMPS::lammps (with its compile definitions, e.g. LAMMPS_SMALLBIG, for a matching ABI).

set(SEAICE_LAMMPS "debian" CACHE STRING "LAMMPS to build against: debian or current")
set_property(CACHE SEAICE_LAMMPS PROPERTY STRINGS debian current)
if(DEFINED ENV{SEAICE_CACHE})
  set(_cache "$ENV{SEAICE_CACHE}")
else()
  set(_cache "$ENV{HOME}/.cache/seaice")
endif()
set(_setup "${CMAKE_CURRENT_SOURCE_DIR}/tools/setup.sh")

function(_seaice_setup what)
  execute_process(COMMAND bash "${_setup}" ${what} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "SEAICE: '${_setup} ${what}' failed (see its messages above)")
  endif()
endfunction()

if(SEAICE_LAMMPS STREQUAL "debian")
  find_package(LAMMPS QUIET)
  if(NOT LAMMPS_FOUND)
    _seaice_setup(--debs)
    find_package(LAMMPS REQUIRED)
  endif()
  execute_process(COMMAND dpkg-query -W -f=\${Version} liblammps-dev
                  OUTPUT_VARIABLE _ver RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "SEAICE: liblammps-dev is not installed: run tools/setup.sh --debs")
  endif()
  set(_src "${_cache}/lammps-debian-${_ver}/src/src")
  if(NOT EXISTS "${_src}/neigh_request.h")
    _seaice_setup(--headers)
  endif()
  set(SEAICE_LAMMPS_HEADERS "${_src}")
  find_program(SEAICE_LAMMPS_BIN lmp REQUIRED)
elseif(SEAICE_LAMMPS STREQUAL "current")
  set(_root "${_cache}/lammps-20250204+dfsg.1-2")
  if(NOT EXISTS "${_root}/install/.complete")
    _seaice_setup(--lammps-current)
  endif()
  find_package(LAMMPS REQUIRED CONFIG PATHS "${_root}/install" NO_DEFAULT_PATH)
  set(SEAICE_LAMMPS_HEADERS "${_root}/src/src" "${_root}/build/styles")
  set(SEAICE_LAMMPS_BIN "${_root}/install/bin/lmp")
  # so that its lmp finds its own liblammps.so, not Debian's
  set(SEAICE_LAMMPS_ENV "LD_LIBRARY_PATH=${_root}/install/lib")
  # its Python module, used in place from its source tree (no build step: pure Python that
  # loads liblammps.so through LD_LIBRARY_PATH)
  set(SEAICE_LAMMPS_PYTHON "${_root}/src/python")
else()
  message(FATAL_ERROR "SEAICE_LAMMPS must be 'debian' or 'current', not '${SEAICE_LAMMPS}'")
endif()
message(STATUS "SEAICE: building against LAMMPS '${SEAICE_LAMMPS}', headers ${SEAICE_LAMMPS_HEADERS}")
