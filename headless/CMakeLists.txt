# Headless runner: CLI + OSMesa offscreen renderer of the same UI code.
add_library(ew_headless_lib STATIC renderer.cc)
target_include_directories(ew_headless_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ew_headless_lib PUBLIC ew_ui ew_imgui_backend_osmesa PkgConfig::OSMESA)
target_compile_definitions(ew_headless_lib PUBLIC GL_GLEXT_PROTOTYPES)

add_executable(eigenwork-headless main.cc)
target_link_libraries(eigenwork-headless PRIVATE ew_headless_lib)
target_compile_definitions(eigenwork-headless PRIVATE EW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
