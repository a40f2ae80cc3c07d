# clogbox_render: drawing shared by the viewer and the headless program. Pure C++ scene and plot
# code plus an OpenGL 1.1 backend. It links no GL library: each executable links its own (libGL for
# the viewer, libOSMesa for the headless program and the tests), and the GL headers are header-only.
file(GLOB CLOGBOX_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(clogbox_render STATIC ${CLOGBOX_RENDER_SOURCES})
target_include_directories(clogbox_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLOGBOX_STB REQUIRED IMPORTED_TARGET stb)  # Debian's libstb: headers + implementations
target_link_libraries(clogbox_render PUBLIC clogbox_engine PRIVATE PkgConfig::CLOGBOX_STB)
