# Tests of the clogbox program itself: each runs the built binary (path compiled in) on tiny silos.
file(GLOB CLOGBOX_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(clogbox_cli_tests ${CLOGBOX_CLI_TESTS})
# The progress formatter is the program's own code: compiled in here to test it directly.
target_sources(clogbox_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/headless/progress.cpp)
target_include_directories(clogbox_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/headless)
target_link_libraries(clogbox_cli_tests PRIVATE clogbox_engine nlohmann_json::nlohmann_json
                                                GTest::gtest_main)
target_compile_definitions(clogbox_cli_tests PRIVATE CLOGBOX_BIN="$<TARGET_FILE:clogbox>"
                                                   CLOGBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(clogbox_cli_tests clogbox)
clogbox_add_gtests(clogbox_cli_tests 300 SHARED_FIXTURE CliPrecision CliBatch Reproduce Compare
                                                CliStudy CliStudyShards CliStudyPlan)

# State dumps read back with VTK itself (tests/cli/test_vtk_dump.py). python3-vtk9 is a package of
# Debian's own Python, so /usr/bin/python3 comes first: another python3 earlier on PATH (pyenv's,
# a virtualenv's) would not see it. Exit 77 (VTK not importable) is reported as skipped.
find_program(CLOGBOX_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(CLOGBOX_DEBIAN_PYTHON python3)
if(CLOGBOX_DEBIAN_PYTHON)
  add_test(NAME cli_vtk_dump
           COMMAND ${CLOGBOX_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_vtk_dump.py
                   $<TARGET_FILE:clogbox> ${CMAKE_CURRENT_BINARY_DIR}/vtk_dump_test)
  set_tests_properties(cli_vtk_dump PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# docs/fidelity.md's and the README's sentences on the confirmation's restitution arm quote its
# committed tables (runs so far, J_N, paired shifts, what is resolved); the script's --check fails,
# naming the passage, when one of them no longer says what the tables give.
find_program(CLOGBOX_PYTHON3 python3)
if(CLOGBOX_PYTHON3)
  add_test(NAME FidelityProse.TheRestitutionArmSentencesQuoteTheCommittedTables
           COMMAND ${CLOGBOX_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/refresh-fidelity-prose.py --check)
  # The script itself: a changed table is reported, a sentence the numbers no longer support
  # stops it (naming the claim) and nothing is written.
  add_test(NAME FidelityProse.TheScriptReportsStaleNumbersAndStopsAtUnsupportedClaims
           COMMAND ${CLOGBOX_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_fidelity_prose.py
                   ${PROJECT_SOURCE_DIR})
  # Landing a resumed study's journals: only grown journals land, all sweeps or none.
  add_test(NAME StudyJournals.LandOnlyWhenTheyGrewAndAllOrNone
           COMMAND ${CLOGBOX_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_land_study_journals.py
                   ${PROJECT_SOURCE_DIR})
endif()
