#pragma once
// The OpenGL API as libOSMesa exports it (Mesa's libOSMesa.so.8 carries every gl* entry point, so
// the prototypes are linked directly; no libGL, no loader). Only render's sources include this.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
