#include "gpu/frame/render_options.hpp"

#include "core/error.hpp"
#include "core/setting_names.hpp"
#include "gpu/volume/volume_sampling.hpp"

#include <bit>

namespace svogi {

namespace {

constexpr std::size_t kDefaultMemoryBudget = std::size_t{4} << 30;

}  // namespace

std::size_t memoryBudgetOf(const RenderOptions& o) {
    return o.memoryBudgetBytes > 0 ? o.memoryBudgetBytes : kDefaultMemoryBudget;
}

const char* toString(DynamicUpdate update) {
    return update == DynamicUpdate::Partial ? "partial" : "full";
}

DynamicUpdate parseDynamicUpdate(const std::string& name) {
    if (name == "partial")
        return DynamicUpdate::Partial;
    if (name == "full")
        return DynamicUpdate::Full;
    throw Error(fmt::format("{}: unknown update (expected partial or full)",
                            settingName("dynamic-update", name)));
}

const char* toString(VolumeKind kind) {
    return kind == VolumeKind::Dense ? "dense" : "octree";
}

VolumeKind parseVolumeKind(const std::string& name) {
    if (name == "dense")
        return VolumeKind::Dense;
    if (name == "octree")
        return VolumeKind::Octree;
    throw Error(
        fmt::format("{}: unknown volume (expected octree or dense)", settingName("volume", name)));
}

void RenderOptions::validate() const {
    SVOGI_CHECK(resolution >= 4 && std::has_single_bit(static_cast<unsigned>(resolution)),
                "{}: the voxel resolution must be a power of two of at least 4 (the grid keeps "
                "one empty voxel on each side)",
                settingName("res", std::to_string(resolution)));
    SVOGI_CHECK(width >= 1 && height >= 1, "image size {}x{} is not positive", width, height);
    // The image's GPU targets: the G-buffer (RGBA32F position, three RGBA16F, DEPTH32F) and
    // the trace and its diffuse gather (RGBA32F each), gpu/scene/gbuffer.cpp and cone_trace.cpp;
    // past the budget the driver's failure would reach the user as an incomplete framebuffer.
    constexpr std::size_t kImageBytesPerPixel = 16 + 3 * 8 + 4 + 2 * 16;
    const std::size_t imageBytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * kImageBytesPerPixel;
    SVOGI_CHECK(imageBytes <= memoryBudgetOf(*this),
                "{}: the G-buffer and the traced image need {:.1f} MiB of GPU memory, over the "
                "memory budget of {:.1f} MiB ({}): use a smaller {}",
                settingName("size", fmt::format("{}x{}", width, height)),
                static_cast<double>(imageBytes) / 1048576.0,
                static_cast<double>(memoryBudgetOf(*this)) / 1048576.0,
                settingName("memory-budget"), settingName("size"));
    SVOGI_CHECK(shadow.resolution >= 1,
                "{}: the shadow map resolution must be at least 1 texel per side",
                settingName("shadow-res", std::to_string(shadow.resolution)));
    cone.validate();
    checkVoxelBounces(bounces);
}

nlohmann::json RenderOptions::toJson() const {
    nlohmann::json json = {{"volume", toString(volume)},
                           {"resolution", resolution},
                           {"width", width},
                           {"height", height},
                           {"camera", camera},
                           {"memory_budget_bytes", memoryBudgetOf(*this)},
                           {"voxelize", voxelizeModeName(voxelize)},
                           {"voxelizer", voxelizeMethodName(voxelizer)},
                           {"cone_trace", cone.toJson()},
                           {"shadow_maps", shadow.toJson()},
                           {"inject_light", inject.toJson()},
                           {"mip_filter", mip.toJson()},
                           {"brick_format", brickFormatName(brickFormat)},
                           {"skip_unneeded", skipUnneeded},
                           {"bounces", bounces},
                           {"dynamic_update", toString(dynamicUpdate)}};
    if (!gridBounds.isEmpty())
        json["grid_bounds"] = {{"min", {gridBounds.min.x, gridBounds.min.y, gridBounds.min.z}},
                               {"max", {gridBounds.max.x, gridBounds.max.y, gridBounds.max.z}}};
    return json;
}

}  // namespace svogi
