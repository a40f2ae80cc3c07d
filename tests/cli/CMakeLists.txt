# Tests of the clogbox program itself: each runs the built binary (path compiled in) on tiny silos.
file(GLOB CLOGBOX_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(clogbox_cli_tests ${CLOGBOX_CLI_TESTS})
# The progress formatter is the program's own code: compiled in here to test it directly.
target_sources(clogbox_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/headless/progress.cpp)
target_include_directories(clogbox_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/headless)
target_link_libraries(clogbox_cli_tests PRIVATE clogbox_engine nlohmann_json::nlohmann_json
                                                GTest::gtest_main)
target_compile_definitions(clogbox_cli_tests PRIVATE CLOGBOX_BIN="$<TARGET_FILE:clogbox>")
add_dependencies(clogbox_cli_tests clogbox)
gtest_discover_tests(clogbox_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
