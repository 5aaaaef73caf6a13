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

set(SEAICE_WARNINGS -Wall -Wextra)
option(SEAICE_WERROR "treat warnings in the package's own files as errors" OFF)
if(SEAICE_WERROR)
  list(APPEND SEAICE_WARNINGS -Werror)
endif()

file(GLOB SEAICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/SEAICE/*.cpp)
add_library(seaice_styles OBJECT ${SEAICE_SOURCES})
target_include_directories(seaice_styles PUBLIC ${CMAKE_SOURCE_DIR}/src/SEAICE)
target_include_directories(seaice_styles SYSTEM PUBLIC ${SEAICE_LAMMPS_HEADERS})
target_link_libraries(seaice_styles PUBLIC LAMMPS::lammps MPI::MPI_CXX)
target_compile_options(seaice_styles PRIVATE ${SEAICE_WARNINGS})
# the package never reads errno after a math call: sqrt and friends may then be inlined and
# vectorised (the results are the same)
target_compile_options(seaice_styles PRIVATE -fno-math-errno)

add_executable(lmp_seaice src/main.cpp)
target_link_libraries(lmp_seaice PRIVATE seaice_styles)
target_compile_options(lmp_seaice PRIVATE ${SEAICE_WARNINGS})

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
