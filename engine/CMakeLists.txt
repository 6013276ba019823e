# The engine: pure C++20 on Eigen. No GL, no ImGui. Sub-folders are domains.
#
# Study types register themselves from their own files (study/registry.h), which nothing else
# references; a static archive would lose them at the link. So the archive, ew_engine_lib, is
# linked whole through the target everything links, ew_engine (WHOLE_ARCHIVE: top-level
# CMakeLists.txt).
file(GLOB EW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
add_library(ew_engine_lib STATIC ${EW_ENGINE_SOURCES})
add_library(ew_engine INTERFACE)
target_link_libraries(ew_engine INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ew_engine_lib>")
target_include_directories(ew_engine_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ew_engine_lib SYSTEM PUBLIC ${SPECTRA_INCLUDE_DIR})
target_link_libraries(ew_engine_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ew_nlopt)
target_compile_definitions(ew_engine_lib PRIVATE EIGENWORK_VERSION="${PROJECT_VERSION}")
if(NOT EIGENWORK_WASM)
  target_link_libraries(ew_engine_lib PUBLIC PkgConfig::IPOPT)
  target_compile_definitions(ew_engine_lib PUBLIC EIGENWORK_HAVE_IPOPT=1)
endif()
# CSDP (SDP backend of engine/optim), natively from Debian, in WASM built by build-wasm-deps.sh.
target_link_libraries(ew_engine_lib PUBLIC ew_csdp)
target_compile_definitions(ew_engine_lib PUBLIC EIGENWORK_HAVE_CSDP=1)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev): an optional shift-invert factorization of
# engine/modal for comparison (LinearSolver::kCholmodSupernodal); native only, the WASM build
# has the engine's own supernodal Cholesky (engine/sparse) and Eigen's simplicial LDLT.
if(NOT EIGENWORK_WASM)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
  find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
  target_include_directories(ew_engine_lib SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(ew_engine_lib PUBLIC ${CHOLMOD_LIBRARY})
  target_compile_definitions(ew_engine_lib PUBLIC EIGENWORK_HAVE_CHOLMOD=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ew_engine_lib PRIVATE -Wall -Wextra -Wno-unused-parameter)
endif()
