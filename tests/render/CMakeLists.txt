# Render tests: draw lists, scenes, cameras, images, the GL backend under OSMesa, and the PNGs the
# clogbox program writes. Every tests/render/test_*.cpp is included (the plot tests too).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLOGBOX_TEST_STB REQUIRED IMPORTED_TARGET stb)
# The SVG tests read the files back with a real XML parser (Debian: libxml2-dev).
pkg_check_modules(CLOGBOX_TEST_XML REQUIRED IMPORTED_TARGET libxml-2.0)

file(GLOB CLOGBOX_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The off-screen context is the headless program's (clogbox_offscreen, with the backends built).
add_executable(clogbox_render_tests ${CLOGBOX_RENDER_TESTS})
target_include_directories(clogbox_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                        ${PROJECT_SOURCE_DIR}/headless)
target_link_libraries(clogbox_render_tests PRIVATE clogbox_render clogbox_offscreen clogbox_engine
                                                   GTest::gtest_main PkgConfig::CLOGBOX_TEST_STB
                                                   PkgConfig::CLOGBOX_TEST_XML)
# The CLI tests run the real program on small silos.
target_compile_definitions(clogbox_render_tests PRIVATE CLOGBOX_EXE="$<TARGET_FILE:clogbox>")
add_dependencies(clogbox_render_tests clogbox)
clogbox_add_gtests(clogbox_render_tests 600 SHARED_FIXTURE FromCli)
