#pragma once
// One frame as a plain sequence of stages (docs/architecture.md), over one of two volumes:
//   dense:  voxelize -> shadow_maps -> inject_light -> mip_filter -> gbuffer -> cone_trace
//   octree: voxelize_fragments -> octree_build -> octree_leaves -> octree_neighbours ->
//           shadow_maps -> octree_inject -> octree_filter -> gbuffer -> cone_trace
// Only the chosen volume's structures are allocated, and only once a frame reads them.
// A stage, a cone and a mip level run only when the frame's image reads them
// (gpu/frame/frame_needs.hpp, docs/stage_plan.md), and the plan says why the others were left
// out and what memory that saved: the static voxel attributes are rebuilt only when geometry
// changed; shadow maps, injection and filtering only when a light or the geometry changed, and a
// moved light with a bounded reach re-injects and re-filters only the box it reaches; the voxel
// stages not at all for the views that read no voxel; the terms a mode does not show are not
// traced; the specular cone only for glossy materials; the emission path only for emissive
// ones; shadow maps only when a light's shadows are read. A full plan (skipUnneeded false)
// runs everything, to check that the skips leave the image as it is.

#include "core/scene.hpp"
#include "core/voxel_box.hpp"
#include "gpu/dense/dense_volume.hpp"
#include "gpu/dense/inject_light.hpp"
#include "gpu/dense/mip_filter.hpp"
#include "gpu/dense/voxelize.hpp"
#include "gpu/frame/cone_trace.hpp"
#include "gpu/frame/frame_needs.hpp"
#include "gpu/frame/gbuffer.hpp"
#include "gpu/frame/gpu_scene.hpp"
#include "gpu/frame/indirect_filter.hpp"
#include "gpu/frame/shadow_map.hpp"
#include "gpu/frame/voxel_bounce.hpp"
#include "gpu/octree/octree_inject.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "gpu/platform/gpu_timer.hpp"

#include "core/image.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace svogi {

/// The voxel structure cone tracing reads: the step-2 dense textures or the sparse octree.
enum class VolumeKind { Dense, Octree };
/// "dense", "octree".
const char* toString(VolumeKind kind);
/// "dense" or "octree"; throws svogi::Error naming the value otherwise.
VolumeKind parseVolumeKind(const std::string& name);

/// The largest radiance the voxels hold: they keep it as fp16 (RGBA16F textures, the leaves'
/// packed emission), where more is infinity. A material emitting more is refused before the
/// frame (it used to be clamped to this without a word), and so is the viewer's edit.
inline constexpr float kLargestVoxelRadiance = 65504.0f;

/// How a frame takes a moved dynamic object (core/dynamic_objects.hpp): partial re-voxelizes
/// only the dynamic meshes into their own part of the volume (the static part is kept); full
/// re-voxelizes and rebuilds everything, as any other geometry change (for comparison).
enum class DynamicUpdate { Partial, Full };
/// "partial", "full".
const char* toString(DynamicUpdate update);
/// "partial" or "full"; throws svogi::Error naming the value otherwise.
DynamicUpdate parseDynamicUpdate(const std::string& name);

struct RenderOptions {
    /// The voxel structure; mip.anisotropic gives either one 6-direction voxels above the
    /// finest level (the dense volume's directional mips, the octree's directional bricks).
    VolumeKind volume = VolumeKind::Octree;
    int resolution = 128;  ///< voxels per side of the volume, a power of two
    int width = 512;       ///< image width, pixels
    int height = 512;      ///< image height, pixels
    int camera = 0;        ///< index into Scene::cameras
    /// GPU memory the voxel structures may use, bytes; 0 = 4 GiB.
    std::size_t memoryBudgetBytes = 0;
    /// Voxelizer coverage for either volume: thin (plain rasterization) or conservative.
    VoxelizeMode voxelize = VoxelizeMode::Thin;
    /// How either volume finds its voxels: the rasterizer or the compute voxelizer
    /// (gpu/dense/voxelize_compute.hpp); both give the sets core/conservative_voxelizer.hpp
    /// defines for the mode, up to ties.
    VoxelizeMethod voxelizer = VoxelizeMethod::Raster;
    ConeTraceOptions cone;
    ShadowMapOptions shadow;
    InjectLightOptions inject;
    MipFilterOptions mip;  ///< mip.anisotropic also allocates the directional volume levels
    /// Leave out the stages, cones, levels and voxels the image does not read (the stage
    /// plan); false runs the full plan, every stage and cone (the same image, for checking).
    bool skipUnneeded = true;
    /// Bounces of light the voxels hold (VoxelBounceStage): 1, the injected direct light; each
    /// more gathers the voxels' own light once more (--bounces, at most 8).
    int bounces = 1;
    /// How a moved dynamic object is voxelized again (--dynamic-update).
    DynamicUpdate dynamicUpdate = DynamicUpdate::Partial;
    /// The box the voxel grid is placed around instead of the scene's bounds (it must hold
    /// them): the box a dynamic object's path sweeps (ObjectPath::sweep), so that it stays in
    /// the grid wherever it moves. Empty: the scene's bounds.
    Bounds3f gridBounds;

