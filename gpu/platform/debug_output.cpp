#include "gpu/platform/debug_output.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <string_view>

namespace svogi {

namespace {

std::string_view sourceName(GLenum source) {
    switch (source) {
        case GL_DEBUG_SOURCE_API:
            return "api";
        case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
            return "window-system";
        case GL_DEBUG_SOURCE_SHADER_COMPILER:
            return "shader-compiler";
        case GL_DEBUG_SOURCE_THIRD_PARTY:
            return "third-party";
        case GL_DEBUG_SOURCE_APPLICATION:
            return "application";
        default:
            return "other";
    }
}

std::string_view typeName(GLenum type) {
    switch (type) {
        case GL_DEBUG_TYPE_ERROR:
            return "error";
        case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
            return "deprecated";
        case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
            return "undefined-behaviour";
        case GL_DEBUG_TYPE_PORTABILITY:
            return "portability";
        case GL_DEBUG_TYPE_PERFORMANCE:
            return "performance";
        case GL_DEBUG_TYPE_MARKER:
            return "marker";
        case GL_DEBUG_TYPE_PUSH_GROUP:
            return "push-group";
        case GL_DEBUG_TYPE_POP_GROUP:
            return "pop-group";
        default:
            return "other";
    }
}

std::string_view severityName(GLenum severity) {
    switch (severity) {
        case GL_DEBUG_SEVERITY_HIGH:
            return "high";
        case GL_DEBUG_SEVERITY_MEDIUM:
            return "medium";
        case GL_DEBUG_SEVERITY_LOW:
            return "low";
        default:
            return "notification";
    }
}

struct State {
    std::mutex mutex;
    DebugOutputStats stats;
};

State& state() {
    static State s;
    return s;
}

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* /*user*/) {
    const std::string_view text = length >= 0
                                      ? std::string_view(message, static_cast<std::size_t>(length))
                                      : std::string_view(message);
    const std::string line = fmt::format("GL {} {} {} {}: {}", sourceName(source), typeName(type),
                                         severityName(severity), id, text);
    // The shader compiler's errors are the info log that ShaderProgram throws, mapped to files.
    const bool isError = source != GL_DEBUG_SOURCE_SHADER_COMPILER &&
                         (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH);
    const bool isWarning =
        !isError && source != GL_DEBUG_SOURCE_SHADER_COMPILER &&
        (severity == GL_DEBUG_SEVERITY_MEDIUM || type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR ||
         type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR);
    {
        std::lock_guard lock(state().mutex);
        ++state().stats.messages;
        if (isError) {
            ++state().stats.errors;
            state().stats.lastError = line;
        } else if (isWarning) {
            ++state().stats.warnings;
        }
    }
    if (isError) {
        spdlog::error("{}", line);
    } else if (isWarning) {
        spdlog::warn("{}", line);
    } else if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP ||
               severity == GL_DEBUG_SEVERITY_NOTIFICATION) {
        spdlog::trace("{}", line);  // Echoes of our own groups, NVIDIA's buffer placement notes.
    } else {
        spdlog::debug("{}", line);
    }
}

}  // namespace

void enableDebugOutput(bool synchronous) {
    glEnable(GL_DEBUG_OUTPUT);
    if (synchronous) {
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    } else {
        glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    }
    glDebugMessageCallback(onDebugMessage, nullptr);
    // Low-severity messages are off by default (KHR_debug); they are logged at debug level.
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, nullptr, GL_TRUE);
}

DebugOutputStats debugOutputStats() {
    std::lock_guard lock(state().mutex);
    return state().stats;
}

std::uint64_t debugErrorCount() {
    std::lock_guard lock(state().mutex);
    return state().stats.errors;
}

std::string lastDebugError() {
    std::lock_guard lock(state().mutex);
    return state().stats.lastError;
}

void resetDebugOutputStats() {
    std::lock_guard lock(state().mutex);
    state().stats = {};
}

std::string glErrorName(GLenum error) {
    switch (error) {
        case GL_NO_ERROR:
            return "GL_NO_ERROR";
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_CONTEXT_LOST:
            return "GL_CONTEXT_LOST";
        default:
            return fmt::format("GL error 0x{:04x}", error);
    }
}

ScopedDebugGroup::ScopedDebugGroup(const std::string& name) {
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name.c_str());
}

ScopedDebugGroup::~ScopedDebugGroup() {
    glPopDebugGroup();
}

}  // namespace svogi
