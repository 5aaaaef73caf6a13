# GoogleTest unit tests, one file per style.  Each test binary runs twice under ctest:
# serially (all tests but the *MPI* ones) and on 2 ranks through mpirun (the *MPI* ones, which
# compare a 2-rank run with a 1-rank run of the same deck).
find_package(GTest REQUIRED)

add_library(seaice_test_main STATIC seaice_test_main.cpp)
target_link_libraries(seaice_test_main PUBLIC GTest::gtest GTest::gmock LAMMPS::lammps MPI::MPI_CXX)
target_include_directories(seaice_test_main SYSTEM PUBLIC ${SEAICE_LAMMPS_HEADERS})
target_include_directories(seaice_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${CMAKE_SOURCE_DIR}/src/SEAICE)
if(SEAICE_LAMMPS STREQUAL "current")
  # styles come from the plugin, as in a user's own LAMMPS
  add_dependencies(seaice_test_main seaiceplugin)
  target_compile_definitions(seaice_test_main PUBLIC
    SEAICE_PLUGIN_PATH="$<TARGET_FILE:seaiceplugin>")
else()
  target_link_libraries(seaice_test_main PUBLIC seaice_styles)
endif()

set(SEAICE_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root)
# ctest -j2 runs no other test beside one on 2 or more ranks (PROCESSORS 2): on a 2-core machine a
# third busy process makes the ranks wait for one another at every step (the two_floe short
# variant: 22 s on 1 rank, 70 s on 2 ranks beside other tests)
set(SEAICE_SOURCE_DIR ${CMAKE_SOURCE_DIR})