    /// Throws svogi::Error naming the setting for a value that cannot work.
    void validate() const;
    nlohmann::json toJson() const;
};

/// Whether a stage ran in the last frame, and why not when it did not; `detail` says what part
/// of its work a stage that ran did, when it did not do all of it.
struct StageDecision {
    std::string stage;
    bool ran = false;
    std::string reason;
    std::string detail;
};

/// GPU memory the plan did not allocate: a structure that only a left-out stage reads.
struct MemoryLeftOut {
    std::string structure;
    std::optional<std::size_t> bytes;  ///< none when it is sized only when built (the octree)
    std::string reason;
};

class RenderPipeline {
  public:
    /// Uploads the scene and allocates every structure; throws svogi::Error for bad settings
    /// before any large allocation.
    RenderPipeline(const Scene& scene, const RenderOptions& options);

    /// Renders one frame with the stages the frame needs.
    void renderFrame();
    /// Lights moved or changed: the next frame re-injects, without re-voxelizing (only the
    /// box of the lights that differ from the injected ones, when that box is bounded).
    void markLightsChanged() { m_lightsDirty = m_shadowMapsDirty = true; }
    /// Geometry or materials changed: the next frame re-voxelizes.
    void markGeometryChanged() {
        m_geometryDirty = m_lightsDirty = m_shadowMapsDirty = m_shadowGeometryDirty = true;
    }
    /// Materials of scene() were edited: re-uploads them, and the next frame re-voxelizes
    /// (the voxels hold albedo and emission).
    void markMaterialsChanged();
    /// Moves dynamic mesh `mesh` (Mesh::dynamic) by `delta` metres, in scene() and on the GPU;
    /// the next frame that reads voxels re-voxelizes only the dynamic meshes (partial) or
    /// everything (full), and re-lights. svogi::Error for a mesh that is not dynamic.
    void translateDynamic(std::size_t mesh, const glm::vec3& delta);
    /// Places every dynamic mesh at `offset` from where it was loaded (a path's point).
    void setDynamicOffset(const glm::vec3& offset);
    /// The offset of the dynamic meshes from where they were loaded (of mesh `mesh`).
    glm::vec3 dynamicOffset(std::size_t mesh) const;
    /// The camera of the next frames (the viewer's orbit and fly camera); only the G-buffer
    /// and the trace depend on it.
    void setCamera(const Camera& camera);
    /// The camera of the frames: options().camera of the scene until setCamera.
    const Camera& viewCamera() const { return m_viewCamera; }
    /// Renders the next frames at width x height (the viewer traces fewer pixels while the
    /// camera moves): reallocates the G-buffer and the trace image, nothing else.
    void setImageSize(int width, int height);
    Scene& scene() { return m_scene; }
    RenderOptions& options() { return m_options; }

    /// The last frame, linear RGBA (top row first).
    Image readImage() const;
    /// The stage decisions of the last frame.
    const std::vector<StageDecision>& stagePlan() const { return m_plan; }
    /// The decision about `stage` in the last frame; throws svogi::Error when it has none.
    const StageDecision& decision(const std::string& stage) const;
    /// What the last frame's plan left unallocated.
    const std::vector<MemoryLeftOut>& memoryLeftOut() const { return m_leftOut; }
    /// The dense volume; throws svogi::Error when the pipeline uses the octree or has not
    /// allocated it (no frame has read voxels yet).
    const DenseVolume& volume() const;
    /// The octree; throws svogi::Error when the pipeline uses the dense volume.
    const OctreeVolume& octree() const;
    const GBufferStage& gbuffer() const { return m_gbuffer; }
    const ConeTraceStage& coneTrace() const { return m_coneTrace; }
    const CameraMatrices& camera() const { return m_camera; }
    GpuTimer& timer() { return m_timer; }
    /// Options, scene statistics, the stage plan, GPU and CPU ms per stage, GPU bytes per
    /// structure.
    nlohmann::json report();
    /// GPU bytes per structure (report()'s "memory_bytes").
    nlohmann::json memoryBytes() const;
    /// The sum of memoryBytes().
    std::size_t memoryTotalBytes() const;

