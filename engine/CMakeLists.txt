# The simulation library. One idea per file in src/; the public API is include/clogbox/.
file(GLOB CLOGBOX_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/shapes/*.cpp)
add_library(clogbox_engine STATIC ${CLOGBOX_ENGINE_SOURCES})
target_include_directories(clogbox_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(clogbox_engine PUBLIC Threads::Threads PRIVATE box2d::box2d nlohmann_json::nlohmann_json)
