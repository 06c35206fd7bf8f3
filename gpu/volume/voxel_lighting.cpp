#include "gpu/volume/voxel_lighting.hpp"

#include "core/error.hpp"
#include "shaders/shared/bindings.h"

#include <algorithm>

namespace svogi {

nlohmann::json InjectLightOptions::toJson() const {
    return {{"normal_offset_voxels", normalOffsetVoxels},
            {"constant_bias_texels", constantBiasTexels},
            {"slope_bias_texels", slopeBiasTexels},
            {"shadows", shadows}};
}

bool prepareVoxelLighting(ShaderProgram& p, const InjectLightOptions& options,
                          const VoxelGridMap& grid, std::span<const GpuLight> lights,
                          const ShadowMapStage* shadows, GlBuffer& lightBuffer, const char* stage) {
    const bool useShadows = options.shadows && shadows != nullptr;
    if (useShadows) {
        for (const GpuLight& light : lights) {
            SVOGI_CHECK(light.cubeShadow < shadows->cubeMapCount() &&
                            light.planarShadowLayer < std::max(shadows->planarMapCount(), 0),
                        "{}: a light refers to shadow map {} / layer {}, the shadow stage has {} "
                        "cube maps and {} planar maps",
                        stage, light.cubeShadow, light.planarShadowLayer, shadows->cubeMapCount(),
                        shadows->planarMapCount());
        }
    }
    const std::size_t bytes = std::max<std::size_t>(1, lights.size()) * sizeof(GpuLight);
    if (!lightBuffer || lightBuffer.size() < bytes)
        lightBuffer = GlBuffer(GlBufferDesc{fmt::format("{}.lights", stage), bytes});
    if (!lights.empty())
        lightBuffer.uploadValues(lights);
    lightBuffer.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LIGHT_BINDING);
    if (useShadows) {
        shadows->bindForSampling();
        // Filter across cube faces, not within each face: no seams in the PCF at face edges.
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
    const float h = static_cast<float>(grid.voxelSize());
    p.setUniform("uLightCount", static_cast<unsigned>(lights.size()));
    p.setUniform("uGridOrigin", glm::vec3(grid.origin()));
    p.setUniform("uVoxelSize", h);
    p.setUniform("uNormalOffset", options.normalOffsetVoxels * h);
    p.setUniform("uConstantBiasTexels", options.constantBiasTexels);
    p.setUniform("uSlopeBiasTexels", options.slopeBiasTexels);
    p.setUniform("uMaxSlope", kMaxShadowSlope);
    p.setUniform("uUseShadows", useShadows ? 1 : 0);
    return useShadows;
}

}  // namespace svogi
