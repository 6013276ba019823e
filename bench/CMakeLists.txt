# Benchmarks and hand-run checks: every bench/*.cc is one executable linked to the engine.
file(GLOB EW_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${EW_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ew_engine)
endforeach()
