find_package(GTest REQUIRED)
include(GoogleTest)

if(GEOSPH_PCH)
  geosph_pch_target(geosph_test_pch GTest::gtest)
  target_precompile_headers(geosph_test_pch PRIVATE ${GEOSPH_PCH_HEADERS} <gtest/gtest.h>)
endif()

# One source file per class, compiled a batch of files to a translation unit (CMake's unity
# build): each file instantiates much the same templates (the standard library, GoogleTest,
# the core's particle sets, searches and schedules), so four files took 19 s as one unit
# against 42 s one by one (-O2). GEOSPH_UNITY_TESTS=OFF compiles them one by one.
option(GEOSPH_UNITY_TESTS "Compile the test files in batches (unity build)" ON)
function(geosph_tests name label)
  add_executable(${name} ${ARGN})
  geosph_precompiled(${name} geosph_test_pch)
  target_link_libraries(${name} PRIVATE geosph_case GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GEOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${GEOSPH_UNITY_TESTS} UNITY_BUILD_BATCH_SIZE 6)
  # Waiting threads sleep (as the CLI's do unless told otherwise): ctest -j2 runs two-thread
  # tests side by side, and spinning threads starve each other.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=passive)
endfunction()

# Faults injected into a run's writes by a preloaded library (tests/fault/fault_injection.c).
add_library(geosph_fault_injection MODULE fault/fault_injection.c)
target_link_libraries(geosph_fault_injection PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(geosph_fault_injection PRIVATE -Wall -Wextra -Werror)

# Plugins: a law that is not built in (von Mises) as a library loaded from a case, and a library
# without the entry point. They link nothing of geosph: the test executable exports its symbols.
foreach(plugin von_mises porosity_power_law)
  add_library(geosph_test_${plugin} MODULE plugins/${plugin}.cpp)
  target_include_directories(geosph_test_${plugin} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(geosph_test_${plugin} PRIVATE Eigen3::Eigen yaml-cpp geosph_warnings)
  if(GEOSPH_OPENMP)
    target_link_libraries(geosph_test_${plugin} PRIVATE OpenMP::OpenMP_CXX)
  endif()
endforeach()
add_library(geosph_test_not_a_plugin MODULE plugins/not_a_plugin.cpp)

geosph_tests(geosph_unit_tests unit
  test_kernel.cpp test_neighbours.cpp test_particles.cpp test_eos.cpp test_registry.cpp
  test_config.cpp test_outputs.cpp test_json.cpp test_walls.cpp test_soil_walls.cpp
  test_energy.cpp test_surface_traction.cpp test_reservoir.cpp test_outflow.cpp test_restart.cpp
  test_fault_injection.cpp test_compare.cpp test_linear_elastic.cpp test_drucker_prager.cpp
  test_plugins.cpp test_strength_reduction.cpp test_probes.cpp test_schedule.cpp
  test_integrator.cpp test_particle_changes.cpp test_seepage_coupling.cpp test_water_pairs.cpp
  test_density_gradient.cpp test_flow_net.cpp test_phreatic_line.cpp test_embankment.cpp
  test_seepage_failure.cpp test_pair_drag_solve.cpp test_retention.cpp test_richards.cpp
  test_results.cpp test_periodic.cpp test_rainfall_slope.cpp test_soil_phase.cpp
  test_exact_sum.cpp)
target_link_libraries(geosph_unit_tests PRIVATE ${VTK_LIBRARIES})  # test_outputs reads a frame back
# The plugins resolve Config and friends against the test executable.
set_target_properties(geosph_unit_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(geosph_unit_tests PRIVATE
  GEOSPH_BINARY="$<TARGET_FILE:geosph>" GEOSPH_BENCH_BINARY="$<TARGET_FILE:geosph-bench>"
  FAULT_INJECTION_LIBRARY="$<TARGET_FILE:geosph_fault_injection>"
  VON_MISES_PLUGIN="$<TARGET_FILE:geosph_test_von_mises>"
  POROSITY_POWER_LAW_PLUGIN="$<TARGET_FILE:geosph_test_porosity_power_law>"
  NOT_A_PLUGIN="$<TARGET_FILE:geosph_test_not_a_plugin>")
add_dependencies(geosph_unit_tests geosph geosph-bench geosph_fault_injection geosph_test_von_mises
  geosph_test_porosity_power_law geosph_test_not_a_plugin)

geosph_tests(geosph_verification_tests verification
  test_water_cases.cpp test_soil_cases.cpp test_seepage_cases.cpp test_immiscible.cpp)

if(GEOSPH_LONG_TESTS)
  geosph_tests(geosph_long_tests long test_long_cases.cpp)
endif()
