# Google Benchmark micro-benchmarks: every bench/*_bench.cpp is part of rastray_bench_micro.
file(GLOB MICRO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(MICRO_BENCH_SOURCES)
  add_executable(rastray_bench_micro ${MICRO_BENCH_SOURCES})
  target_link_libraries(rastray_bench_micro PRIVATE rastray_renderers benchmark::benchmark benchmark::benchmark_main)
endif()
