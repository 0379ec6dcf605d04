find_package(GTest REQUIRED)
include(GoogleTest)

function(geosph_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE geosph_case GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GEOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARGN}")
endfunction()
