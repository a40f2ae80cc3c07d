# The clogbox command-line program. Every headless/*.cpp and headless/offscreen/*.cpp is compiled
# in, so the rendering commands (cmd_snapshot.cpp, cmd_figure1.cpp, offscreen/) join the program
# by existing; main.cpp adds their subcommands when CLOGBOX_HAS_SNAPSHOT / _FIGURE1 are defined.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

file(GLOB CLOGBOX_HEADLESS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/*.cpp)
add_executable(clogbox ${CLOGBOX_HEADLESS_SOURCES})
target_include_directories(clogbox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clogbox PRIVATE clogbox_engine CLI11::CLI11 nlohmann_json::nlohmann_json
                                      Threads::Threads)
if(TARGET clogbox_render)
  target_link_libraries(clogbox PRIVATE clogbox_render)
endif()
target_link_libraries(clogbox PRIVATE PkgConfig::OSMESA)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_snapshot.cpp)
  target_compile_definitions(clogbox PRIVATE CLOGBOX_HAS_SNAPSHOT=1)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_figure1.cpp)
  target_compile_definitions(clogbox PRIVATE CLOGBOX_HAS_FIGURE1=1)
endif()

install(TARGETS clogbox RUNTIME DESTINATION bin)
# The reproduce presets, where `clogbox reproduce --preset NAME` looks for an installed program.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/reproduce DESTINATION share/clogbox)
