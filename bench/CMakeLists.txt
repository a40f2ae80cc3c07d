# Benchmarks (Google Benchmark): speed is measured here, never in timed unit tests.
find_package(benchmark REQUIRED)

add_executable(clogbox_bench_engine bench_engine.cpp)
target_link_libraries(clogbox_bench_engine PRIVATE clogbox_engine box2d::box2d benchmark::benchmark)

add_executable(clogbox_bench_render bench_render.cpp)
target_link_libraries(clogbox_bench_render PRIVATE clogbox_render clogbox_offscreen clogbox_engine benchmark::benchmark)

# Settle once, discharge many (issue 5): cost per avalanche of a sweep reusing each packing.
add_executable(clogbox_bench_settle_once bench_settle_once.cpp)
target_link_libraries(clogbox_bench_settle_once PRIVATE clogbox_engine benchmark::benchmark)

# The allocator policy (clogbox/memory.h): glibc's default thresholds against the engine's.
add_executable(clogbox_bench_memory bench_memory.cpp)
target_link_libraries(clogbox_bench_memory PRIVATE clogbox_engine benchmark::benchmark)

# Not a benchmark: how deep the silo's contacts are after each step, where Box2D 2.1's position
# solver tolerance and 2.4's could part (docs/fidelity.md).
add_executable(clogbox_probe_position_exit probe_position_exit.cpp)
target_link_libraries(clogbox_probe_position_exit PRIVATE clogbox_engine box2d::box2d)
# It reads the world with the engine's own measure of the deepest solved contact (engine/src).
target_include_directories(clogbox_probe_position_exit PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
