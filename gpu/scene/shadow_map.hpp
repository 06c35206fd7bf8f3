#pragma once
// Stage "shadow_maps": a depth map per light, for light injection (gpu/dense/inject_light.hpp) and
// the cone tracer's direct shading (docs/architecture.md, pipeline step 4).
//
// | light                          | map                                                      |
// |--------------------------------|----------------------------------------------------------|
// | point (and sphere)             | depth cube map, 6 faces of 90 deg perspective            |
// | spot, outer angle <= 60 deg    | a layer of the planar array, perspective, fov = 2*outer  |
// | spot, outer angle > 60 deg     | depth cube map (one perspective map would be too wide)   |
// | directional                    | a layer of the planar array, orthographic around the     |
// |                                | scene's bounding sphere                                  |
// | zero intensity or black colour | none (skipped, logged): it adds no light                 |
//
// Depth: cube and spot maps store the linear distance from the light / far (written as
// gl_FragDepth), so that precision is uniform in depth and the lookup needs no projection for
// cube maps: the reference is just |p - light| / far. Directional maps store the orthographic
// depth, already linear. Both are GL_DEPTH_COMPONENT32F, compared as `reference <= stored` (lit),
// with bilinear 2x2 percentage-closer filtering by the hardware (GL_COMPARE_REF_TO_TEXTURE and
// GL_LINEAR in the sampler). Bias is applied at lookup (InjectLightOptions), not here.
// Culling is off: every triangle casts a shadow from both sides (single-sided walls, open
// meshes). Alpha-masked materials (AlphaMode::Mask) cast no shadow where their base-colour alpha
// is below the cutoff; blended ones cast a full shadow. A scene without alpha-masked materials
// is drawn by a variant that reads no material (the same depth, far cheaper per fragment).
//
// Options (ShadowMapOptions): resolution (texels per side of every map and face, default 1024),
// memory_budget_bytes (the maps together; checked before allocating, as is the device's largest
// texture and framebuffer side).
//
// Inputs:  the scene's lights and bounds (core Scene); the scene geometry (GpuScene::draw()).
// Outputs: planarMaps(): GL_TEXTURE_2D_ARRAY GL_DEPTH_COMPONENT32F, resolution^2, one layer per
//          planar map (at least one layer, cleared to 1 when unused);
//          cubeMap(i): GL_TEXTURE_CUBE_MAP GL_DEPTH_COMPONENT32F, resolution^2 per face;
//          lights(): the GpuLight of every scene light (same order), with its shadow matrices,
//          texel sizes and map indices filled in (light_types.h), for the light buffer.

#include "core/scene/bounds.hpp"
#include "core/scene/scene.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/gpu_scene.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "shaders/shared/light_types.h"
#include "shaders/shared/shadow_map_params.h"

namespace svogi {

static_assert(sizeof(GpuLight) == 160, "GpuLight must match its std430 layout");

/// Lights as the GPU sees them, in the scene's order, without shadow maps (cubeShadow and
/// planarShadowLayer -1, shadowViewProj identity). Directions are normalised; throws
/// svogi::Error for a spot or directional light without a direction.
std::vector<GpuLight> toGpuLights(std::span<const Light> lights);
std::vector<GpuLight> toGpuLights(const Scene& scene);

struct ShadowMapOptions {
    int resolution = 1024;  ///< Texels per side of each map (and of each cube face).
    /// GPU bytes the maps may take together (the pipeline's --memory-budget); 0: no limit.
    /// A run whose lights need more throws svogi::Error before allocating.
    std::size_t memoryBudgetBytes = 0;

    nlohmann::json toJson() const;
};

class ShadowMapStage {
  public:
    /// Spots with an outer cone angle above this get a cube map (radians, 60 deg).
    static constexpr float kMaxPlanarSpotAngle = 1.04719755f;
    /// Near plane of perspective maps, as a fraction of their far distance: geometry closer to
    /// the light than this casts no shadow. Depth is stored linearly, so it costs no precision.
    static constexpr float kNearFraction = 1e-4f;

    explicit ShadowMapStage(const ShadowMapOptions& options = {});

    /// Renders the map of every light of the scene (timed as "shadow_maps" when timer is not
    /// null). Throws svogi::Error when more than SVOGI_MAX_CUBE_SHADOW_MAPS lights need a cube
    /// map.
    void run(const Scene& scene, const GpuScene& gpuScene, GpuTimer* timer = nullptr);
    /// The same for explicit lights, with `bounds` the bounds of all geometry that casts shadows
    /// (directional maps are fitted around it; perspective maps reach its farthest corner).
    /// `previous`: the lights the maps were last rendered for, over the same geometry and
    /// bounds, or empty. A light equal to its previous state keeps its map (when every light
    /// keeps the map it had), so that a moved light re-renders its own map only.
    void run(std::span<const Light> lights, const Bounds3f& bounds, const GpuScene& gpuScene,
             GpuTimer* timer = nullptr, std::span<const Light> previous = {});
    /// Lights whose map the last run rendered (the others kept theirs).
    int renderedLightCount() const { return m_rendered; }

