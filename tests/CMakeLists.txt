# Engine tests (GoogleTest through CTest). The same engine tests also build to WASM and run under
# node (ctest in build/wasm). UI/headless tests are native only.
file(GLOB EW_ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cc)

# The source tree's path, compiled into one file (support/paths.h says why).
add_library(ew_test_paths STATIC support/paths.cc)
target_include_directories(ew_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ew_test_paths PRIVATE EW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The engine's layering: every #include of engine/ against the graph of engine/CMakeLists.txt.
add_test(NAME engine_layering COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-layering.sh ${CMAKE_SOURCE_DIR})

if(EIGENWORK_WASM)
  # GoogleTest from Debian's source tree, compiled with emcc.
  set(GTEST_SRC /usr/src/googletest/googletest)
  add_library(ew_gtest STATIC ${GTEST_SRC}/src/gtest-all.cc ${GTEST_SRC}/src/gtest_main.cc)
  target_include_directories(ew_gtest SYSTEM PUBLIC ${GTEST_SRC}/include PRIVATE ${GTEST_SRC})
  target_compile_options(ew_gtest PRIVATE -fexceptions)
  target_link_options(ew_gtest PUBLIC -fexceptions)
  add_executable(engine_tests_wasm ${EW_ENGINE_TESTS})
  target_compile_options(engine_tests_wasm PRIVATE -fexceptions)
  target_link_libraries(engine_tests_wasm PRIVATE ew_engine ew_gtest ew_test_paths)
  target_link_options(engine_tests_wasm PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1)
  add_test(NAME engine_tests_wasm
           COMMAND node --no-experimental-fetch ${CMAKE_BINARY_DIR}/bin/engine_tests_wasm.js)
  return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(engine_tests ${EW_ENGINE_TESTS})
target_link_libraries(engine_tests PRIVATE ew_engine ew_test_paths GTest::gtest GTest::gtest_main)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)

# `make docs`: the settings reference of docs/schema.md, generated from the engine's schemas.
add_executable(ew_update_docs support/update_docs.cc)
target_link_libraries(ew_update_docs PRIVATE ew_engine)

file(GLOB EW_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/headless/*_test.cc)
if(EW_UI_TESTS AND EIGENWORK_BUILD_UI)
  add_executable(headless_tests ${EW_UI_TESTS} support/headless_bin.cc)
  target_link_libraries(headless_tests PRIVATE ew_headless_lib ew_test_paths GTest::gtest GTest::gtest_main)
  set_source_files_properties(support/headless_bin.cc PROPERTIES
                              COMPILE_DEFINITIONS EW_HEADLESS_BIN="$<TARGET_FILE:eigenwork-headless>")
  add_dependencies(headless_tests eigenwork-headless)
  gtest_discover_tests(headless_tests DISCOVERY_TIMEOUT 60)
endif()
