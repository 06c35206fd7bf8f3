#include "gpu/platform/device_info.hpp"

#include "gpu/platform/gl.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace svogi {

const std::vector<std::string>& trackedExtensions() {
    // A function, not a global: other files' static initialisers may ask.
    static const std::vector<std::string> extensions = {
        "GL_NV_conservative_raster",
        "GL_INTEL_conservative_rasterization",
        "GL_NV_shader_atomic_float",
        // 64-bit integers in shaders; there is no "GL_ARB_shader_int64" in the registry.
        "GL_ARB_gpu_shader_int64",
        "GL_NV_shader_atomic_int64",  // 64-bit atomics, for fixed-point sums of HDR values.
        "GL_ARB_shader_ballot",
        "GL_ARB_bindless_texture",
        "GL_ARB_sparse_texture",
        "GL_KHR_debug",
        "GL_ARB_shader_atomic_counter_ops",
        "GL_NV_gpu_shader5",
        "GL_NVX_gpu_memory_info",
        "GL_EXT_texture_filter_anisotropic",
    };
    return extensions;
}

namespace {

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? std::string(s) : std::string();
}

int glInt(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

}  // namespace

bool DeviceInfo::hasExtension(const std::string& name) const {
    return std::find(allExtensions.begin(), allExtensions.end(), name) != allExtensions.end();
}

DeviceInfo queryDeviceInfo(const GpuContext& context) {
    DeviceInfo info;
    info.vendor = glString(GL_VENDOR);
    info.renderer = glString(GL_RENDERER);
    info.version = glString(GL_VERSION);
    info.shadingLanguageVersion = glString(GL_SHADING_LANGUAGE_VERSION);
    info.major = glInt(GL_MAJOR_VERSION);
    info.minor = glInt(GL_MINOR_VERSION);
    info.profile = (glInt(GL_CONTEXT_PROFILE_MASK) & GL_CONTEXT_CORE_PROFILE_BIT) != 0
                       ? "core"
                       : "compatibility";
    info.debugContext = (glInt(GL_CONTEXT_FLAGS) & GL_CONTEXT_FLAG_DEBUG_BIT) != 0;
    info.backend = context.backend();

    info.max3DTextureSize = glInt(GL_MAX_3D_TEXTURE_SIZE);
    info.maxTextureSize = glInt(GL_MAX_TEXTURE_SIZE);
    info.maxArrayTextureLayers = glInt(GL_MAX_ARRAY_TEXTURE_LAYERS);
    info.maxSamples = glInt(GL_MAX_SAMPLES);
    for (GLuint i = 0; i < 3; ++i) {
        glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, i, &info.maxComputeWorkGroupCount[i]);
        glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_SIZE, i, &info.maxComputeWorkGroupSize[i]);
    }
    info.maxComputeWorkGroupInvocations = glInt(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS);
    info.maxComputeSharedMemorySize = glInt(GL_MAX_COMPUTE_SHARED_MEMORY_SIZE);
    GLint64 ssboSize = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ssboSize);
    info.maxShaderStorageBlockSize = ssboSize;
    info.maxShaderStorageBufferBindings = glInt(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS);
    info.maxImageUnits = glInt(GL_MAX_IMAGE_UNITS);
    info.maxColorAttachments = glInt(GL_MAX_COLOR_ATTACHMENTS);

    info.extensionCount = glInt(GL_NUM_EXTENSIONS);
    info.allExtensions.reserve(static_cast<std::size_t>(info.extensionCount));
    for (GLint i = 0; i < info.extensionCount; ++i) {
        const auto* name =
            reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        if (name != nullptr) {
            info.allExtensions.emplace_back(name);
        }
    }
    for (const std::string& name : trackedExtensions()) {
        info.extensions[name] = info.hasExtension(name);
    }
    if (info.hasExtension("GL_NVX_gpu_memory_info")) {
        info.videoMemoryKiB = glInt(GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX);
    }
    return info;
}

