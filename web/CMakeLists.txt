# Browser workbench: build/web/{index.html, eigenwork.js, eigenwork.wasm, eigenwork.data}.
set(EW_WEB_OUT ${CMAKE_SOURCE_DIR}/build/web)
add_executable(eigenwork_web main.cc)
set_target_properties(eigenwork_web PROPERTIES OUTPUT_NAME eigenwork SUFFIX ".js"
                      RUNTIME_OUTPUT_DIRECTORY ${EW_WEB_OUT})
target_link_libraries(eigenwork_web PRIVATE ew_ui ew_imgui_backend)
target_link_options(eigenwork_web PRIVATE
  -sUSE_GLFW=3 -sUSE_WEBGL2=1 -sFULL_ES3=1 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sTOTAL_STACK=1048576
  "-sEXPORTED_FUNCTIONS=_main,_ew_open_text,_ew_open_example,_ew_status"
  "-sEXPORTED_RUNTIME_METHODS=ccall,cwrap"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets@/assets")
# The page's data file packs assets/ and the shell is copied after the link: relink when one of
# them changes (and only then).
file(GLOB_RECURSE EW_WEB_ASSETS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/*)
set_property(TARGET eigenwork_web PROPERTY LINK_DEPENDS ${EW_WEB_ASSETS}
             ${CMAKE_CURRENT_SOURCE_DIR}/shell.html)
add_custom_command(TARGET eigenwork_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/shell.html ${EW_WEB_OUT}/index.html)
