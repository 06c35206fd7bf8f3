#include "gpu/dense/inject_light.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"

#include <optional>

namespace svogi {

namespace {

// Image units of the pass (shaders/inject_light.comp.glsl).
constexpr GLuint kAlbedoImage = 0;
constexpr GLuint kNormalImage = 1;
constexpr GLuint kEmissionImage = 2;
constexpr GLuint kRadianceImage = 3;

}  // namespace

InjectLightStage::InjectLightStage(const InjectLightOptions& options) : m_options(options) {
    SVOGI_CHECK(options.normalOffsetVoxels >= 0.0f && options.constantBiasTexels >= 0.0f &&
                    options.slopeBiasTexels >= 0.0f,
                "inject_light: offsets and biases must be >= 0 (got {}, {}, {})",
                options.normalOffsetVoxels, options.constantBiasTexels, options.slopeBiasTexels);
}

ShaderProgram& InjectLightStage::program(bool withEmission) {
    ShaderProgram& p = m_programs[withEmission ? 1 : 0];
    if (!p) {
        std::vector<ShaderDefine> defines;
        if (withEmission)
            defines.push_back({"SVOGI_HAS_EMISSION", "1"});
        p = ShaderProgram::fromFiles(withEmission ? "inject_light (emission)" : "inject_light",
                                     {"inject_light.comp.glsl"}, defines);
    }
    return p;
}

void InjectLightStage::run(DenseVolume& volume, const ShadowMapStage& shadows, GpuTimer* timer,
                           const VoxelBox& region) {
    run(volume, shadows.lights(), &shadows, timer, region);
}

void InjectLightStage::run(DenseVolume& volume, std::span<const GpuLight> lights,
                           const ShadowMapStage* shadows, GpuTimer* timer, const VoxelBox& region) {
    SVOGI_CHECK(volume.albedo && volume.normal && volume.radiance,
                "inject_light: the dense volume is not allocated");
    ShaderProgram& p = program(static_cast<bool>(volume.emission));

    std::optional<GpuTimer::Scope> scope;
    if (timer != nullptr)
        scope.emplace(*timer, stage::kInjectLight);

    const VoxelGridMap& grid = volume.grid;
    const VoxelBox box = region.isEmpty() ? VoxelBox::whole(grid.resolution()) : region;
    VoxelLightingParams params{};
    params.regionLo = box.lo;
    params.regionHi = box.hi;
    prepareVoxelLighting(p, m_options, grid, lights, shadows, params, m_lighting, "inject_light");

    // The static textures may have just been written by the voxelizer's image stores.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    volume.albedo.bindImage(kAlbedoImage, 0, GL_READ_ONLY);
    volume.normal.bindImage(kNormalImage, 0, GL_READ_ONLY);
    if (volume.emission)
        volume.emission.bindImage(kEmissionImage, 0, GL_READ_ONLY);
    volume.radiance.bindImage(kRadianceImage, 0, GL_WRITE_ONLY);
    p.dispatchInvocations(glm::uvec3(box.size()));
    // Readers of the radiance: the mip filter (images), tracers (texture fetches), downloads.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
