cmake_minimum_required(VERSION 3.22)
project(clogbox VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the simulation is the product, and it is slow without optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CLOGBOX_VIEWER "Build the GLFW + Dear ImGui viewer" ON)
option(CLOGBOX_TESTS "Build the GoogleTest suite" ON)
option(CLOGBOX_BENCH "Build the Google Benchmark programs" ON)
option(CLOGBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra)
if(CLOGBOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_compile_definitions(CLOGBOX_VERSION="${PROJECT_VERSION}"
                        CLOGBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(engine)         # the simulation library: no windows, no GL
add_subdirectory(engine/render)  # drawing shared by the viewer and the headless program
add_subdirectory(engine/flags)   # the configuration flags shared by the viewer and the headless program
add_subdirectory(headless)       # the clogbox command-line program (EGL and/or OSMesa)
if(CLOGBOX_VIEWER)
  add_subdirectory(viewer)
endif()
if(CLOGBOX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CLOGBOX_BENCH)
  add_subdirectory(bench)
endif()
