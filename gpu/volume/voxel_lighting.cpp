#include "gpu/volume/voxel_lighting.hpp"

#include "core/error.hpp"
#include "shaders/shared/bindings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

namespace svogi {

namespace {

// VoxelLightingParams in std140: the vec4, 8 scalars, then each ivec3 with a scalar in its
// fourth word.
static_assert(offsetof(VoxelLightingParams, lightCount) == 16);
static_assert(offsetof(VoxelLightingParams, useShadows) == 16 + 6 * 4);
static_assert(offsetof(VoxelLightingParams, regionLo) == 48);
static_assert(offsetof(VoxelLightingParams, leafCount) == 60);
static_assert(offsetof(VoxelLightingParams, regionHi) == 64);
static_assert(sizeof(VoxelLightingParams) == 80);

#define SVOGI_LIGHTING_MEMBER(m) SVOGI_UNIFORM_MEMBER(VoxelLightingParams, "uLighting", m)
constexpr UniformBlockMember kVoxelLightingParamsMembers[] = {
    SVOGI_LIGHTING_MEMBER(gridOrigin),         SVOGI_LIGHTING_MEMBER(lightCount),
    SVOGI_LIGHTING_MEMBER(voxelSize),          SVOGI_LIGHTING_MEMBER(normalOffset),
    SVOGI_LIGHTING_MEMBER(constantBiasTexels), SVOGI_LIGHTING_MEMBER(slopeBiasTexels),
    SVOGI_LIGHTING_MEMBER(maxSlope),           SVOGI_LIGHTING_MEMBER(useShadows),
    SVOGI_LIGHTING_MEMBER(resolution),         SVOGI_LIGHTING_MEMBER(regionLo),
    SVOGI_LIGHTING_MEMBER(leafCount),          SVOGI_LIGHTING_MEMBER(regionHi),
    SVOGI_LIGHTING_MEMBER(firstLeafNode),
};
#undef SVOGI_LIGHTING_MEMBER

}  // namespace

VoxelLightingBuffers::VoxelLightingBuffers(const char* stage)
    : m_params(fmt::format("{}.lighting", stage), SVOGI_VOXEL_LIGHTING_PARAMS_BINDING,
               "VoxelLightingBlock", kVoxelLightingParamsMembers) {}

nlohmann::json InjectLightOptions::toJson() const {
    return {{"normal_offset_voxels", normalOffsetVoxels},
            {"constant_bias_texels", constantBiasTexels},
            {"slope_bias_texels", slopeBiasTexels},
            {"shadows", shadows}};
}

bool prepareVoxelLighting(ShaderProgram& p, const InjectLightOptions& options,
                          const VoxelGridMap& grid, std::span<const GpuLight> lights,
                          const ShadowMapStage* shadows, VoxelLightingParams params,
                          VoxelLightingBuffers& buffers, const char* stage) {
    if (buffers.m_checkedProgram != p.id()) {
        buffers.m_params.check(p);
        buffers.m_checkedProgram = p.id();
    }
    GlBuffer& lightBuffer = buffers.m_lights;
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
    params.gridOrigin = glm::vec4(glm::vec3(grid.origin()), 0.0f);
    params.lightCount = static_cast<std::uint32_t>(lights.size());
    params.voxelSize = h;
    params.normalOffset = options.normalOffsetVoxels * h;
    params.constantBiasTexels = options.constantBiasTexels;
    params.slopeBiasTexels = options.slopeBiasTexels;
    params.maxSlope = kMaxShadowSlope;
    params.useShadows = useShadows ? 1 : 0;
    params.resolution = grid.resolution();
    buffers.m_params.set(params);
    return useShadows;
}

}  // namespace svogi
