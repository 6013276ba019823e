# Benchmarks.
#   *_bench.cc   Google Benchmark targets, native only (make bench prints medians and ratios).
#   *_cross.cc   programs built natively and to WASM on bench/cross_timing.h; make bench runs both
#                and prints the WASM/native ratio (and the ratio to reference tools they time).
#   *_timing.cc  timed command-line runs with a main of their own (hand-run checks, large models).
# The source tree's path, compiled into one file (tests/support/paths.h says why).
add_library(ew_bench_paths STATIC ${CMAKE_SOURCE_DIR}/tests/support/paths.cc)
target_include_directories(ew_bench_paths PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(ew_bench_paths PRIVATE EW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
file(GLOB EW_CROSS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cross.cc)
foreach(src ${EW_CROSS_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ew_engine ew_bench_paths)
  if(EIGENWORK_WASM)
    target_link_options(${name} PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
  endif()
endforeach()
if(EIGENWORK_WASM)
  return()
endif()

find_package(benchmark REQUIRED)
file(GLOB EW_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${EW_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ew_engine ew_bench_paths benchmark::benchmark
                        benchmark::benchmark_main)
endforeach()
file(GLOB EW_TIMING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_timing.cc)
foreach(src ${EW_TIMING_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ew_engine)
endforeach()
