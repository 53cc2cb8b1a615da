# The inspector as one web page (FDIT_WEB; scripts/web.sh): fdit-inspect.html, the shell with
# the program inlined (WebAssembly included, -sSINGLE_FILE) and DejaVu embedded, so that the
# file opens offline from file:// with nothing beside it. Emscripten writes the program as
# JavaScript; the page around it is shell.html (Emscripten's own HTML output is not used).
# The fonts are cut to the glyphs the inspector loads (fonttools' pyftsubset; 40 KB a face
# instead of 700): the ranges are read from kGlyphs in inspector_fonts.cpp, so there is one list.
find_program(FDIT_PYFTSUBSET pyftsubset NO_CMAKE_FIND_ROOT_PATH REQUIRED)  # Debian: fonttools
set(glyph_source ${PROJECT_SOURCE_DIR}/viz/fdit/viz/inspector/inspector_fonts.cpp)
file(READ ${glyph_source} text)
if(NOT text MATCHES "kGlyphs\\[\\] = {([^}]*)}")
  message(FATAL_ERROR "no kGlyphs[] = {...} in ${glyph_source}")
endif()
string(REGEX REPLACE "[ \t\r\n]" "" glyphs "${CMAKE_MATCH_1}")
string(REPLACE "," ";" glyphs "${glyphs}")
list(POP_BACK glyphs)  # the terminating 0
set(unicodes)
while(glyphs)
  list(POP_FRONT glyphs first last)
  string(REPLACE "0x" "" first ${first})
  string(REPLACE "0x" "" last ${last})
  list(APPEND unicodes "U+${first}-${last}")
endwhile()
string(REPLACE ";" "," unicodes "${unicodes}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${glyph_source})

set(fonts)
set(font_files)
foreach(face DejaVuSans DejaVuSans-Bold DejaVuSans-Oblique DejaVuSansMono)
  find_file(FDIT_FONT_${face} ${face}.ttf PATHS /usr/share/fonts/truetype/dejavu
            NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)  # Debian: fonts-dejavu-core
  set(cut ${CMAKE_CURRENT_BINARY_DIR}/fonts/${face}.ttf)
  add_custom_command(OUTPUT ${cut}
    COMMAND ${FDIT_PYFTSUBSET} ${FDIT_FONT_${face}} --unicodes=${unicodes} --layout-features=
            --no-hinting --output-file=${cut}
    DEPENDS ${FDIT_FONT_${face}} VERBATIM)
  list(APPEND font_files ${cut})
  # (at the paths viz/fdit/viz/inspector/font_files_embedded.cpp looks in)
  list(APPEND fonts "SHELL:--embed-file ${cut}@/fonts/${face}.ttf")
endforeach()
add_custom_target(fdit-inspect-fonts DEPENDS ${font_files})

add_executable(fdit-inspect-web main.cpp web_page.cpp)
target_link_libraries(fdit-inspect-web PRIVATE fdit::viz_inspector fdit::trace fdit::common
                                               nlohmann_json::nlohmann_json fdit_warnings)
# Only Emscripten's built-in ports (GLFW, WebGL): its downloadable ones cannot be fetched here.
target_link_options(fdit-inspect-web PRIVATE
  -fexceptions -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=8MB -sMAXIMUM_MEMORY=2GB -sTOTAL_STACK=1MB
  -sSINGLE_FILE=1 -sENVIRONMENT=web
  -sEXPORTED_RUNTIME_METHODS=ccall,FS,UTF8ToString ${fonts})
set_target_properties(fdit-inspect-web PROPERTIES SUFFIX .js LINK_DEPENDS "${font_files}"
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(fdit-inspect-web fdit-inspect-fonts)

set(page ${PROJECT_BINARY_DIR}/fdit-inspect.html)
add_custom_command(OUTPUT ${page}
  COMMAND ${CMAKE_COMMAND} -DSHELL=${CMAKE_CURRENT_SOURCE_DIR}/shell.html
          -DSCRIPT=$<TARGET_FILE:fdit-inspect-web> -DOUT=${page}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/inline_script.cmake
  DEPENDS fdit-inspect-web ${CMAKE_CURRENT_SOURCE_DIR}/shell.html
          ${CMAKE_CURRENT_SOURCE_DIR}/inline_script.cmake
  VERBATIM)
add_custom_target(fdit-inspect-page ALL DEPENDS ${page})
