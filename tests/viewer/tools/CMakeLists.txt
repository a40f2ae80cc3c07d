# Decodes and checks the viewer's screenshots for screenshot_test.sh.
add_executable(clogbox_viewer_png_check png_check.cpp)
target_link_libraries(clogbox_viewer_png_check PRIVATE clogbox_viewer_core clogbox_render)
