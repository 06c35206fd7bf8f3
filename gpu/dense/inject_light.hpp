#pragma once
// Stage "inject_light": direct light into the dense volume's radiance (docs/architecture.md, step
// 4). One compute pass over all N^3 voxels (local size 4^3, a 3-D dispatch, so that N^3 never
// exceeds the 65,535 work groups of one dispatch dimension); for every voxel with opacity > 0:
//
//   L = emission + albedo / pi * sum over lights of E * max(0, n.l) * visibility
//   radiance level 0 = (L * opacity, opacity)   (premultiplied; empty voxels: 0)
//
// with p the voxel centre, n its normal, E = lightIncidentRadiance(light, p) (irradiance in
// W/m^2, shaders/include/light_eval.glsl), l the unit vector towards the light. Irradiance is
// taken at the voxel centre; only the shadow lookup moves (below). The static textures (albedo,
// normal, emission) are only read, so a light that moves needs a new shadow map and a new
// injection, never a new voxelization.
//
// Shadow lookup (why the offsets): a voxel centre lies up to sqrt(3)/2 voxel behind the surface
// it stands for, so a shadow map lookup at the centre would find the voxel's own surface in front
// of it and shadow it. The lookup point is moved off the surface along the normal,
// q = p + n * normalOffsetVoxels * h, which for the default of one voxel puts it in front of the
// surface wherever the surface crosses the voxel. What is left is the shadow map's own
// discretisation: a texel holds one depth for its whole footprint, and the bilinear 2x2 PCF reads
// a texel further, so on a surface tilted by theta against the light the stored depth varies by
// about one texel * tan(theta) around the lookup: the reference depth is reduced by
// bias = texel(q) * (constantBiasTexels + slopeBiasTexels * min(tan(theta), kMaxSlope)) metres,
// texel(q) being the world size of a shadow texel at q's distance from the light.
//
// Many lights: one pass over all lights in a fixed order, summed in fp32 and stored once, so the
// result is deterministic and rounded to fp16 only once. Cube maps sit in a
// samplerCubeShadow[SVOGI_MAX_CUBE_SHADOW_MAPS] array (8: more shadowed point lights are an
// error in ShadowMapStage); the shader picks the element through a switch of constant indices,
// because indexing the array by the light's (dynamically uniform, hence legal) index makes Mesa
// 22's llvmpipe return wrong results from the planar sampler in the same shader. Planar maps are
// layers of one sampler2DArrayShadow, so their number is not limited.
//
// Emission: the volume's emission texture may be an empty handle (no emissive material); the
// program is then compiled without it (SVOGI_HAS_EMISSION undefined) and emission is 0.
//
// Options (InjectLightOptions): normalOffsetVoxels (1, voxels), constantBiasTexels (1, shadow
// texels), slopeBiasTexels (1, shadow texels per unit of tan(theta)), shadows (true).
//
// Inputs:  volume.albedo RGBA8 (image, read), volume.normal RGBA16F (image, read),
//          volume.emission RGBA16F (image, read, optional), the lights (GpuLight, SSBO at
//          SVOGI_LIGHT_BINDING), the shadow maps (ShadowMapStage::bindForSampling()).
// Outputs: volume.radiance level 0 RGBA16F (image, write): premultiplied outgoing radiance
//          (W m^-2 sr^-1) and opacity. Levels > 0 are left for MipFilterStage.

#include "core/grid/voxel_box.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/volume/voxel_lighting.hpp"
#include "gpu/voxelize/dense_volume.hpp"

#include <nlohmann/json.hpp>

#include <span>

namespace svogi {

class InjectLightStage {
  public:
    static constexpr float kMaxSlope = kMaxShadowSlope;

    explicit InjectLightStage(const InjectLightOptions& options = {});

    /// Injects the lights of `shadows` (ShadowMapStage::lights()) with their shadow maps.
    /// `region`: only these voxels (empty: all); the others keep their radiance, so it must
    /// hold every voxel where the result can differ from the last run's (docs/stage_plan.md).
    void run(DenseVolume& volume, const ShadowMapStage& shadows, GpuTimer* timer = nullptr,
             const VoxelBox& region = {});
    /// Injects `lights`; shadows may be null (then every light is unshadowed), else it must be
    /// the stage whose maps the lights' shadow indices refer to. Timed as "inject_light".
    void run(DenseVolume& volume, std::span<const GpuLight> lights, const ShadowMapStage* shadows,
             GpuTimer* timer = nullptr, const VoxelBox& region = {});

    const InjectLightOptions& options() const { return m_options; }

  private:
    ShaderProgram& program(bool withEmission);

    InjectLightOptions m_options;
    ShaderProgram m_programs[2];  // without, with emission
    VoxelLightingBuffers m_lighting{"inject_light"};
};

}  // namespace svogi
