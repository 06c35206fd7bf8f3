#include "gpu/platform/context.hpp"

#include "core/error.hpp"
#include "gpu/platform/debug_output.hpp"
#include "gpu/platform/gl.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>

namespace svogi::detail {

namespace {

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? std::string(s) : std::string();
}

/// Parses "major.minor" from the start of GL_VERSION, which works on every version (the
/// GL_MAJOR_VERSION query does not exist before 3.0, and a probe context may be that old).
std::pair<int, int> parseVersion(const std::string& version) {
    int major = 0;
    int minor = 0;
    if (std::sscanf(version.c_str(), "%d.%d", &major, &minor) != 2) {
        return {0, 0};
    }
    return {major, minor};
}

bool isCoreProfile(std::pair<int, int> version) {
    if (version < std::pair{3, 2}) {
        return false;  // Profiles exist from 3.2 on.
    }
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    return (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
}

}  // namespace

std::string describeCurrentContext() {
    const std::string version = glString(GL_VERSION);
    const bool core = isCoreProfile(parseVersion(version));
    return fmt::format("OpenGL {} ({} profile) from {} ({})", version,
                       core ? "core" : "compatibility", glString(GL_RENDERER), glString(GL_VENDOR));
}

void verifyCurrentContext(const ContextOptions& options, const std::string& how) {
    const std::string version = glString(GL_VERSION);
    SVOGI_CHECK(!version.empty(),
                "{}: a context was made current but glGetString(GL_VERSION) "
                "returned nothing (asked for OpenGL {}.{} core)",
                how, options.major, options.minor);
    const auto got = parseVersion(version);
    const bool core = isCoreProfile(got);
    if (got < std::pair{options.major, options.minor} || !core) {
        throw Error(fmt::format("{}: asked for OpenGL {}.{} core, got {}", how, options.major,
                                options.minor, describeCurrentContext()));
    }
    // Driver errors left from creation would be blamed on the first svogi call.
    while (glGetError() != GL_NO_ERROR) {
    }
    if (options.debug) {
        enableDebugOutput(true);
    }
    spdlog::debug("{}: {}", how, describeCurrentContext());
}

}  // namespace svogi::detail
