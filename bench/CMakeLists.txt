find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(girdle_bench ${BENCH_SOURCES})
target_link_libraries(girdle_bench PRIVATE girdle_lib benchmark::benchmark benchmark::benchmark_main)
