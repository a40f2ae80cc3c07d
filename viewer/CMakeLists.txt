# clogbox-viewer: GLFW window + Dear ImGui panels over the engine, drawing the silo with the shared
# render library. The state logic (parameters, session, runner, statistics, camera, command line)
# is a library free of GL/GLFW/ImGui so tests/viewer can check it without a window.
add_library(clogbox_viewer_core STATIC
  app.cpp
  avalanche_log.cpp
  layout.cpp
  options.cpp
  params.cpp
  replay_table.cpp
  session.cpp
  sim_runner.cpp
  stats_plots.cpp
  status.cpp
  view_control.cpp)
target_include_directories(clogbox_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clogbox_viewer_core PUBLIC clogbox_engine clogbox_flags clogbox_render CLI11::CLI11 Threads::Threads)

# Debian's libimgui.a holds every backend; only the GLFW and OpenGL2 objects get linked, and its
# font code calls the stb_truetype / stb_rect_pack of libstb (pkg-config imgui -> -lstb).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)

add_executable(clogbox-viewer
  main.cpp
  gl_callback.cpp
  panel_controls.cpp
  panel_params.cpp
  panel_replay.cpp
  panel_status.cpp
  window.cpp)
target_link_libraries(clogbox-viewer PRIVATE clogbox_viewer_core clogbox_render PkgConfig::IMGUI
                                             glfw OpenGL::GL ${CMAKE_DL_LIBS})
install(TARGETS clogbox-viewer RUNTIME DESTINATION bin)
