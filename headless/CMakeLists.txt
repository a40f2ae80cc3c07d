# The clogbox command-line program: every headless/*.cpp, one file per subcommand (main.cpp lists
# them). The off-screen GL context (offscreen/) is the library clogbox_offscreen, shared with the
# render tests and benchmarks.
find_package(PkgConfig REQUIRED)

# Off-screen backends: EGL (Mesa's surfaceless platform) and OSMesa, each on by default when its
# development package is found; at least one is required.
pkg_check_modules(CLOGBOX_EGL_PC QUIET IMPORTED_TARGET egl)
pkg_check_modules(CLOGBOX_OPENGL_PC QUIET IMPORTED_TARGET opengl)
pkg_check_modules(CLOGBOX_OSMESA_PC QUIET IMPORTED_TARGET osmesa)
option(CLOGBOX_EGL "Off-screen rendering through EGL (surfaceless platform; Debian: libegl-dev)"
       ${CLOGBOX_EGL_PC_FOUND})  # opengl comes with libegl-dev (libglvnd)
option(CLOGBOX_OSMESA "Off-screen rendering through OSMesa (Debian: libosmesa6-dev)"
       ${CLOGBOX_OSMESA_PC_FOUND})
if(CLOGBOX_EGL AND NOT (CLOGBOX_EGL_PC_FOUND AND CLOGBOX_OPENGL_PC_FOUND))
  message(FATAL_ERROR "CLOGBOX_EGL is ON but pkg-config finds no egl and opengl (Debian: "
                      "apt-get install libegl-dev libegl-mesa0); or configure with -DCLOGBOX_EGL=OFF")
endif()
if(CLOGBOX_OSMESA AND NOT CLOGBOX_OSMESA_PC_FOUND)
  message(FATAL_ERROR "CLOGBOX_OSMESA is ON but pkg-config finds no osmesa (Debian: apt-get "
                      "install libosmesa6-dev); or configure with -DCLOGBOX_OSMESA=OFF")
endif()
if(NOT CLOGBOX_EGL AND NOT CLOGBOX_OSMESA)
  message(FATAL_ERROR "clogbox needs an off-screen GL backend: CLOGBOX_EGL (Debian: libegl-dev "
                      "libegl-mesa0) or CLOGBOX_OSMESA (Debian: libosmesa6-dev); both are OFF or "
                      "their packages are missing")
endif()
message(STATUS "clogbox off-screen backends: EGL ${CLOGBOX_EGL}, OSMesa ${CLOGBOX_OSMESA}")

file(GLOB CLOGBOX_OFFSCREEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/*.cpp)
if(NOT CLOGBOX_EGL)
  list(REMOVE_ITEM CLOGBOX_OFFSCREEN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/egl_context.cpp)
endif()
if(NOT CLOGBOX_OSMESA)
  list(REMOVE_ITEM CLOGBOX_OFFSCREEN_SOURCES
       ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/osmesa_context.cpp)
endif()
add_library(clogbox_offscreen STATIC ${CLOGBOX_OFFSCREEN_SOURCES})
target_include_directories(clogbox_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clogbox_offscreen PUBLIC clogbox_render)
# Link order matters with both: libOSMesa first, so the gl* entry points are Mesa's own (they
# reach OSMesa's contexts and Mesa's EGL ones alike); libOpenGL's (libglvnd) would not reach
# OSMesa's. With EGL alone, libOpenGL provides them for any EGL vendor.
if(CLOGBOX_OSMESA)
  target_compile_definitions(clogbox_offscreen PRIVATE CLOGBOX_HAS_OSMESA=1)
  target_link_libraries(clogbox_offscreen PUBLIC PkgConfig::CLOGBOX_OSMESA_PC)
endif()
if(CLOGBOX_EGL)
  target_compile_definitions(clogbox_offscreen PRIVATE CLOGBOX_HAS_EGL=1)
  target_link_libraries(clogbox_offscreen PUBLIC PkgConfig::CLOGBOX_EGL_PC)
  if(NOT CLOGBOX_OSMESA)
    target_link_libraries(clogbox_offscreen PUBLIC PkgConfig::CLOGBOX_OPENGL_PC)
  endif()
endif()

file(GLOB CLOGBOX_HEADLESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(clogbox ${CLOGBOX_HEADLESS_SOURCES})
target_include_directories(clogbox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clogbox PRIVATE clogbox_engine clogbox_flags CLI11::CLI11 nlohmann_json::nlohmann_json
                                      Threads::Threads)
target_link_libraries(clogbox PRIVATE clogbox_render clogbox_offscreen)

install(TARGETS clogbox RUNTIME DESTINATION bin)
# The reproduce presets, where `clogbox reproduce --preset NAME` looks for an installed program.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/reproduce DESTINATION share/clogbox)