function(seaice_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE seaice_test_main)
  target_compile_options(${name} PRIVATE ${SEAICE_WARNINGS})
  target_compile_definitions(${name} PRIVATE SEAICE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} --gtest_filter=-*MPI*)
  add_test(NAME ${name}_mpi2 COMMAND ${SEAICE_MPIRUN} -np 2 $<TARGET_FILE:${name}>
                                     --gtest_filter=*MPI*)
  set_tests_properties(${name} ${name}_mpi2 PROPERTIES
    ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  set_tests_properties(${name}_mpi2 PROPERTIES PROCESSORS 2)
endfunction()

seaice_test(test_bond_seaice_beam)
seaice_test(test_compute_seaice_beam_local)
seaice_test(test_compute_seaice_ridge)
seaice_test(test_compute_seaice_buckling)
seaice_test(test_fix_buoyancy_drag)
seaice_test(test_pair_floe_coulomb)
seaice_test(test_pair_ridge)
seaice_test(test_fix_seaice_timestep)
target_link_libraries(test_fix_seaice_timestep PRIVATE Eigen3::Eigen)    # the assembled rows
seaice_test(test_ridge_timestep)
seaice_test(test_compute_seaice_energy)
seaice_test(test_extreme_cases)
seaice_test(test_fix_seaice_work)
seaice_test(test_fix_buoyancy_drag_netcdf)
if(SEAICE_HAVE_NETCDF)    # the test writes its files with libnetcdf
  target_link_libraries(test_fix_buoyancy_drag_netcdf PRIVATE PkgConfig::NETCDF)
  target_compile_definitions(test_fix_buoyancy_drag_netcdf PRIVATE SEAICE_NETCDF)
endif()
seaice_test(test_ridge_redistribute)
seaice_test(test_fix_seaice_wall)
seaice_test(test_fix_seaice_beam_state)
seaice_test(test_seaice_state)

# the kernels on a processor without AVX-512: QEMU's user-mode emulator (qemu-user, 7.2 in
# Debian 12) runs the kernel tests as a Haswell core, which has AVX2 and FMA but no AVX-512, and
# stops any AVX-512 instruction with SIGILL (it emulates none).  There, simd yes must pick the
# AVX2 kernels (in.kernels, both styles) and those must give simd no's bits (the *Simd* tests).
find_program(SEAICE_QEMU qemu-x86_64)
if(SEAICE_QEMU AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  foreach(name test_pair_floe_coulomb test_bond_seaice_beam)
    add_test(NAME ${name}_haswell
             COMMAND ${SEAICE_QEMU} -cpu Haswell $<TARGET_FILE:${name}> --gtest_filter=-*MPI*)
  endforeach()
  add_test(NAME kernels_haswell COMMAND ${SEAICE_QEMU} -cpu Haswell $<TARGET_FILE:lmp_seaice>
                                        -in ${CMAKE_CURRENT_SOURCE_DIR}/in.kernels -log none)
  set_tests_properties(kernels_haswell PROPERTIES
    PASS_REGULAR_EXPRESSION
      "Pair floe_coulomb: simd yes, the kernels compiled for AVX2.*Bond seaice_beam: simd yes, the kernels compiled for AVX2"
    FAIL_REGULAR_EXPRESSION "ERROR|compiled for AVX-512|compiled for any processor|signal")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  message(STATUS "qemu-x86_64 not found: no tests of the kernels on an emulated processor "
                 "without AVX-512 (tools/setup.sh --debs installs qemu-user)")
endif()

# floe_coulomb's scan of the neighbor pairs for any processor (seaice_scan.h, no LAMMPS) against
# the loop for one pair, compiled with pair_floe_coulomb.cpp's options (without
# -ffp-contract=off an AArch64 build fuses the scan's products and its verdicts differ); and the
# same test cross-compiled for AArch64 (NEON) and run under qemu-aarch64: skipped (exit 77)
# where aarch64-linux-gnu-g++ or qemu-aarch64 is missing
set(SEAICE_SCAN_OPTIONS ${SEAICE_FP_OPTIONS} -fno-trapping-math)
add_executable(test_floe_coulomb_scan test_floe_coulomb_scan.cpp)
target_include_directories(test_floe_coulomb_scan PRIVATE ${CMAKE_SOURCE_DIR}/src/SEAICE)
target_compile_options(test_floe_coulomb_scan PRIVATE ${SEAICE_WARNINGS} ${SEAICE_SCAN_OPTIONS})
add_test(NAME test_floe_coulomb_scan COMMAND test_floe_coulomb_scan)
add_test(NAME test_floe_coulomb_scan_aarch64
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cross_scan.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/aarch64 ${SEAICE_SCAN_OPTIONS})
set_tests_properties(test_floe_coulomb_scan_aarch64 PROPERTIES SKIP_RETURN_CODE 77)
# the same test built by GCC 11 and Clang (skipped where neither is installed)
add_test(NAME test_floe_coulomb_scan_compilers
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compilers_scan.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/compilers ${SEAICE_SCAN_OPTIONS})
set_tests_properties(test_floe_coulomb_scan_compilers PROPERTIES SKIP_RETURN_CODE 77)

# the launcher lists the package's styles among LAMMPS's own
add_test(NAME lmp_seaice_help COMMAND lmp_seaice -h)
set_tests_properties(lmp_seaice_help PROPERTIES PASS_REGULAR_EXPRESSION "buoyancy/drag")

# every example deck runs (its short CI variant: -var short 1); where the scene has a plot.py,
# its --check tests the physics the run shows.  Decks with a short variant also run on 2 ranks
# and are checked the same way, but for those marked '# CI: one rank'.  Each deck and rank count
# runs in a folder of its own (examples/SCENE/DECK.run or DECK_mpiN.run, with a copy of the
# scene's decks), so that no other deck's run can come between a run and its check.
find_program(SEAICE_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(GLOB SEAICE_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*/in.*)
set(SEAICE_DECK_VARS -var short 1 -var seaice ${CMAKE_SOURCE_DIR}/tools/bin/seaice
                     -var examples ${CMAKE_SOURCE_DIR}/examples)
if(SEAICE_LAMMPS STREQUAL "current")
  set(SEAICE_DECK_LMP ${SEAICE_LAMMPS_BIN})
  list(APPEND SEAICE_DECK_VARS -var plugin yes -var so $<TARGET_FILE:seaiceplugin>)
else()
  set(SEAICE_DECK_LMP $<TARGET_FILE:lmp_seaice>)
endif()
foreach(deck ${SEAICE_EXAMPLES})
  get_filename_component(dir ${deck} DIRECTORY)
  get_filename_component(scene ${dir} NAME)
  get_filename_component(deckname ${deck} NAME)
  string(REGEX REPLACE "^in\\." "" deckdir ${deckname})
  file(STRINGS ${deck} has_short REGEX "^variable +short +index")
  # a deck that runs another's on its default path (elastic_sheet: two_floe's, which runs on
  # 2 and 4 ranks) says so with '# CI: one rank'
  file(STRINGS ${deck} one_rank REGEX "^# CI: one rank")
  set(ranks 1)
  if(has_short AND NOT one_rank)
    list(APPEND ranks 2)
  endif()
  file(GLOB scene_decks ${dir}/in.*)
  foreach(np ${ranks})
    set(name example_${scene}_${deckname})
    set(work ${CMAKE_CURRENT_BINARY_DIR}/examples/${scene}/${deckdir})
    set(cmd ${SEAICE_DECK_LMP})
    if(np GREATER 1)
      set(name ${name}_mpi${np})
      set(work ${work}_mpi${np})
      set(cmd ${SEAICE_MPIRUN} -np ${np} ${SEAICE_DECK_LMP})
    endif()
    set(work ${work}.run)
    # run in a copy of the scene's folder, as a user would (decks include each other)
    file(COPY ${scene_decks} DESTINATION ${work})
    add_test(NAME ${name} COMMAND ${cmd} -in ${deckname} -log log.lammps ${SEAICE_DECK_VARS}
             WORKING_DIRECTORY ${work})
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR" FIXTURES_SETUP ${name}
                                            RESOURCE_LOCK ${name})
    set(env "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    if(SEAICE_LAMMPS_ENV)
      set(env "${env};${SEAICE_LAMMPS_ENV}")
    endif()
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}")
    if(np GREATER 1)
      set_tests_properties(${name} PROPERTIES PROCESSORS 2)
    endif()
    if(EXISTS ${dir}/plot.py AND SEAICE_PYTHON)
      # in.refreeze and in.rows4 are checked against the plain run of in.two_floe (same rank
      # count)
      set(check_args "")
      set(check_needs ${name})
      if(deckname STREQUAL "in.refreeze" OR deckname STREQUAL "in.rows4")
        string(REPLACE "${deckname}" "in.two_floe" plain ${name})
        string(REPLACE "/${deckdir}.run" "/two_floe.run" plain_work ${work})
        set(check_args --plain ${plain_work})
        list(APPEND check_needs ${plain})
      endif()
      add_test(NAME ${name}_check COMMAND ${SEAICE_PYTHON} ${dir}/plot.py --check ${check_args}
               WORKING_DIRECTORY ${work})
      set_tests_properties(${name}_check PROPERTIES FIXTURES_REQUIRED "${check_needs}"
                                                    RESOURCE_LOCK ${name})
    endif()
  endforeach()
endforeach()

# examples/notebook: LAMMPS 4Feb2025's Python module with the plugin, a notebook-style script
if(SEAICE_PYTHON AND SEAICE_LAMMPS STREQUAL "current")
  add_test(NAME example_notebook COMMAND ${SEAICE_PYTHON} ${CMAKE_SOURCE_DIR}/examples/notebook/notebook.py
                                         --check --plugin $<TARGET_FILE:seaiceplugin>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_notebook PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${SEAICE_LAMMPS_PYTHON};${SEAICE_LAMMPS_ENV}")
endif()

# seaice movie on a real dump: the paper's supplementary movie of two_floe (its CI run)
if(SEAICE_PYTHON AND NOT SEAICE_LAMMPS STREQUAL "current")
  add_test(NAME movie_two_floe
           COMMAND ${SEAICE_PYTHON} ${CMAKE_SOURCE_DIR}/tools/bin/seaice movie snap.dump
                   -o two_floe.mp4 --color f_SEAICE_BEAM_STATE --clim 0,6 --exaggeration 4
                   --width 640
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/examples/two_floe/two_floe.run)
  set_tests_properties(movie_two_floe PROPERTIES FIXTURES_REQUIRED example_two_floe_in.two_floe
                                                 RESOURCE_LOCK example_two_floe_in.two_floe
                                                 PASS_REGULAR_EXPRESSION "wrote two_floe.mp4")
endif()

# pip install ./tools in a venv gives `seaice`; examples/wind/plot.py copied out of the tree
# runs with it on the wind example's CI run (once per CI run, on the Debian target)
if(SEAICE_PYTHON AND NOT SEAICE_LAMMPS STREQUAL "current")
  add_test(NAME python_install COMMAND bash ${CMAKE_SOURCE_DIR}/tools/tests/install_check.sh
                                       ${CMAKE_CURRENT_BINARY_DIR}/examples/wind/wind.run)
  set_tests_properties(python_install PROPERTIES FIXTURES_REQUIRED example_wind_in.wind
                                                 RESOURCE_LOCK example_wind_in.wind)
endif()

# the restart example (examples/two_floe/README.md): the short variant in two parts, the first
# on 1 rank, the second read from its restart file on 4 ranks, against the one run on 1 rank.
# 20000 of its 66765 steps (-var nrun): the restart at step 10000, in the elastic rise after the
# speed ramp, and the first broken bond (by step 14600) on 4 ranks
set(SEAICE_RESTART_STEPS -var nrun 20000)
set(work ${CMAKE_CURRENT_BINARY_DIR}/examples/two_floe_restart)
set(env "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(SEAICE_LAMMPS_ENV)
  set(env "${env};${SEAICE_LAMMPS_ENV}")
endif()
file(COPY ${CMAKE_SOURCE_DIR}/examples/two_floe/in.two_floe DESTINATION ${work})
add_test(NAME example_two_floe_restart_first
         COMMAND ${SEAICE_DECK_LMP} -in in.two_floe -log log.first ${SEAICE_DECK_VARS} -var part first
                 ${SEAICE_RESTART_STEPS}
         WORKING_DIRECTORY ${work})
add_test(NAME example_two_floe_restart_second_mpi4
         COMMAND ${SEAICE_MPIRUN} -np 4 ${SEAICE_DECK_LMP} -in in.two_floe -log log.lammps
                 ${SEAICE_DECK_VARS} -var part second ${SEAICE_RESTART_STEPS}
         WORKING_DIRECTORY ${work})
set_tests_properties(example_two_floe_restart_first example_two_floe_restart_second_mpi4
                     PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR" ENVIRONMENT "${env}"
                                RESOURCE_LOCK example_two_floe_restart)
set_tests_properties(example_two_floe_restart_first PROPERTIES FIXTURES_SETUP restart_first)
set_tests_properties(example_two_floe_restart_second_mpi4 PROPERTIES
                     FIXTURES_REQUIRED restart_first FIXTURES_SETUP restart_second PROCESSORS 2)
if(SEAICE_PYTHON)
  add_test(NAME example_two_floe_restart_check
           COMMAND ${SEAICE_PYTHON} ${CMAKE_SOURCE_DIR}/examples/two_floe/plot.py --same ../two_floe/two_floe.run .
           WORKING_DIRECTORY ${work})
  set_tests_properties(example_two_floe_restart_check PROPERTIES
                       FIXTURES_REQUIRED "restart_second;example_two_floe_in.two_floe"
                       RESOURCE_LOCK example_two_floe_restart)
endif()

# the ridging plan view on 4 ranks: examples/uniaxial's short variant (pair ridge, 300 floes,
# 4081 steps) against its run on 1 rank, every recorded step to round-off and the same failures
set(work ${CMAKE_CURRENT_BINARY_DIR}/examples/uniaxial/uniaxial_mpi4.run)
file(COPY ${CMAKE_SOURCE_DIR}/examples/uniaxial/in.uniaxial DESTINATION ${work})
add_test(NAME example_uniaxial_in.uniaxial_mpi4
         COMMAND ${SEAICE_MPIRUN} -np 4 ${SEAICE_DECK_LMP} -in in.uniaxial -log log.lammps
                 ${SEAICE_DECK_VARS}
         WORKING_DIRECTORY ${work})
set_tests_properties(example_uniaxial_in.uniaxial_mpi4 PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR"
                     ENVIRONMENT "${env}" FIXTURES_SETUP uniaxial_mpi4 PROCESSORS 2)
if(SEAICE_PYTHON)
  add_test(NAME example_uniaxial_in.uniaxial_mpi4_check
           COMMAND ${SEAICE_PYTHON} ${CMAKE_SOURCE_DIR}/examples/uniaxial/plot.py --same ../uniaxial.run .
           WORKING_DIRECTORY ${work})
  set_tests_properties(example_uniaxial_in.uniaxial_mpi4_check PROPERTIES
                       FIXTURES_REQUIRED "uniaxial_mpi4;example_uniaxial_in.uniaxial"
                       RESOURCE_LOCK example_uniaxial_in.uniaxial)
endif()

# the Python tools (tools/seaice): their unit tests, with the floe builder's data file read by
# this target's LAMMPS (SEAICE_LMP, plus SEAICE_PLUGIN where the styles come from the plugin)
if(SEAICE_PYTHON)
  add_test(NAME python_tools
           COMMAND ${SEAICE_PYTHON} -m unittest discover -s ${CMAKE_SOURCE_DIR}/tools/tests
                   -t ${CMAKE_SOURCE_DIR}/tools)
  if(SEAICE_LAMMPS STREQUAL "current")
    set(_tools_env "SEAICE_LMP=${SEAICE_LAMMPS_BIN}" "SEAICE_PLUGIN=$<TARGET_FILE:seaiceplugin>")
  else()
    set(_tools_env "SEAICE_LMP=$<TARGET_FILE:lmp_seaice>")
  endif()
  # the sweep tests run mpirun
  list(APPEND _tools_env ${SEAICE_LAMMPS_ENV} OMPI_MCA_rmaps_base_oversubscribe=1
       OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
  set_tests_properties(python_tools PROPERTIES ENVIRONMENT "${_tools_env}")
  # seaice sweep --scheduler slurm against a real single-node Slurm that the test starts and
  # stops (munged, slurmctld, slurmd); exit 77, SKIPPED, only when Slurm cannot start here.
  # Once per CI run (on the Debian target): its cases use only LAMMPS's own styles.
  if(NOT SEAICE_LAMMPS STREQUAL "current")
    add_test(NAME sweep_slurm COMMAND ${SEAICE_PYTHON} -m tests.slurm_sweep
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tools)
    set_tests_properties(sweep_slurm PROPERTIES ENVIRONMENT "${_tools_env}" SKIP_RETURN_CODE 77
                                                TIMEOUT 600)
  endif()
endif()
