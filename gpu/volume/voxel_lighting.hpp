#pragma once
// The lighting of voxels that both volumes' injections share (InjectLightStage for the dense
// volume, OctreeInjectStage for the octree's leaves): their options, and the set-up of a program
// that includes shaders/include/voxel_lighting.glsl (lights, shadow maps, offsets and biases;
// the rules are in gpu/dense/inject_light.hpp).

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/shadow_map.hpp"

#include "shaders/shared/voxel_lighting_params.h"

#include <nlohmann/json.hpp>

#include <span>

namespace svogi {

/// Cap on tan(theta) in the slope bias (theta ~ 84 deg): at grazing angles the bias would grow
/// without bound while the light there is nearly zero anyway.
inline constexpr float kMaxShadowSlope = 10.0f;

struct InjectLightOptions {
    /// The shadow lookup point's offset along the voxel normal, in voxels.
    float normalOffsetVoxels = 1.0f;
    /// Constant part of the depth bias, in shadow texels at the lookup point.
    float constantBiasTexels = 1.0f;
    /// Slope-scaled part of the depth bias: shadow texels per unit of tan(angle between the
    /// normal and the light), tan capped at kMaxShadowSlope.
    float slopeBiasTexels = 1.0f;
    /// false: every light is unshadowed (visibility 1), shadow maps are not read.
    bool shadows = true;

    nlohmann::json toJson() const;
};

/// The buffers an injection's lighting reads: the lights (grown as needed) and the block of
/// VoxelLightingParams (shaders/shared/voxel_lighting_params.h). One per injection stage.
class VoxelLightingBuffers {
  public:
    explicit VoxelLightingBuffers(const char* stage);
    std::size_t bytes() const { return m_lights.size(); }

  private:
    friend bool prepareVoxelLighting(ShaderProgram&, const InjectLightOptions&, const VoxelGridMap&,
                                     std::span<const GpuLight>, const ShadowMapStage*,
                                     VoxelLightingParams, VoxelLightingBuffers&, const char*);
    GlBuffer m_lights;
    UniformBlock<VoxelLightingParams> m_params;
    GLuint m_checkedProgram = 0;  // the last program whose block layout was checked
};

/// What the dense and the octree injection share (the shading itself is one include,
/// shaders/include/voxel_lighting.glsl): checks that every light's shadow indices exist in
/// `shadows`, uploads the lights into `buffers` and binds them at SVOGI_LIGHT_BINDING, binds
/// the shadow maps, and sets the lighting parameters: `params` with the caller's region (and
/// leaves), completed from the grid, the lights and the options (checking the block's layout
/// against `program` the first time it is given). `stage` names the caller in errors. Returns
/// whether shadows are used.
bool prepareVoxelLighting(ShaderProgram& program, const InjectLightOptions& options,
                          const VoxelGridMap& grid, std::span<const GpuLight> lights,
                          const ShadowMapStage* shadows, VoxelLightingParams params,
                          VoxelLightingBuffers& buffers, const char* stage);

}  // namespace svogi
