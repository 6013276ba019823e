# The engine: pure C++20 on Eigen. No GL, no ImGui. Sub-folders are domains, each its own static
# library ew_<domain> that links only the domains below it (arrows point at dependencies):
#
#   core                      input errors, JSON readers, parallel-for, versions
#   sparse     → core         supernodal Cholesky, Matrix Market
#   structure  → sparse       lumped networks, beams, plane-strain meshes: M, K (C)
#   lti        → core         state-space models, frequency response, H∞, margins
#   optim      → core         one mathematical program, its backends and drivers
#   modal      → structure, lti, optim       eigenproblems, modal state-space models
#   mechanism  → core         flexible-link planar linkages: ERLS kinematics, frame elements,
#                             M, C, K linearized at equilibrium (thesis B §5.2, §6.3)
#   model      → modal, mechanism   a project's structural model and its analysis (matrices, bases)
#   pdss       → model        parameter-dependent state-space models
#   io         → model        project files (reading, writing, editing)
#   cso        → pdss, optim  controller-structure optimization, Pareto fronts
#   assign     → model, optim eigenstructure assignment by structural modification (thesis B
#                             ch. 2–3): specification, lifted homotopy, matching, reports
#   update     → model, optim  model updating from measured modal data (thesis B §5.4–5.5)
#   poles      → model, optim  receptance partial pole placement, LMI regions (thesis B ch. 6)
#   hybrid     → model, optim, lti, assign  hybrid (passive + active) eigenstructure assignment:
#                             allowable subspaces, rank minimization, second-order partial
#                             assignment (ch. 7); the passive design and Γ come from assign
#   piezo      → hybrid, poles   the piezo-actuated beam of ch. 8: model, added-mass design, modal
#                             Kalman observer, sampled closed loop
#   study      → cso, io, assign, update, poles, hybrid, piezo   study types, settings, results
#
# The ew_engine_domain(NAME DEPENDENCIES...) lines below are the graph. Dependencies are
# transitive (PUBLIC), so each domain sees everything below it. Every target has engine/ as its
# include root, so an #include of a higher domain would still compile; the test engine_layering
# (scripts/check-layering.sh) reads the graph from those lines, checks every #include of engine/
# against it and fails on a violation.
#
# Study types register themselves from their own files (study/registry.h), which nothing else
# references; a static archive would lose them at the link. So ew_study is linked whole through
# the target everything links, ew_engine (WHOLE_ARCHIVE: top-level CMakeLists.txt).
function(ew_engine_domain name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc)
  add_library(ew_${name} STATIC ${sources})
  target_include_directories(ew_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(dep ${ARGN})
    target_link_libraries(ew_${name} PUBLIC ew_${dep})
  endforeach()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(ew_${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  endif()
endfunction()

ew_engine_domain(core)
ew_engine_domain(sparse core)
ew_engine_domain(structure sparse)
ew_engine_domain(lti core)
ew_engine_domain(optim core)
ew_engine_domain(modal structure lti optim)
ew_engine_domain(mechanism core)
ew_engine_domain(model modal mechanism)
ew_engine_domain(pdss model)
ew_engine_domain(io model)
ew_engine_domain(cso pdss optim)
ew_engine_domain(assign structure modal model lti optim)
ew_engine_domain(update model optim)
ew_engine_domain(poles model optim)
ew_engine_domain(hybrid model optim lti assign)
ew_engine_domain(piezo hybrid poles)
ew_engine_domain(study cso io assign update poles hybrid piezo)

# Third-party libraries where they are used. core/versions.cc reports the versions of Eigen,
# Spectra, nlohmann_json, NLopt and Ipopt, so core sees their headers.
target_include_directories(ew_core SYSTEM PUBLIC ${SPECTRA_INCLUDE_DIR})
target_link_libraries(ew_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ew_nlopt)
target_compile_definitions(ew_core PRIVATE EIGENWORK_VERSION="${PROJECT_VERSION}")
if(NOT EIGENWORK_WASM)
  target_link_libraries(ew_core PUBLIC PkgConfig::IPOPT)
  target_compile_definitions(ew_core PUBLIC EIGENWORK_HAVE_IPOPT=1)
endif()
# Boost.Odeint (header-only, Debian libboost-dev): the stiff integrator of the isospectral flow
# (assign/rosenbrock_stepper.cc). That one file is C++17: Boost 1.74's uBLAS calls
# std::allocator::construct, removed in C++20. WASM: the headers come from EW_WASM_INCLUDE.
if(NOT EIGENWORK_WASM)
  find_path(BOOST_ODEINT_INCLUDE_DIR boost/numeric/odeint.hpp REQUIRED)
endif()
target_include_directories(ew_assign SYSTEM PRIVATE ${BOOST_ODEINT_INCLUDE_DIR})
set_source_files_properties(assign/rosenbrock_stepper.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
# CSDP (SDP backend of engine/optim), natively from Debian, in WASM built by build-wasm-deps.sh.
target_link_libraries(ew_optim PUBLIC ew_csdp)
target_compile_definitions(ew_optim PUBLIC EIGENWORK_HAVE_CSDP=1)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev): an optional shift-invert factorization of
# engine/modal for comparison (LinearSolver::kCholmodSupernodal); native only, the WASM build
# has the engine's own supernodal Cholesky (engine/sparse) and Eigen's simplicial LDLT.
if(NOT EIGENWORK_WASM)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
  find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
  target_include_directories(ew_modal SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(ew_modal PUBLIC ${CHOLMOD_LIBRARY})
  target_compile_definitions(ew_modal PUBLIC EIGENWORK_HAVE_CHOLMOD=1)
endif()

# The one target the UI, the runners, the tests and the benchmarks link.
add_library(ew_engine INTERFACE)
target_link_libraries(ew_engine INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ew_study>")
