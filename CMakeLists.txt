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

# Downloaded source packages and the WASM dependency builds live outside the clone, shared by every
# clone of the machine (scripts/cache-dir.sh picks the same folder; the Makefile passes it).
if(DEFINED ENV{EIGENWORK_CACHE})
  set(EW_DEFAULT_CACHE "$ENV{EIGENWORK_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(EW_DEFAULT_CACHE "$ENV{XDG_CACHE_HOME}/eigenwork")
else()
  set(EW_DEFAULT_CACHE "$ENV{HOME}/.cache/eigenwork")
endif()
set(EIGENWORK_CACHE "${EW_DEFAULT_CACHE}" CACHE PATH "Downloaded sources and WASM builds")
set(IMGUI_SRC "${EIGENWORK_CACHE}/src/imgui" CACHE PATH "Dear ImGui sources (Debian source package)")

option(EIGENWORK_BUILD_TESTS "Build the tests" ON)
option(EIGENWORK_BUILD_BENCH "Build the benchmarks" ON)
option(EIGENWORK_BUILD_UI "Build the ImGui UI and its runners (OFF: engine and engine tests only)" ON)

if(EMSCRIPTEN)
  set(EIGENWORK_WASM ON)
  # The engine reports bad input with exceptions (ew::InputError): they must work in WASM too.
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
  # Shared-memory threads: the browser workbench runs studies off the main thread and sweeps on
  # several workers (the page is cross-origin isolated, web/serve.py). A pool of 4 workers is
  # started with the module so that std::thread starts without waiting for the event loop.
  # core/parallel.h caps its threads at the pool: a thread beyond it waits for a worker that only
  # the main thread's event loop can start, and a main thread that joins never gets there.
  set(EW_WASM_THREAD_POOL 4)
  add_compile_options(-pthread)
  add_compile_definitions(EW_WASM_THREAD_POOL=${EW_WASM_THREAD_POOL})
  add_link_options(-pthread -sPTHREAD_POOL_SIZE=${EW_WASM_THREAD_POOL})
else()
  set(EIGENWORK_WASM OFF)
endif()

if(EIGENWORK_WASM)
  # Header-only Debian packages used by the WASM build. /usr/include itself must not be on the
  # include path (it would shadow emscripten's libc headers), so each library gets a folder of
  # its own with a link to the Debian headers.
  set(EW_WASM_INCLUDE ${CMAKE_BINARY_DIR}/debian-headers)
  file(MAKE_DIRECTORY ${EW_WASM_INCLUDE})
  foreach(dir nlohmann Spectra boost)
    if(NOT EXISTS ${EW_WASM_INCLUDE}/${dir})
      file(CREATE_LINK /usr/include/${dir} ${EW_WASM_INCLUDE}/${dir} SYMBOLIC)
    endif()
  endforeach()
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${EW_WASM_INCLUDE})
  set(SPECTRA_INCLUDE_DIR ${EW_WASM_INCLUDE})
  set(BOOST_ODEINT_INCLUDE_DIR ${EW_WASM_INCLUDE})
  set(STB_INCLUDE_DIR /usr/include/stb)
else()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

include(cmake/Dependencies.cmake)

# The engine's archive is linked whole (engine/CMakeLists.txt says why). CMake knows the
# WHOLE_ARCHIVE feature for GNU ld and lld on Linux, not for Emscripten's wasm-ld, which takes the
# same flags. Set here so that every directory's link sees it.
if(EIGENWORK_WASM AND NOT CMAKE_CXX_LINK_LIBRARY_USING_WHOLE_ARCHIVE_SUPPORTED)
  set(CMAKE_CXX_LINK_LIBRARY_USING_WHOLE_ARCHIVE
      "LINKER:--whole-archive" "<LINK_ITEM>" "LINKER:--no-whole-archive")
  set(CMAKE_CXX_LINK_LIBRARY_USING_WHOLE_ARCHIVE_SUPPORTED TRUE)
endif()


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
if(EIGENWORK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
