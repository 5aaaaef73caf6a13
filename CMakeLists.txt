cmake_minimum_required(VERSION 3.16)
project(seaice VERSION 0.1 LANGUAGES CXX)

# SEAICE: a LAMMPS package for sea-ice floes and pressure ridges.
# Builds the package's styles, the launcher lmp_seaice, seaiceplugin.so (current LAMMPS only:
# Debian's 29Sep2021 has no PLUGIN package) and the tests, against one LAMMPS (SEAICE_LAMMPS).

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "SEAICE: build out of source, e.g. cmake -B build")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
include(cmake/SeaiceLammps.cmake)

# FFTW3 (double precision) for the spectrum of compute seaice/buckling
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
if(FFTW3_FOUND)
  set(SEAICE_FFTW3 PkgConfig::FFTW3)
else()
  find_path(FFTW3_INCLUDE_DIR fftw3.h)
  find_library(FFTW3_LIBRARY fftw3)
  if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIBRARY)
    message(FATAL_ERROR "SEAICE: FFTW3 (double precision: fftw3.h and libfftw3) not found; "
                        "compute seaice/buckling needs it: apt-get install libfftw3-dev "
                        "(tools/setup.sh --debs installs it)")
  endif()
  add_library(seaice_fftw3 INTERFACE)
  target_include_directories(seaice_fftw3 SYSTEM INTERFACE ${FFTW3_INCLUDE_DIR})
  target_link_libraries(seaice_fftw3 INTERFACE ${FFTW3_LIBRARY})
  set(SEAICE_FFTW3 seaice_fftw3)
endif()
message(STATUS "SEAICE: FFTW3 ${FFTW3_LIBRARY}${FFTW3_LINK_LIBRARIES}")

# NetCDF (optional) for currents and winds from gridded model output (fix buoyancy/drag
# current|wind netcdf): AUTO uses libnetcdf where it is found, ON requires it, OFF leaves it
# out (the keyword then stops with an error saying so); runs without it never touch it
set(SEAICE_NETCDF AUTO CACHE STRING "NetCDF forcing: AUTO, ON or OFF")
set_property(CACHE SEAICE_NETCDF PROPERTY STRINGS AUTO ON OFF)
set(SEAICE_HAVE_NETCDF OFF)
if(NOT SEAICE_NETCDF STREQUAL "OFF" AND PKG_CONFIG_FOUND)
  pkg_check_modules(NETCDF QUIET IMPORTED_TARGET netcdf)
  if(NETCDF_FOUND)
    set(SEAICE_HAVE_NETCDF ON)
  endif()
endif()
if(SEAICE_NETCDF STREQUAL "ON" AND NOT SEAICE_HAVE_NETCDF)
  message(FATAL_ERROR "SEAICE: SEAICE_NETCDF=ON but libnetcdf (pkg-config netcdf) was not "
                      "found: apt-get install libnetcdf-dev (tools/setup.sh --debs installs it)")
endif()
message(STATUS "SEAICE: NetCDF forcing ${SEAICE_HAVE_NETCDF} ${NETCDF_VERSION}")

# Eigen (header only) for the small eigenproblems of fix seaice/timestep
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR "SEAICE: Eigen 3 (eigen3/Eigen/Eigenvalues, Eigen3Config.cmake) not found; "
                      "fix seaice/timestep needs it: apt-get install libeigen3-dev "
                      "(tools/setup.sh --debs installs it)")
endif()
message(STATUS "SEAICE: Eigen ${Eigen3_VERSION}")

set(SEAICE_WARNINGS -Wall -Wextra)
option(SEAICE_WERROR "treat warnings in the package's own files as errors" OFF)
if(SEAICE_WERROR)
  list(APPEND SEAICE_WARNINGS -Werror)
endif()

