#pragma once
// The GPU test binary's one OpenGL context (headless EGL; Mesa llvmpipe on a machine without a
// GPU), made by a global test Environment before the first test. A listener fails any test
// during which the driver reported a GL error through KHR_debug or left one for glGetError: a
// test that provokes an error on purpose must check for it and then call
// svogi::resetDebugOutputStats() and drain glGetError().

#include "gpu/platform/context.hpp"

namespace svogi::test {

/// The binary's context (current on the test thread).
GpuContext& glContext();

/// Drains glGetError() and clears the debug counts, for tests that provoke errors on purpose.
void forgetGlErrors();

}  // namespace svogi::test
