# The ImGui application (one UI for all three runners) and the plot layer.
set(EW_IMGUI_BACKENDS ${IMGUI_SRC}/backends)

# Views of study types live in views/, one file each, and register themselves
# (views/study_view.h): the folder is globbed and the archive linked whole, as the engine's.
file(GLOB EW_UI_VIEWS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/views/*.cc)
add_library(ew_ui_lib STATIC app.cc app_habits.cc candidate_check.cc edit_history.cc figure_export.cc figure_view.cc
            help_window.cc job.cc layout.cc mode_shape_view.cc recent_projects.cc structure_editor.cc plot/plot.cc
            plot/plot_readout.cc
            platform_common.cc ${EW_UI_VIEWS}
            $<IF:$<BOOL:${EIGENWORK_WASM}>,platform_web.cc,platform_native.cc>)
# Browser input and the tests' view of the UI state (issue 14).
target_sources(ew_ui_lib PRIVATE wheel_input.cc ui_probes.cc widget_sizes.cc study_names.cc backend_note.cc)
target_include_directories(ew_ui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ew_ui_lib SYSTEM PRIVATE ${STB_INCLUDE_DIR} ${EW_IMGUI_BACKENDS})
target_link_libraries(ew_ui_lib PUBLIC ew_engine ew_imgui)
add_library(ew_ui INTERFACE)
target_link_libraries(ew_ui INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ew_ui_lib>")

if(EIGENWORK_WASM)
  # Browser: GLFW (emscripten's) + WebGL2 through the OpenGL3 backend in GLES3 mode.
  add_library(ew_imgui_backend STATIC ${EW_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
                                      ${EW_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  target_link_libraries(ew_imgui_backend PUBLIC ew_imgui)
  target_compile_options(ew_imgui_backend PUBLIC -sUSE_GLFW=3)
  return()
endif()

# Desktop: GLFW + OpenGL 3 with ImGui's own GL loader.
add_library(ew_imgui_backend_desktop STATIC ${EW_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
                                            ${EW_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_link_libraries(ew_imgui_backend_desktop PUBLIC ew_imgui PkgConfig::GLFW ${CMAKE_DL_LIBS})

# Headless: OSMesa. ImGui's loader dlopens libGL/glX, which fails under OSMesa, so the backend
# is compiled against OSMesa's GL symbols directly (TOOLCHAIN.md).
add_library(ew_imgui_backend_osmesa STATIC ${EW_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(ew_imgui_backend_osmesa PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GL_GLEXT_PROTOTYPES)
target_compile_options(ew_imgui_backend_osmesa PRIVATE "SHELL:-include GL/gl.h" "SHELL:-include GL/glext.h")
target_link_libraries(ew_imgui_backend_osmesa PUBLIC ew_imgui PkgConfig::OSMESA)

add_executable(eigenwork desktop_main.cc)
target_link_libraries(eigenwork PRIVATE ew_ui ew_imgui_backend_desktop OpenGL::GL)
target_compile_definitions(eigenwork PRIVATE EW_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
