# The engine: pure C++20 on Eigen. No GL, no ImGui. Sub-folders are domains.
file(GLOB EW_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
add_library(ew_engine STATIC ${EW_ENGINE_SOURCES})
target_include_directories(ew_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ew_engine SYSTEM PUBLIC ${SPECTRA_INCLUDE_DIR})
target_link_libraries(ew_engine PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ew_nlopt)
target_compile_definitions(ew_engine PRIVATE EIGENWORK_VERSION="${PROJECT_VERSION}")
if(NOT EIGENWORK_WASM)
  target_link_libraries(ew_engine PUBLIC PkgConfig::IPOPT)
  target_compile_definitions(ew_engine PUBLIC EIGENWORK_HAVE_IPOPT=1)
endif()
# CSDP (SDP backend of engine/optim), natively from Debian, in WASM built by build-wasm-deps.sh.
target_link_libraries(ew_engine PUBLIC ew_csdp)
target_compile_definitions(ew_engine PUBLIC EIGENWORK_HAVE_CSDP=1)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev): an optional shift-invert factorization of
# engine/modal for comparison (LinearSolver::kCholmodSupernodal); native only, the WASM build
# has the engine's own supernodal Cholesky (engine/sparse) and Eigen's simplicial LDLT.
if(NOT EIGENWORK_WASM)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
  find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
  target_include_directories(ew_engine SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(ew_engine PUBLIC ${CHOLMOD_LIBRARY})
  target_compile_definitions(ew_engine PUBLIC EIGENWORK_HAVE_CHOLMOD=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ew_engine PRIVATE -Wall -Wextra -Wno-unused-parameter)
endif()
