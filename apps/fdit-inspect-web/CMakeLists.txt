# The inspector as one web page (FDIT_WEB; scripts/web.sh): fdit-inspect.html, the shell with
# the program inlined (WebAssembly included, -sSINGLE_FILE) and DejaVu embedded, so that the
# file opens offline from file:// with nothing beside it. Emscripten writes the program as
# JavaScript; the page around it is shell.html (Emscripten's own HTML output is not used).
set(fonts)
foreach(face DejaVuSans DejaVuSans-Bold DejaVuSans-Oblique DejaVuSansMono)
  find_file(FDIT_FONT_${face} ${face}.ttf PATHS /usr/share/fonts/truetype/dejavu
            NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)  # Debian: fonts-dejavu-core
  # (at the paths viz/fdit/viz/inspector/font_files_embedded.cpp looks in)
  list(APPEND fonts "SHELL:--embed-file ${FDIT_FONT_${face}}@/fonts/${face}.ttf")
endforeach()

add_executable(fdit-inspect-web main.cpp web_page.cpp)
target_link_libraries(fdit-inspect-web PRIVATE fdit::viz_inspector fdit::trace fdit::common
                                               nlohmann_json::nlohmann_json fdit_warnings)
# Only Emscripten's built-in ports (GLFW, WebGL): its downloadable ones cannot be fetched here.
target_link_options(fdit-inspect-web PRIVATE
  -fexceptions -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sSINGLE_FILE=1 -sENVIRONMENT=web
  -sEXPORTED_RUNTIME_METHODS=ccall,FS,UTF8ToString ${fonts})
set_target_properties(fdit-inspect-web PROPERTIES SUFFIX .js
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

set(page ${PROJECT_BINARY_DIR}/fdit-inspect.html)
add_custom_command(OUTPUT ${page}
  COMMAND ${CMAKE_COMMAND} -DSHELL=${CMAKE_CURRENT_SOURCE_DIR}/shell.html
          -DSCRIPT=$<TARGET_FILE:fdit-inspect-web> -DOUT=${page}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/inline_script.cmake
  DEPENDS fdit-inspect-web ${CMAKE_CURRENT_SOURCE_DIR}/shell.html
          ${CMAKE_CURRENT_SOURCE_DIR}/inline_script.cmake
  VERBATIM)
add_custom_target(fdit-inspect-page ALL DEPENDS ${page})
