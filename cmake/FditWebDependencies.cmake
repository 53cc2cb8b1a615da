# The web build's dependencies (FDIT_WEB, configured by scripts/web.sh with Emscripten): the
# libraries that script compiled from Debian's source packages into FDIT_WEB_PREFIX, under the
# target names the desktop build gets from find_package and pkg-config, so every library's own
# CMakeLists.txt reads the same in both builds. Header-only ones come from the host's -dev
# packages (the same headers for any target).
set(FDIT_WEB_PREFIX "" CACHE PATH "Where scripts/web.sh installed the web build's libraries")
if(NOT EMSCRIPTEN OR NOT IS_DIRECTORY "${FDIT_WEB_PREFIX}/lib")
  message(FATAL_ERROR "FDIT_WEB is the Emscripten build of scripts/web.sh; run that script "
                      "(FDIT_WEB_PREFIX='${FDIT_WEB_PREFIX}')")
endif()

# fdit_web_library(<target> [LIBS <archives...>] [INCLUDES <dirs...>] [DEFINES <defs...>])
function(fdit_web_library target)
  cmake_parse_arguments(W "" "" "LIBS;INCLUDES;DEFINES;LINK" ${ARGN})
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  set(libs)
  foreach(lib IN LISTS W_LIBS)
    set(file ${FDIT_WEB_PREFIX}/lib/lib${lib}.a)
    if(NOT EXISTS ${file})
      message(FATAL_ERROR "fdit web: ${file} is missing; run scripts/web.sh")
    endif()
    list(APPEND libs ${file})
  endforeach()
  target_link_libraries(${target} INTERFACE ${libs} ${W_LINK})
  target_include_directories(${target} SYSTEM INTERFACE ${W_INCLUDES})
  target_compile_definitions(${target} INTERFACE ${W_DEFINES})
endfunction()

set(inc ${FDIT_WEB_PREFIX}/include)
fdit_web_library(yaml-cpp LIBS yaml-cpp INCLUDES ${inc})
fdit_web_library(zstd::libzstd_shared LIBS zstd INCLUDES ${inc})
fdit_web_library(PkgConfig::DEFLATE LIBS deflate INCLUDES ${inc})
# As Debian's imgui.pc: <imgui.h>, <backends/...>, and stb's headers (<stb_truetype.h>).
fdit_web_library(PkgConfig::IMGUI LIBS imgui stb INCLUDES ${inc}/imgui ${inc}/stb)
fdit_web_library(urdfdom::urdfdom_model LIBS urdfdom_model tinyxml console_bridge
                 INCLUDES ${inc} DEFINES TIXML_USE_STL)
fdit_web_library(PkgConfig::TINYXML LIBS tinyxml INCLUDES ${inc} DEFINES TIXML_USE_STL)
fdit_web_library(fcl LIBS fcl ccd INCLUDES ${inc} /usr/include/eigen3)

find_path(FDIT_EIGEN_INCLUDE signature_of_eigen3_matrix_library PATHS /usr/include/eigen3
          NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_path(FDIT_JSON_INCLUDE nlohmann/json.hpp PATHS /usr/include NO_DEFAULT_PATH
          NO_CMAKE_FIND_ROOT_PATH REQUIRED)
# nlohmann's headers sit in /usr/include beside the host's C library: a folder of their own
# keeps the host's headers out of the Emscripten compile.
set(json_root ${CMAKE_BINARY_DIR}/host-headers/json)
file(MAKE_DIRECTORY ${json_root})
file(CREATE_LINK ${FDIT_JSON_INCLUDE}/nlohmann ${json_root}/nlohmann SYMBOLIC)
fdit_web_library(Eigen3::Eigen INCLUDES ${FDIT_EIGEN_INCLUDE})
fdit_web_library(nlohmann_json::nlohmann_json INCLUDES ${json_root})
# No threads in the page (nothing there writes a trace); the trace library's writer still
# compiles.
add_library(Threads::Threads INTERFACE IMPORTED GLOBAL)
