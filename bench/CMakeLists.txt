find_package(benchmark REQUIRED)
file(GLOB TRACS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tracs_microbench ${TRACS_BENCH_SOURCES})
target_link_libraries(tracs_microbench PRIVATE tracs::tracs benchmark::benchmark_main tracs_warnings)
target_compile_definitions(tracs_microbench PRIVATE
  TRACS_MOVINGAI_DIR="${PROJECT_SOURCE_DIR}/../shared/benchmarks/movingai")
