cmake_minimum_required(VERSION 3.20)
project(eigenwork VERSION 0.1.0 LANGUAGES C CXX)

# One engine (no GL), one ImGui UI, three runners: desktop (GLFW + OpenGL 3), browser
# (Emscripten + WebGL2) and headless (OSMesa). The same tree builds natively and with emcmake.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(EIGENWORK_CACHE "${CMAKE_SOURCE_DIR}/.cache" CACHE PATH "Downloaded sources and WASM builds")
set(IMGUI_SRC "${EIGENWORK_CACHE}/src/imgui" CACHE PATH "Dear ImGui sources (Debian source package)")

option(EIGENWORK_BUILD_TESTS "Build the tests" ON)
option(EIGENWORK_BUILD_BENCH "Build the benchmarks" ON)
option(EIGENWORK_BUILD_UI "Build the ImGui UI and its runners (OFF: engine and engine tests only)" ON)

if(EMSCRIPTEN)
  set(EIGENWORK_WASM ON)
else()
  set(EIGENWORK_WASM OFF)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

include(cmake/Dependencies.cmake)


add_subdirectory(engine)
if(EIGENWORK_BUILD_UI)
  add_subdirectory(ui)
  if(EIGENWORK_WASM)
    add_subdirectory(web)
  else()
    add_subdirectory(headless)
  endif()
endif()

if(EIGENWORK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EIGENWORK_BUILD_BENCH AND NOT EIGENWORK_WASM)
  add_subdirectory(bench)
endif()
