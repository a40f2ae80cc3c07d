# The viewer's state logic, without a window: parameters -> configuration, validation messages,
# phase transitions, the runner thread, the statistics and plots it shows, camera and layout,
# the command line. (The windowed checks are viewer/screenshot_test.sh under xvfb-run.)
if(NOT TARGET clogbox_viewer_core)  # CLOGBOX_VIEWER=OFF: no viewer, nothing to test
  return()
endif()
file(GLOB CLOGBOX_VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(clogbox_viewer_tests ${CLOGBOX_VIEWER_TESTS})
target_link_libraries(clogbox_viewer_tests PRIVATE clogbox_viewer_core GTest::gtest_main)
target_include_directories(clogbox_viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
clogbox_add_gtests(clogbox_viewer_tests 300)

# The window itself, under a virtual X server, when one can be started here.
add_subdirectory(tools)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND CLOGBOX_VIEWER AND TARGET clogbox-viewer)
  add_test(NAME viewer_screenshot
           COMMAND ${PROJECT_SOURCE_DIR}/viewer/screenshot_test.sh $<TARGET_FILE:clogbox-viewer>
                   $<TARGET_FILE:clogbox_viewer_png_check>)
  # Labelled gui: the sanitizer build skips it (Mesa and X libraries are not instrumented).
  set_tests_properties(viewer_screenshot PROPERTIES TIMEOUT 300 LABELS gui)
  # Its --replay check makes a small batch with the clogbox program.
  set_tests_properties(viewer_screenshot PROPERTIES ENVIRONMENT "CLOGBOX=$<TARGET_FILE:clogbox>")
endif()
