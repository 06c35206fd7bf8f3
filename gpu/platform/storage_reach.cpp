#include "gpu/platform/storage_reach.hpp"
#include "core/byte_units.hpp"

#include "core/error.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <limits>
#include <map>
#include <mutex>
#include <span>
#include <string>

#include "shaders/shared/bindings.h"

namespace svogi {

namespace {

constexpr std::uint32_t kMarker = 0x5EA7C0DEu, kLoadMarker = 0x10ADC0DEu;

/// What the probe has settled for one renderer: sizes up to `reached` are addressed whole,
/// sizes from `refused` on are not.
struct ReachKnown {
    std::uint64_t reached = 0;
    std::uint64_t refused = std::numeric_limits<std::uint64_t>::max();
};

std::string renderer() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s != nullptr ? s : "";
}

/// Restores the current program and storage binding SVOGI_STORAGE_REACH_BINDING, which the
/// probe changes, since it may run between a caller's use() and its dispatch.
class ProbeStateGuard {
  public:
    ProbeStateGuard() {
        glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
        glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, SVOGI_STORAGE_REACH_BINDING, &m_buffer);
        glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_START, SVOGI_STORAGE_REACH_BINDING, &m_start);
        glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_SIZE, SVOGI_STORAGE_REACH_BINDING, &m_size);
    }
    ~ProbeStateGuard() {
        // A program deleted while it was current is gone once the probe's replaced it.
        const auto program = static_cast<GLuint>(m_program);
        glUseProgram(program != 0 && glIsProgram(program) ? program : 0);
        const auto buffer = static_cast<GLuint>(m_buffer);
        if (buffer != 0 && !glIsBuffer(buffer))
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVOGI_STORAGE_REACH_BINDING, 0);
        else if (buffer != 0 && m_size > 0)
            glBindBufferRange(GL_SHADER_STORAGE_BUFFER, SVOGI_STORAGE_REACH_BINDING, buffer,
                              static_cast<GLintptr>(m_start), static_cast<GLsizeiptr>(m_size));
        else
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVOGI_STORAGE_REACH_BINDING, buffer);
    }
    ProbeStateGuard(const ProbeStateGuard&) = delete;
    ProbeStateGuard& operator=(const ProbeStateGuard&) = delete;

  private:
    GLint m_program = 0, m_buffer = 0;
    GLint64 m_start = 0, m_size = 0;
};

}  // namespace

// The buffer's head holds the shader's parameters (words 2 and 3) and its tail the word it
// loads; nothing else of it is written, so a large probe costs no more than its allocation.
bool probeStorageReach(std::uint64_t bytes) {
    const std::uint64_t words = bytes / sizeof(std::uint32_t);
    if (words < 8 || bytes > kLargestStorageBinding)
        return false;  // too small to hold the parameters, or past what may be tested
    const ProbeStateGuard guard;
    ShaderProgram program =
        ShaderProgram::fromFiles("storage_reach_probe", {"storage_reach_probe.comp.glsl"});
    GlBuffer buffer(GlBufferDesc{"storage_reach_probe.words", words * sizeof(std::uint32_t)});
    const auto last = static_cast<std::uint32_t>(words - 1);
    const std::array<std::uint32_t, 4> head{0u, 0u, last, kMarker};
    const std::array<std::uint32_t, 2> tail{kLoadMarker, 0u};
    buffer.uploadValues(std::span<const std::uint32_t>(head));
    buffer.uploadValues(std::span<const std::uint32_t>(tail), words - 2);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    program.use();
    // Bound directly: GlBuffer::bindBase would ask for this very probe.
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVOGI_STORAGE_REACH_BINDING, buffer.id());
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const auto first = buffer.downloadValues<std::uint32_t>(0, 2);
    const auto stored = buffer.downloadValues<std::uint32_t>(words - 1, 1);
    return first.at(0) == words && first.at(1) == kLoadMarker && stored.at(0) == kMarker;
}

std::uint64_t advertisedStorageBlockBytes() {
    GLint64 size = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &size);
    return size > 0 ? static_cast<std::uint64_t>(size) : 0;
}

bool storageBindingReaches(std::uint64_t bytes) {
    if (bytes <= kGuaranteedStorageBlockBytes || bytes <= advertisedStorageBlockBytes())
        return true;
    if (bytes > kLargestStorageBinding)
        return false;
    static std::mutex mutex;
    static std::map<std::string, ReachKnown> known;
    const std::lock_guard lock(mutex);
    ReachKnown& k = known[renderer()];
    if (bytes <= k.reached)
        return true;
    if (bytes >= k.refused)
        return false;
    const bool reaches = probeStorageReach(bytes);
    (reaches ? k.reached : k.refused) = bytes;
    spdlog::debug("storage reach: a {:.1f} MiB binding (limit {:.1f} MiB) is {}", mebibytes(bytes),
                  mebibytes(advertisedStorageBlockBytes()),
                  reaches ? "addressed whole" : "not addressed whole");
    return reaches;
}

std::uint64_t storageBindingLimit(std::uint64_t wanted) {
    if (storageBindingReaches(wanted))
        return wanted;
    if (wanted > kLargestStorageBinding && storageBindingReaches(kLargestStorageBinding))
        return kLargestStorageBinding;
    return advertisedStorageBlockBytes();
}

void requireStorageReach(std::uint64_t bytes, std::string_view what, std::string_view advice) {
    SVOGI_CHECK(storageBindingReaches(bytes),
                "{}: {} bytes ({:.1f} MiB) are over this device's {:.1f} MiB shader storage block "
                "limit (GL_MAX_SHADER_STORAGE_BLOCK_SIZE), and {}; {}",
                what, bytes, mebibytes(bytes), mebibytes(advertisedStorageBlockBytes()),
                bytes > kLargestStorageBinding
                    ? "over the 2 GiB that svogi allows any binding (signed 32-bit offsets)"
                    : "a probe found that the device does not address a binding that large",
                advice);
}

}  // namespace svogi
