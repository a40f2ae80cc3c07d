find_package(GTest REQUIRED)
include(GoogleTest)

# Test sources are compiled at -O1 whatever the build type: they are scaffolding around the
# engine, which keeps the build's own optimisation, and GoogleTest's macros make -O3 code
# generation the larger part of the build's time (8.6 s against 6.0 s for one test file here).
# Under the sanitizers -Og: instrumented, GoogleTest's macros cost twice as much to optimise at
# -O1 (28.7 s against 14.1 s for tests/cli/test_reproduce.cpp), while without them -O1 and -Og
# take the same time.
if(CLOGBOX_SANITIZE)
  add_compile_options(-Og)
else()
  add_compile_options(-O1)
endif()

# gtest_discover_tests (one ctest per test, each in its own process), except that each suite named
# after SHARED_FIXTURE runs as a single ctest: those suites build an expensive input once in
# SetUpTestSuite (a reference batch, a sweep of runs) that one process per test would rebuild for
# every test of the suite; CliPrecision alone spent 60 s of test time rebuilding its reference.
# A filter that selects nothing must not pass silently, hence the FAIL_REGULAR_EXPRESSION.
function(clogbox_add_gtests target timeout)
  cmake_parse_arguments(ARG "" "" "SHARED_FIXTURE" ${ARGN})
  set(filter "*")
  if(ARG_SHARED_FIXTURE)
    list(TRANSFORM ARG_SHARED_FIXTURE APPEND ".*" OUTPUT_VARIABLE patterns)
    list(JOIN patterns ":" joined)
    set(filter "-${joined}")
    foreach(suite IN LISTS ARG_SHARED_FIXTURE)
      add_test(NAME ${suite} COMMAND ${target} --gtest_filter=${suite}.*)
      set_tests_properties(${suite} PROPERTIES TIMEOUT ${timeout}
                                               FAIL_REGULAR_EXPRESSION "PASSED  \\] 0 tests")
    endforeach()
  endif()
  gtest_discover_tests(${target} TEST_FILTER ${filter} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${timeout})
endfunction()

# One test program per front of the code; one file per engine module inside it.
file(GLOB CLOGBOX_ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
add_executable(clogbox_engine_tests ${CLOGBOX_ENGINE_TESTS})
target_link_libraries(clogbox_engine_tests PRIVATE clogbox_engine box2d::box2d GTest::gtest_main)
# Unit tests reach the engine's internal modules (fill, arch) as well as its public API.
target_include_directories(clogbox_engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
# The shipped study files are parsed by a test.
target_compile_definitions(clogbox_engine_tests PRIVATE CLOGBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
clogbox_add_gtests(clogbox_engine_tests 600 SHARED_FIXTURE Quiescence)

add_subdirectory(render)  # draw lists, scenes, the GL backends, the PNG/SVG/movie commands
add_subdirectory(cli)     # the clogbox program run on small silos
add_subdirectory(viewer)  # the viewer's state logic (returns at once without the viewer)
add_subdirectory(fuzz)    # every parser of user input