  private:
    // The dense path's structures, made only for VolumeKind::Dense; the volume's textures are
    // allocated at the first frame that reads voxels (its size is checked at construction).
    struct DensePath {
        DensePath(const Scene& scene, const RenderOptions& options);
        /// The volume, allocated on the first call.
        DenseVolume& allocated();
        VoxelizeStage voxelize;  // before grid: its limits are checked before allocation
        VoxelGridMap grid;
        bool emission;
        std::size_t budget;
        bool anisotropic;
        std::optional<DenseVolume> volume;
        InjectLightStage inject;
        MipFilterStage mipFilter;
    };
    // The octree path's structures, allocated only for VolumeKind::Octree.
    struct OctreePath {
        OctreePath(const Scene& scene, const RenderOptions& options);
        OctreeVolume volume;
        OctreeInjectStage inject;
    };

    // What one frame's light stages do: re-inject (all, a box, or only opacity), re-filter.
    struct RelightPlan {
        bool inject = false;
        bool filter = false;
        bool opacityOnly = false;  // mode ao: no light injected
        bool bounce = false;       // more bounces after the filter (RenderOptions::bounces)
        VoxelBox region;           // empty: the whole volume
        int lastLevel = 0;         // coarsest mip level filtered (the dense volume)
        std::string injectReason, filterReason, injectDetail, filterDetail, bounceReason;
    };

    void decide(const std::string& stage, bool run, const std::string& reasonIfSkipped,
                const std::string& detail = {});
    const VoxelGridMap& grid() const;
    int volumeLevels() const;
    // The light stages' plan for this frame (frame_needs.hpp, core/light_reach.hpp).
    RelightPlan planRelight(const FrameNeeds& needs, bool revoxelize) const;
    void runShadowMaps(const FrameNeeds& needs);
    // What the voxel stages do this frame: nothing, a full voxelization, or the dynamic part.
    enum class Revoxelize { None, Full, Dynamic };
    Revoxelize planRevoxelize(const FrameNeeds& needs) const;
    void runDenseStages(const FrameNeeds& needs, Revoxelize revoxelize, const RelightPlan& relight);
    void runOctreeStages(const FrameNeeds& needs, Revoxelize revoxelize,
                         const RelightPlan& relight);
    std::string dynamicDetail() const;
    void noteRelight(const RelightPlan& relight);
    void noteMemoryLeftOut(const FrameNeeds& needs);
    void runConeTrace(const FrameNeeds& needs);

    Scene m_scene;
    RenderOptions m_options;
    Camera m_viewCamera;
    CameraMatrices m_camera;
    GpuScene m_gpuScene;
    std::unique_ptr<DensePath> m_dense;  // exactly one of m_dense and m_octree is set
    std::unique_ptr<OctreePath> m_octree;
    ShadowMapStage m_shadowMaps;
    GBufferStage m_gbuffer;
    ConeTraceStage m_coneTrace;
    IndirectFilterStage m_indirectFilter;
    VoxelBounceStage m_bounce;
    GlBuffer m_lights;
    GpuTimer m_timer;
    std::vector<StageDecision> m_plan;
    std::vector<MemoryLeftOut> m_leftOut;
    bool m_geometryDirty = true;    // the voxels' static attributes are stale
    bool m_lightsDirty = true;      // the voxels' radiance is stale (a light or the geometry)
    bool m_shadowMapsDirty = true;  // the shadow maps are stale
    // The geometry changed since the shadow maps were made (else only the lights that differ
    // from m_shadowMapLights need a new map).
    bool m_shadowGeometryDirty = true;
    std::vector<Light> m_shadowMapLights;
    // Dynamic objects: moved since the last voxelization, the box they were and are in since
    // then, and each mesh's offset from where it was loaded.
    bool m_dynamicMoved = false;
    Bounds3f m_dynamicRegion;
    std::vector<glm::vec3> m_dynamicOffsets;
    // What the voxels' radiance holds: the lights and the settings it was injected with,
    // whether it is opacity only, and the coarsest mip level filtered everywhere (-1: none).
    std::vector<Light> m_injectedLights;
    nlohmann::json m_injectedSettings;
    bool m_injectedOpacityOnly = false;
    int m_filteredLevel = -1;
    int m_frames = 0;
};

}  // namespace svogi