# Messages of error->all(FLERR, ...) and error->warning(FLERR, ...) name the source file from
# the first "src/" of __FILE__ on: compiled from an absolute path with a "src" folder above the
# checkout (/home/me/src/seaice/src/SEAICE/x.cpp, or a checkout named src) they would read
# src/seaice/src/SEAICE/x.cpp.  Map the source directory away, so that __FILE__ is
# src/SEAICE/x.cpp wherever the tree lies, as LAMMPS's own files print src/x.cpp.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=" SEAICE_HAVE_MACRO_PREFIX_MAP)

file(GLOB SEAICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/SEAICE/*.cpp)
add_library(seaice_styles OBJECT ${SEAICE_SOURCES})
target_include_directories(seaice_styles PUBLIC ${CMAKE_SOURCE_DIR}/src/SEAICE)
target_include_directories(seaice_styles SYSTEM PUBLIC ${SEAICE_LAMMPS_HEADERS})
target_link_libraries(seaice_styles PUBLIC LAMMPS::lammps MPI::MPI_CXX ${SEAICE_FFTW3}
                                    Eigen3::Eigen)
target_compile_options(seaice_styles PRIVATE ${SEAICE_WARNINGS})
if(SEAICE_HAVE_NETCDF)
  target_link_libraries(seaice_styles PUBLIC PkgConfig::NETCDF)
  target_compile_definitions(seaice_styles PUBLIC SEAICE_NETCDF)
endif()
if(SEAICE_HAVE_MACRO_PREFIX_MAP)
  target_compile_options(seaice_styles PRIVATE "-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=")
endif()
# the package never reads errno after a math call: sqrt and friends may then be inlined and
# vectorised (the results are the same); and no fused multiply-adds: the contact kernels
# compiled for AVX-512 (chosen at run time) then give the same results, bit for bit, as the
# ones for any x86-64 (unittest/ builds floe_coulomb's scan test with these too)
set(SEAICE_FP_OPTIONS -fno-math-errno -ffp-contract=off)
target_compile_options(seaice_styles PRIVATE ${SEAICE_FP_OPTIONS})
# floe_coulomb's contact loops select with masks where a contact slides or a particle is frozen:
# without traps (the package never reads the floating-point exception flags) the compiler may
# compute both sides and select, and so vectorise them for AVX2 and SSE2 too, not only for
# AVX-512 (whose masks make the selects safe); the values are the same
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/SEAICE/pair_floe_coulomb.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-trapping-math)
# the 3d bond loop's vector arguments and results (v4d, v8d, seaice_beam.h) never cross a call
# (the kernels are inlined into the loops compiled for AVX2 and AVX-512), so GCC's note on their
# calling convention without AVX does not apply (a #pragma in the file does not silence it)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/SEAICE/bond_seaice_beam.cpp PROPERTIES
                              COMPILE_OPTIONS -Wno-psabi)
endif()

add_executable(lmp_seaice src/main.cpp)
target_link_libraries(lmp_seaice PRIVATE seaice_styles)
target_compile_options(lmp_seaice PRIVATE ${SEAICE_WARNINGS})

# bench/diag_cost.cpp: the cost of the side-view diagnostics (not a test)
add_executable(seaice_diag_cost bench/diag_cost.cpp)
target_link_libraries(seaice_diag_cost PRIVATE seaice_styles)
target_compile_options(seaice_diag_cost PRIVATE ${SEAICE_WARNINGS})
target_compile_definitions(seaice_diag_cost PRIVATE SEAICE_BENCH_DIR="${CMAKE_SOURCE_DIR}/bench")

if(SEAICE_LAMMPS STREQUAL "current")
  add_library(seaiceplugin MODULE src/seaiceplugin.cpp)
  target_link_libraries(seaiceplugin PRIVATE seaice_styles)
  target_compile_options(seaiceplugin PRIVATE ${SEAICE_WARNINGS})
  set_target_properties(seaiceplugin PROPERTIES PREFIX "" SUFFIX ".so")
  # LAMMPS's symbols come from the executable that loads the plugin
  set_target_properties(seaiceplugin PROPERTIES LINK_FLAGS "-rdynamic")
endif()

option(SEAICE_TESTS "build the unit tests" ON)
if(SEAICE_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
