# Fuzz tests of every parser of user input: the config-file reader, the journal reader and the
# command-line flags of both programs, each fed thousands of generated malformed inputs. In-process
# and seeded, so a run is reproducible and takes seconds (also under CLOGBOX_SANITIZE).
add_executable(clogbox_fuzz_tests test_fuzz_files.cpp test_fuzz_command_lines.cpp
                                  ${PROJECT_SOURCE_DIR}/headless/config_flags.cpp)
target_include_directories(clogbox_fuzz_tests PRIVATE ${PROJECT_SOURCE_DIR}/headless)
target_link_libraries(clogbox_fuzz_tests PRIVATE clogbox_engine clogbox_flags CLI11::CLI11 GTest::gtest_main)
if(TARGET clogbox_viewer_core)  # the viewer's command line too, when the viewer is built
  target_link_libraries(clogbox_fuzz_tests PRIVATE clogbox_viewer_core)
  target_compile_definitions(clogbox_fuzz_tests PRIVATE CLOGBOX_FUZZ_VIEWER=1)
endif()
clogbox_add_gtests(clogbox_fuzz_tests 120)