    const ShadowMapOptions& options() const { return m_options; }
    /// One GpuLight per light of the last run, with its shadow data.
    const std::vector<GpuLight>& lights() const { return m_lights; }
    /// The planar maps (spot and directional), one layer each.
    const GlTexture& planarMaps() const { return m_planar; }
    int planarMapCount() const { return m_planarCount; }
    int cubeMapCount() const { return static_cast<int>(m_cubes.size()); }
    const GlTexture& cubeMap(int index) const;
    /// Binds the planar array at SVOGI_PLANAR_SHADOW_UNIT and the cube maps at
    /// SVOGI_CUBE_SHADOW_UNIT + i, and a 1x1 cube map (depth 1: lit) at the cube units no
    /// light uses, so that every element of the sampler array is a complete depth cube map
    /// whatever other stages left on those units (a shadow sampler reading a colour or
    /// incomplete texture is undefined, even in a branch the GPU masks off). The maps carry
    /// their own depth-compare state
    /// (GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL, bilinear), so no sampler object is left bound to
    /// those units for later stages to trip over; sample them with shadow samplers only.
    void bindForSampling() const;
    /// Binds the same maps as plain depth textures (no comparison, nearest texel: a sampler
    /// object of this stage's) at SVOGI_PLANAR_DEPTH_UNIT and SVOGI_CUBE_DEPTH_UNIT + i, for the
    /// blocker search of soft shadows (shaders/include/soft_shadow.glsl). The sampler object
    /// overrides the maps' compare state on those units only; releaseDepthSampling() unbinds it
    /// again, so that no later stage inherits it.
    void bindDepthForSampling() const;
    static void releaseDepthSampling();
    /// Per light: name, map kind ("cube", "planar", "none"), index; resolution and bytes.
    nlohmann::json report() const;
    /// GPU bytes of all maps.
    std::size_t bytes() const;
    /// Whether a run has allocated the maps (a frame that reads no shadow makes none).
    bool allocated() const { return static_cast<bool>(m_planar); }
    /// What run() would allocate for these lights: the planar layers (at least one) and the
    /// cube maps, 4 bytes per texel (the stage plan reports it when the stage is left out).
    static std::size_t bytesFor(std::span<const Light> lights, const ShadowMapOptions& options);

    /// The view-projection matrices of the six cube faces (+x, -x, +y, -y, +z, -z, as GL's cube
    /// map faces) of a light at `position`: rendering a face with its matrix gives the image that
    /// a samplerCube lookup of direction (p - position) reads.
    static std::array<glm::mat4, 6> cubeFaceViewProjections(const glm::vec3& position,
                                                            float nearDistance, float farDistance);

  private:
    void allocate(int planarLayers, int cubeMaps);
    /// Throws svogi::Error naming --shadow-res when these maps are over the memory budget.
    void checkBudget(int planarLayers, int cubeMaps) const;
    /// The program that draws `gpuScene`'s depth: the depth-only one, or the alpha-mask one
    /// where a material of the scene is masked.
    const ShaderProgram& programFor(const GpuScene& gpuScene);
    void renderLayer(const GlTexture& texture, int layer, const glm::mat4& viewProj,
                     const glm::vec3& lightPosition, float depthPerMetre, bool radial,
                     const GpuScene& gpuScene);

    ShadowMapOptions m_options;
    // Writes the depth alone; the alpha-mask program (SVOGI_SHADOW_ALPHA_MASK, compiled at
    // first use) reads each fragment's material to cut out masked texels, where the scene has
    // such a material.
    ShaderProgram m_depthProgram;
    ShaderProgram m_alphaMaskProgram;
    UniformBlock<ShadowMapParams> m_params;  // set before each map or cube face
    GlFramebuffer m_framebuffer;
    GlTexture m_planar;
    int m_rendered = 0;
    int m_planarCount = 0;
    std::vector<GlTexture> m_cubes;
    GlTexture m_unusedCube;    // bound to the cube units no light uses (see bindForSampling)
    GlSampler m_depthSampler;  // plain depth reads (bindDepthForSampling)
    std::vector<GpuLight> m_lights;
    std::vector<std::string> m_names;
};

}  // namespace svogi
