# clogbox_flags: the engine's configuration field table as CLI11 flags (--config FILE plus one flag
# per Config field), shared by the clogbox program and the viewer so both take the same flags with
# the same parsing and the same error messages. The engine itself knows nothing of CLI11.
add_library(clogbox_flags STATIC src/config_flags.cpp)
target_include_directories(clogbox_flags PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(clogbox_flags PUBLIC clogbox_engine CLI11::CLI11)