nlohmann::json toJson(const DeviceInfo& info) {
    nlohmann::json extensions = nlohmann::json::object();
    for (const auto& [name, present] : info.extensions) {
        extensions[name] = present;
    }
    return {
        {"vendor", info.vendor},
        {"renderer", info.renderer},
        {"version", info.version},
        {"shading_language_version", info.shadingLanguageVersion},
        {"major", info.major},
        {"minor", info.minor},
        {"profile", info.profile},
        {"debug_context", info.debugContext},
        {"window_system",
         {{"api", info.backend.api},
          {"platform", info.backend.platform},
          {"vendor", info.backend.vendor},
          {"version", info.backend.version},
          {"device", info.backend.device}}},
        {"limits",
         {{"max_3d_texture_size", info.max3DTextureSize},
          {"max_texture_size", info.maxTextureSize},
          {"max_array_texture_layers", info.maxArrayTextureLayers},
          {"max_samples", info.maxSamples},
          {"max_compute_work_group_count", info.maxComputeWorkGroupCount},
          {"max_compute_work_group_size", info.maxComputeWorkGroupSize},
          {"max_compute_work_group_invocations", info.maxComputeWorkGroupInvocations},
          {"max_compute_shared_memory_size", info.maxComputeSharedMemorySize},
          {"max_shader_storage_block_size", info.maxShaderStorageBlockSize},
          {"max_shader_storage_buffer_bindings", info.maxShaderStorageBufferBindings},
          {"max_image_units", info.maxImageUnits},
          {"max_color_attachments", info.maxColorAttachments}}},
        {"video_memory_kib",
         info.videoMemoryKiB ? nlohmann::json(*info.videoMemoryKiB) : nlohmann::json(nullptr)},
        {"extensions", extensions},
        {"extension_count", info.extensionCount},
    };
}

std::string toText(const DeviceInfo& info) {
    auto triple = [](const std::array<int, 3>& v) {
        return fmt::format("{} x {} x {}", v[0], v[1], v[2]);
    };
    std::string out;
    out += fmt::format("renderer:        {}\n", info.renderer);
    out += fmt::format("vendor:          {}\n", info.vendor);
    out += fmt::format("version:         {} ({} profile{})\n", info.version, info.profile,
                       info.debugContext ? ", debug" : "");
    out += fmt::format("GLSL:            {}\n", info.shadingLanguageVersion);
    out += fmt::format("window system:   {} {} platform, vendor '{}'{}{}\n", info.backend.api,
                       info.backend.platform, info.backend.vendor,
                       info.backend.version.empty() ? "" : ", version " + info.backend.version,
                       info.backend.device.empty() ? "" : ", device " + info.backend.device);
    if (info.videoMemoryKiB) {
        out += fmt::format("video memory:    {} MiB\n", *info.videoMemoryKiB / 1024);
    }
    out += "limits:\n";
    out += fmt::format("  max 3D texture size:              {}\n", info.max3DTextureSize);
    out += fmt::format("  max texture size:                 {}\n", info.maxTextureSize);
    out += fmt::format("  max array texture layers:         {}\n", info.maxArrayTextureLayers);
    out += fmt::format("  max samples:                      {}\n", info.maxSamples);
    out += fmt::format("  max compute work group count:     {}\n",
                       triple(info.maxComputeWorkGroupCount));
    out += fmt::format("  max compute work group size:      {}\n",
                       triple(info.maxComputeWorkGroupSize));
    out += fmt::format("  max compute invocations/group:    {}\n",
                       info.maxComputeWorkGroupInvocations);
    out += fmt::format("  max compute shared memory:        {} bytes\n",
                       info.maxComputeSharedMemorySize);
    out += fmt::format("  max shader storage block size:    {} bytes ({} MiB)\n",
                       info.maxShaderStorageBlockSize, info.maxShaderStorageBlockSize >> 20);
    out += fmt::format("  max shader storage bindings:      {}\n",
                       info.maxShaderStorageBufferBindings);
    out += fmt::format("  max image units:                  {}\n", info.maxImageUnits);
    out += fmt::format("  max colour attachments:           {}\n", info.maxColorAttachments);
    out += fmt::format("extensions ({} in all):\n", info.extensionCount);
    for (const std::string& name : trackedExtensions()) {
        const auto it = info.extensions.find(name);
        const bool present = it != info.extensions.end() && it->second;
        out += fmt::format("  {:<40} {}\n", name, present ? "yes" : "no");
    }
    return out;
}

}  // namespace svogi
