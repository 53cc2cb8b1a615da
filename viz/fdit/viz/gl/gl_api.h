#pragma once

// The one place the GL headers are chosen. Everything in this folder calls OpenGL through
// these declarations and links no GL library itself: the program that links it decides who
// answers the calls — libOSMesa in `fdit` and the tests (never with libGL beside it:
// docs/design.md, "Toolchain facts"), libGL in the fdit-inspect window, the browser's WebGL2
// under Emscripten. So only calls that OpenGL 3.3 core and OpenGL ES 3.0 share are used here.

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#endif
