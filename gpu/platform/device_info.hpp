#pragma once
// What the current OpenGL context offers: strings, limits that size svogi's structures, and
// the extensions later stages choose paths by (conservative raster, float atomics, int64, ...).
// Reports carry it so a number always names the device it came from.

#include "gpu/platform/context.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace svogi {

struct DeviceInfo {
    std::string vendor;                  ///< GL_VENDOR
    std::string renderer;                ///< GL_RENDERER
    std::string version;                 ///< GL_VERSION
    std::string shadingLanguageVersion;  ///< GL_SHADING_LANGUAGE_VERSION
    int major = 0;                       ///< GL_MAJOR_VERSION
    int minor = 0;                       ///< GL_MINOR_VERSION
    std::string profile;                 ///< "core" or "compatibility"
    bool debugContext = false;           ///< GL_CONTEXT_FLAG_DEBUG_BIT

    ContextBackend backend;  ///< EGL platform and vendor (or GLFW).

    int max3DTextureSize = 0;
    int maxTextureSize = 0;
    int maxArrayTextureLayers = 0;
    int maxSamples = 0;
    std::array<int, 3> maxComputeWorkGroupCount{};
    std::array<int, 3> maxComputeWorkGroupSize{};
    int maxComputeWorkGroupInvocations = 0;
    int maxComputeSharedMemorySize = 0;          ///< Bytes.
    std::int64_t maxShaderStorageBlockSize = 0;  ///< Bytes.
    int maxShaderStorageBufferBindings = 0;
    int maxImageUnits = 0;
    int maxColorAttachments = 0;
    /// Dedicated video memory in KiB (GL_NVX_gpu_memory_info), when the driver says.
    std::optional<std::int64_t> videoMemoryKiB;

    /// Presence of each extension svogi may use (see trackedExtensions()).
    std::map<std::string, bool> extensions;
    /// Number of extensions the context reports in all.
    int extensionCount = 0;

    /// True when the extension is supported (tracked or not, from the full list).
    bool hasExtension(const std::string& name) const;
    /// All extension names the context reports.
    std::vector<std::string> allExtensions;
};

/// The extensions reported in DeviceInfo::extensions, in report order.
const std::vector<std::string>& trackedExtensions();

/// Queries the current context; `context` gives the window-system side.
DeviceInfo queryDeviceInfo(const GpuContext& context);

/// All fields, extensions as {name: bool} (the full list is left out).
nlohmann::json toJson(const DeviceInfo& info);

/// A human-readable summary, one item per line.
std::string toText(const DeviceInfo& info);

}  // namespace svogi
