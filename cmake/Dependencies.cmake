# Third-party libraries, all from Debian packages (native) or built from Debian source packages
# into EIGENWORK_CACHE (WASM; scripts/build-wasm-deps.sh). Nothing third-party lives in the repository.

if(EIGENWORK_WASM)
  set(EIGENWORK_WASM_PREFIX "${EIGENWORK_CACHE}/wasm/prefix")
  add_library(ew_nlopt STATIC IMPORTED GLOBAL)
  set_target_properties(ew_nlopt PROPERTIES
    IMPORTED_LOCATION "${EIGENWORK_WASM_PREFIX}/lib/libnlopt.a"
    INTERFACE_INCLUDE_DIRECTORIES "${EIGENWORK_WASM_PREFIX}/include")
  if(NOT EXISTS "${EIGENWORK_WASM_PREFIX}/lib/libnlopt.a")
    message(FATAL_ERROR "NLopt for WASM is missing: run scripts/build-wasm-deps.sh (make web does)")
  endif()
  # CSDP on Eigen's BLAS and LAPACK (scripts/build-wasm-deps.sh says how and why). Link order:
  # libsdp.a (with its BLAS bridge) needs libeigen_lapack.a, which needs libeigen_blas.a.
  add_library(ew_csdp INTERFACE)
  foreach(lib sdp eigen_lapack eigen_blas)
    if(NOT EXISTS "${EIGENWORK_WASM_PREFIX}/lib/lib${lib}.a")
      message(FATAL_ERROR "lib${lib}.a for WASM is missing: run scripts/build-wasm-deps.sh (make web does)")
    endif()
    add_library(ew_wasm_${lib} STATIC IMPORTED GLOBAL)
    set_target_properties(ew_wasm_${lib} PROPERTIES
      IMPORTED_LOCATION "${EIGENWORK_WASM_PREFIX}/lib/lib${lib}.a")
    target_link_libraries(ew_csdp INTERFACE ew_wasm_${lib})
  endforeach()
  target_include_directories(ew_csdp SYSTEM INTERFACE "${EIGENWORK_WASM_PREFIX}/include")
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_package(OpenGL REQUIRED)
  add_library(ew_nlopt INTERFACE)
  target_link_libraries(ew_nlopt INTERFACE PkgConfig::NLOPT)
  # CSDP from Debian's libsdp-dev, on Debian's reference LAPACK and BLAS.
  find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
  find_library(CSDP_LIBRARY sdp REQUIRED)
  find_library(CSDP_LAPACK_LIBRARY lapack REQUIRED)
  find_library(CSDP_BLAS_LIBRARY blas REQUIRED)
  add_library(ew_csdp INTERFACE)
  target_include_directories(ew_csdp SYSTEM INTERFACE ${CSDP_INCLUDE_DIR})
  target_link_libraries(ew_csdp INTERFACE ${CSDP_LIBRARY} ${CSDP_LAPACK_LIBRARY} ${CSDP_BLAS_LIBRARY})
endif()

# Spectra and stb are header-only Debian packages (WASM: set in the top-level CMakeLists).
if(NOT EIGENWORK_WASM)
  find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATHS /usr/include/stb REQUIRED)
endif()

# Dear ImGui core from the Debian source package (the binary package lacks the sources the WASM
# build needs; one version everywhere keeps the three runners identical).
if(NOT EIGENWORK_BUILD_UI)
  return()
endif()
if(NOT EXISTS "${IMGUI_SRC}/imgui.cpp")
  message(FATAL_ERROR "Dear ImGui sources not found in ${IMGUI_SRC}: run scripts/install-deps.sh")
endif()
add_library(ew_imgui STATIC
  ${IMGUI_SRC}/imgui.cpp ${IMGUI_SRC}/imgui_draw.cpp ${IMGUI_SRC}/imgui_tables.cpp
  ${IMGUI_SRC}/imgui_widgets.cpp ${IMGUI_SRC}/imgui_demo.cpp
  ${IMGUI_SRC}/misc/cpp/imgui_stdlib.cpp)
target_include_directories(ew_imgui SYSTEM PUBLIC ${IMGUI_SRC} ${IMGUI_SRC}/backends ${IMGUI_SRC}/misc/cpp)
target_compile_definitions(ew_imgui PUBLIC IMGUI_DISABLE_OBSOLETE_FUNCTIONS)
