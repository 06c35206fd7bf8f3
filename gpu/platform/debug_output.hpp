#pragma once
// KHR_debug output routed to spdlog, with a process-wide count of GL errors so that tests can
// fail on any error the driver reports (tests/gpu/gl_test_environment.cpp) and tools can say
// how many happened in a run. Messages are synchronous: the callback runs inside the GL call
// that caused it, so a breakpoint or a stack trace there names the culprit.
//
// Counted as errors: type GL_DEBUG_TYPE_ERROR, and any message of high severity, except those
// from the shader compiler: a failed compile is already thrown as svogi::Error with the log
// mapped to the original file (shader_program.hpp), and a test that expects one must not be
// failed for it.

#include "gpu/platform/gl.hpp"

#include <cstdint>
#include <string>

namespace svogi {

/// Counts since the last reset.
struct DebugOutputStats {
    std::uint64_t errors = 0;    ///< Errors (see above).
    std::uint64_t warnings = 0;  ///< Medium severity, or deprecated/undefined behaviour.
    std::uint64_t messages = 0;  ///< All messages received, errors included.
    std::string lastError;       ///< "source type severity id: text" of the latest error.
};

/// Installs the callback on the current context and enables GL_DEBUG_OUTPUT (and
/// GL_DEBUG_OUTPUT_SYNCHRONOUS when asked). Done by context creation when
/// ContextOptions::debug is set.
void enableDebugOutput(bool synchronous = true);

/// The counts since the last reset.
DebugOutputStats debugOutputStats();

/// Number of errors since the last reset.
std::uint64_t debugErrorCount();

/// Text of the latest error ("" if none since the last reset).
std::string lastDebugError();

/// Clears the counts and the last error text.
void resetDebugOutputStats();

/// "GL_INVALID_ENUM" etc. for a glGetError() value.
std::string glErrorName(GLenum error);

/// A named group in debug output and in frame debuggers (RenderDoc, Nsight), for one pipeline
/// stage: glPushDebugGroup on construction, glPopDebugGroup on destruction.
class ScopedDebugGroup {
  public:
    explicit ScopedDebugGroup(const std::string& name);
    ~ScopedDebugGroup();
    ScopedDebugGroup(const ScopedDebugGroup&) = delete;
    ScopedDebugGroup& operator=(const ScopedDebugGroup&) = delete;
};

}  // namespace svogi
