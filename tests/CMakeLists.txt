find_package(GTest REQUIRED)
include(GoogleTest)

# Test sources are compiled at -O1 whatever the build type: they are scaffolding around the
# engine, which keeps the build's own optimisation, and GoogleTest's macros make -O3 code
# generation the larger part of the build's time (8.6 s against 6.0 s for one test file here).
add_compile_options(-O1)

# One test program per front of the code; one file per engine module inside it.
file(GLOB CLOGBOX_ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
add_executable(clogbox_engine_tests ${CLOGBOX_ENGINE_TESTS})
target_link_libraries(clogbox_engine_tests PRIVATE clogbox_engine box2d::box2d GTest::gtest_main)
# Unit tests reach the engine's internal modules (fill, arch) as well as its public API.
target_include_directories(clogbox_engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
# The shipped study files are parsed by a test.
target_compile_definitions(clogbox_engine_tests PRIVATE CLOGBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(clogbox_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

foreach(part render cli viewer fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
