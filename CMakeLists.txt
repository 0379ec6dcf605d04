cmake_minimum_required(VERSION 3.22)
# FindHDF5 needs the C language enabled.
project(geosph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Static libraries link nothing: compile them side by side instead of one after the other.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GEOSPH_OPENMP "Threads with OpenMP" ON)
option(GEOSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEOSPH_WERROR "Treat warnings as errors" ON)
option(GEOSPH_TESTS "Build the GoogleTest suite" ON)
option(GEOSPH_LONG_TESTS "Build the benchmarks too long for CI (ctest -L long)" OFF)
option(GEOSPH_FUZZ "Build the libFuzzer target for the case loader (clang; implies the sanitizers)" OFF)
option(GEOSPH_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(GEOSPH_MICRO "Build the Google Benchmark micro-benchmarks where libbenchmark is found" ON)
option(GEOSPH_MPI "Distributed runs over MPI with Zoltan's partitioning (mpirun -np N geosph run)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
if(GEOSPH_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

if(GEOSPH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  # Zoltan by its library and header: Debian's CMake config names the Scotch development files,
  # which the library itself does not need.
  find_library(ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan REQUIRED)
  find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos REQUIRED)
  # Every unit sees it (the precompiled header too), so that one header serves all.
  add_compile_definitions(GEOSPH_MPI)
endif()

add_library(geosph_warnings INTERFACE)
target_compile_options(geosph_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${GEOSPH_WERROR}>:-Werror>)
if(GEOSPH_SANITIZE)
  target_compile_options(geosph_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(geosph_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(GEOSPH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GEOSPH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
if(GEOSPH_FUZZ AND NOT GEOSPH_SANITIZE)
  target_compile_options(geosph_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(geosph_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(GEOSPH_NATIVE)
  target_compile_options(geosph_warnings INTERFACE -march=native)
endif()

# Precompiled headers: the standard library, Eigen and yaml-cpp are parsed once a build, not once
# a translation unit (2-3 s less a unit, at -O2 and under the sanitizers). The tests add GoogleTest.
option(GEOSPH_PCH "Precompile the standard library, Eigen, yaml-cpp and GoogleTest headers" ON)
set(GEOSPH_PCH_HEADERS <algorithm> <array> <cmath> <cstdio> <filesystem> <fstream> <functional>
  <map> <memory> <numbers> <optional> <set> <sstream> <stdexcept> <string> <utility> <variant>
  <vector> <Eigen/Core> <Eigen/LU> <yaml-cpp/yaml.h>)
# One precompiled header target for each set of headers; every target of the same flags reuses it.
function(geosph_pch_target name)
  if(NOT EXISTS ${PROJECT_BINARY_DIR}/${name}.cpp)
    file(WRITE ${PROJECT_BINARY_DIR}/${name}.cpp "")
  endif()
  add_library(${name} OBJECT ${PROJECT_BINARY_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen yaml-cpp geosph_warnings ${ARGN})
  if(GEOSPH_OPENMP)
    target_link_libraries(${name} PRIVATE OpenMP::OpenMP_CXX)
  endif()
endfunction()
function(geosph_precompiled target pch)
  if(GEOSPH_PCH)
    target_precompile_headers(${target} REUSE_FROM ${pch})
  endif()
endfunction()
if(GEOSPH_PCH)
  geosph_pch_target(geosph_pch)
  target_precompile_headers(geosph_pch PRIVATE ${GEOSPH_PCH_HEADERS})
endif()

# core: dimension-generic foundations; knows no phase.
add_library(geosph_core
  core/config.cpp
  core/run/results.cpp
  core/run/probes/register.cpp)
target_include_directories(geosph_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(geosph_core PUBLIC Eigen3::Eigen yaml-cpp geosph_warnings)
if(GEOSPH_OPENMP)
  target_link_libraries(geosph_core PUBLIC OpenMP::OpenMP_CXX)
endif()

# core's output: ParaView frames, HDF5 fields and checkpoints, the run's folder.
add_library(geosph_io
  core/run/io/vtk_writer.cpp
  core/run/io/hdf5_writer.cpp
  core/run/io/checkpoint.cpp
  core/run/io/output_folder.cpp)
target_include_directories(geosph_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(geosph_io PUBLIC geosph_core ${HDF5_C_LIBRARIES} PRIVATE ${VTK_LIBRARIES})

add_library(geosph_constitutive constitutive/eos/register.cpp constitutive/soil/register.cpp
                                constitutive/retention/register.cpp)
target_link_libraries(geosph_constitutive PUBLIC geosph_core)

add_library(geosph_phases phases/register.cpp phases/couplings/register.cpp)
target_link_libraries(geosph_phases PUBLIC geosph_constitutive geosph_core)

add_library(geosph_boundaries boundaries/register.cpp)
target_link_libraries(geosph_boundaries PUBLIC geosph_core)

# Case loading: a case file to a built simulation (what the fuzz target needs, and no more).
add_library(geosph_loader apps/case/case_builder.cpp apps/case/plugins.cpp
  apps/case/register_builtins.cpp)
target_link_libraries(geosph_loader PUBLIC geosph_constitutive geosph_phases geosph_boundaries
  geosph_core ${CMAKE_DL_LIBS})

# The distributed run (MPI transport, Zoltan's partitioning): core's Distribution over MPI.
if(GEOSPH_MPI)
  add_library(geosph_mpi core/distributed/mpi_distribution.cpp)
  target_include_directories(geosph_mpi SYSTEM PRIVATE ${ZOLTAN_INCLUDE_DIR})
  target_link_libraries(geosph_mpi PUBLIC geosph_core MPI::MPI_CXX PRIVATE ${ZOLTAN_LIBRARY})
endif()

# Case running, shared by the CLI, the benchmark and the tests.
add_library(geosph_case apps/case/run_case.cpp apps/case/run_built.cpp
  apps/case/strength_reduction.cpp apps/compare/compare.cpp apps/seepage_failure/flow_net.cpp
  apps/seepage_failure/phreatic_line.cpp apps/seepage_failure/embankment.cpp
  apps/seepage_failure/seepage_failure.cpp apps/rainfall_slope/rainfall_slope.cpp)
target_link_libraries(geosph_case PUBLIC geosph_loader geosph_io)
if(GEOSPH_MPI)
  target_link_libraries(geosph_case PUBLIC geosph_mpi)
endif()

add_executable(geosph apps/geosph/main.cpp)
target_link_libraries(geosph PRIVATE geosph_case)
target_compile_definitions(geosph PRIVATE GEOSPH_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/apps/scripts")
# Exported symbols: plugins (apps/case/plugin_api.hpp) resolve Config and friends against geosph.
set_target_properties(geosph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} ENABLE_EXPORTS ON)

if(GEOSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The distributed run's checks (ctest -L mpi in the MPI build): the same probes on 1, 2 and 3
# ranks (and on a serial build's geosph, where GEOSPH_SERIAL_GEOSPH names one), a restart on
# another rank count, and failures that stop every rank.
if(GEOSPH_MPI)
  set(GEOSPH_SERIAL_GEOSPH "" CACHE FILEPATH "A serial build's geosph, for the MPI tests to compare with")
  enable_testing()
  add_test(NAME Mpi.SheetPileSameProbesOnOneToThreeRanksAndRestartsOnThree
           COMMAND bash tests/mpi/bit_for_bit.sh $<TARGET_FILE:geosph> cases/sheet_pile/sheet_pile.yaml
                   0.15 0.25 ${GEOSPH_SERIAL_GEOSPH}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME Mpi.DamBreakSameProbesOnOneToThreeRanksAndRestartsOnThree
           COMMAND bash tests/mpi/bit_for_bit.sh $<TARGET_FILE:geosph> cases/dam_break/dam_break.yaml
                   0.15 0.25 ${GEOSPH_SERIAL_GEOSPH}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Repartitioned at every sort (every 25 steps): particles migrate with every field and key.
  add_test(NAME Mpi.DamBreakRepartitionedAtEverySortKeepsItsProbes
           COMMAND bash tests/mpi/bit_for_bit.sh $<TARGET_FILE:geosph> cases/dam_break/dam_break.yaml
                   0.15 0.25 "${GEOSPH_SERIAL_GEOSPH}" --set parallel.imbalance=1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME Mpi.ColumnCollapseSameProbesOnOneToThreeRanksAndRestartsOnThree
           COMMAND bash tests/mpi/bit_for_bit.sh $<TARGET_FILE:geosph>
                   cases/column_collapse/column_collapse.yaml 0.1 0.15 "${GEOSPH_SERIAL_GEOSPH}"
                   --set particles.dx=0.005
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME Mpi.SubmergedSoilSameProbesOnOneToThreeRanksAndRestartsOnThree
           COMMAND bash tests/mpi/bit_for_bit.sh $<TARGET_FILE:geosph>
                   cases/submerged_soil/submerged_soil.yaml 0.05 0.08 "${GEOSPH_SERIAL_GEOSPH}"
                   --set particles.dx=0.02
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME Mpi.FailuresStopEveryRankWithOneMessage
           COMMAND bash tests/mpi/failures.sh $<TARGET_FILE:geosph>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Mpi.SheetPileSameProbesOnOneToThreeRanksAndRestartsOnThree
                       Mpi.DamBreakSameProbesOnOneToThreeRanksAndRestartsOnThree
                       Mpi.DamBreakRepartitionedAtEverySortKeepsItsProbes
                       Mpi.ColumnCollapseSameProbesOnOneToThreeRanksAndRestartsOnThree
                       Mpi.SubmergedSoilSameProbesOnOneToThreeRanksAndRestartsOnThree
                       Mpi.FailuresStopEveryRankWithOneMessage
                       PROPERTIES LABELS mpi TIMEOUT 600)
endif()

add_executable(geosph-bench apps/bench/main.cpp)
target_link_libraries(geosph-bench PRIVATE geosph_case)
set_target_properties(geosph-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} ENABLE_EXPORTS ON)

# Google Benchmark micro-benchmarks of the hot path (Debian's libbenchmark-dev), when present.
if(GEOSPH_MICRO)
  find_package(benchmark QUIET)
endif()
if(GEOSPH_MICRO AND benchmark_FOUND)
  add_executable(geosph-micro apps/bench/micro.cpp)
  target_link_libraries(geosph-micro PRIVATE geosph_case benchmark::benchmark)
  target_compile_definitions(geosph-micro PRIVATE GEOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(geosph-micro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

if(GEOSPH_FUZZ)
  # Coverage guides the fuzzer through what reads a case: the loader, the parser and the registries
  # of laws, boundaries and probes. The phases' pair loops go without it, so that the sanitizer
  # tests of the same build run at the sanitizers' speed.
  set(GEOSPH_FUZZ_COVERAGE -fsanitize-coverage=inline-8bit-counters,indirect-calls,trace-cmp,pc-table)
  set_source_files_properties(core/config.cpp core/run/probes/register.cpp
    constitutive/eos/register.cpp constitutive/soil/register.cpp constitutive/retention/register.cpp
    boundaries/register.cpp apps/case/case_builder.cpp apps/case/plugins.cpp
    apps/case/register_builtins.cpp tests/fuzz/fuzz_case_loader.cpp
    PROPERTIES COMPILE_OPTIONS "${GEOSPH_FUZZ_COVERAGE}")
  set_source_files_properties(phases/register.cpp phases/couplings/register.cpp PROPERTIES COMPILE_OPTIONS
    "${GEOSPH_FUZZ_COVERAGE};-fsanitize-coverage-allowlist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_allowlist.txt")
  enable_testing()
  add_executable(fuzz_case_loader tests/fuzz/fuzz_case_loader.cpp)
  target_link_libraries(fuzz_case_loader PRIVATE geosph_loader)
  target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_case_loader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  # Bounded and seeded, so that a CI run is repeatable.
  # New inputs go to the build folder; the seed corpus in the tree is only read.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz-corpus)
  add_test(NAME fuzz_case_loader
           COMMAND fuzz_case_loader -seed=1 -runs=20000 -max_len=4096 -timeout=20 -rss_limit_mb=4096
                   -artifact_prefix=${PROJECT_BINARY_DIR}/ ${PROJECT_BINARY_DIR}/fuzz-corpus
                   ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
  set_tests_properties(fuzz_case_loader PROPERTIES LABELS fuzz TIMEOUT 900)
endif()

# Every target built with the project's flags reuses the one precompiled header (the plugin
# modules, position-independent, do not).
foreach(target geosph_core geosph_io geosph_constitutive geosph_phases geosph_boundaries
               geosph_loader geosph_mpi geosph_case geosph geosph-bench geosph-micro fuzz_case_loader)
  if(TARGET ${target})
    geosph_precompiled(${target} geosph_pch)
  endif()
endforeach()
