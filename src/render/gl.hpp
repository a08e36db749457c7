#pragma once
// The OpenGL 3.3 core API through glad's loader, generated at build time into the build tree. The
// function pointers are filled by GlContext when a context is made current, with the get-proc-
// address of that context's back end (EGL or OSMesa); nothing links gl* symbols. Only render's
// sources (and its tests) include this.
#include <glad/gl.h>
