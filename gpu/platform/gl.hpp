#pragma once
// The one place svogi includes OpenGL. libepoxy resolves every entry point at first use
// through whichever window system made the context current (EGL headless or GLFW's GLX),
// so no loader call is needed; but no GL function may be called before a context is
// current. core/ never includes this header.

#include <epoxy/gl.h>
