#pragma once
// One frame as a plain sequence of stages over the volume the options name (FrameVolume,
// gpu/volume/frame_volume.hpp; docs/architecture.md):
//   the volume's voxel stages -> shadow_maps -> the volume's light stages -> gbuffer ->
//   cone_trace -> indirect_filter
// A stage, a cone and a mip level run only when the frame's image reads them, and a structure
// is allocated only once a frame reads it (gpu/frame/frame_needs.hpp, frame_plan.hpp); the plan
// says why the others were left out and what memory that saved (docs/stage_plan.md). A full
// plan (skipUnneeded false) runs everything, to check that the skips leave the image as it is.

#include "core/io/image.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "core/scene/scene.hpp"
#include "gpu/frame/cone_trace.hpp"
#include "gpu/frame/frame_needs.hpp"
#include "gpu/frame/frame_plan.hpp"
#include "gpu/frame/indirect_filter.hpp"
#include "gpu/frame/render_options.hpp"
#include "gpu/frame/shadow_map_schedule.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gbuffer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/volume/frame_volume.hpp"
#include "gpu/volume/stage_plan.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace svogi {

class RenderPipeline {
  public:
    /// Uploads the scene and allocates every structure; throws svogi::Error for bad settings
    /// before any large allocation. The pipeline keeps its own copy of the scene.
    RenderPipeline(const Scene& scene, const RenderOptions& options);
    /// Over a shared scene (the viewer's split view); its owner says what changed in it
    /// (markLightsChanged, markMaterialsChanged, dynamicMeshMoved).
    RenderPipeline(std::shared_ptr<Scene> scene, const RenderOptions& options);
    ~RenderPipeline();

    /// Renders one frame with the stages the frame needs.
    void renderFrame();
    /// Lights moved or changed: the next frame re-injects, without re-voxelizing (only the
    /// box of the lights that differ from the injected ones, when that box is bounded).
    void markLightsChanged() {
        m_radiance.lightsDirty = true;
        m_shadowMaps.markLightsChanged();
    }
    /// Geometry or materials changed: the next frame re-voxelizes.
    void markGeometryChanged() {
        m_geometryDirty = m_radiance.lightsDirty = true;
        m_shadowMaps.markGeometryChanged();
    }
    /// Materials of scene() were edited: re-uploads them, and the next frame re-voxelizes
    /// (the voxels hold albedo and emission).
    void markMaterialsChanged();
    /// Moves dynamic mesh `mesh` (Mesh::dynamic) by `delta` metres, in scene() and on the GPU;
    /// the next frame that reads voxels re-voxelizes only the dynamic meshes (partial) or
    /// everything (full), and re-lights. svogi::Error for a mesh that is not dynamic.
    void translateDynamic(std::size_t mesh, const glm::vec3& delta);
    /// Dynamic mesh `mesh` of the shared scene was moved by `delta` metres from `left` (its
    /// bounds before): uploads it and plans as translateDynamic does.
    void dynamicMeshMoved(std::size_t mesh, const Bounds3f& left, const glm::vec3& delta);
    /// Places every dynamic mesh at `offset` from where it was loaded (a path's point).
    void setDynamicOffset(const glm::vec3& offset);
    /// The offset of the dynamic meshes from where they were loaded (of mesh `mesh`).
    glm::vec3 dynamicOffset(std::size_t mesh) const { return m_dynamic.offset(mesh); }
    /// The camera of the next frames (the viewer's orbit and fly camera); only the G-buffer
    /// and the trace depend on it.
    void setCamera(const Camera& camera);
    /// The camera of the frames: options().camera of the scene until setCamera.
    const Camera& viewCamera() const { return m_viewCamera; }
    /// Renders the next frames at width x height (the viewer traces fewer pixels while the
    /// camera moves): reallocates the G-buffer and the trace image, nothing else.
    void setImageSize(int width, int height);
    Scene& scene() { return *m_scene; }
    RenderOptions& options() { return m_options; }

    /// The last frame, linear RGBA (top row first).
    Image readImage() const;
    /// The stage decisions of the last frame.
    const std::vector<StageDecision>& stagePlan() const { return m_plan.decisions(); }
    /// The decision about `stage` in the last frame; throws svogi::Error when it has none.
    const StageDecision& decision(const std::string& stage) const { return m_plan.decision(stage); }
    /// What the last frame's plan left unallocated.
    const std::vector<MemoryLeftOut>& memoryLeftOut() const { return m_leftOut; }
    /// The volume the frames render with (denseVolumeOf and octreeOf, in gpu/dense and
    /// gpu/octree, give its structures to tests and tools).
    const FrameVolume& frameVolume() const { return *m_volume; }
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
    void runVolumeStages(const FrameNeeds& needs, Revoxelize revoxelize,
                         const RelightPlan& relight);
    void noteMemoryLeftOut(const FrameNeeds& needs);
    void runConeTrace(const FrameNeeds& needs);
    // A dynamic mesh moved in the scene: its positions on the GPU, the light and shadows stale.
    void uploadMovedMesh(std::size_t mesh);

    std::shared_ptr<Scene> m_scene;  // never null; shared with the viewer's other pipeline
    RenderOptions m_options;
    Camera m_viewCamera;
    CameraMatrices m_camera;
    GpuScene m_gpuScene;
    std::unique_ptr<FrameVolume> m_volume;
    ShadowMapSchedule m_shadowMaps;
    GBufferStage m_gbuffer;
    ConeTraceStage m_coneTrace;
    IndirectFilterStage m_indirectFilter;
    GlBuffer m_lights;
    GpuTimer m_timer;
    StagePlan m_plan;
    std::vector<MemoryLeftOut> m_leftOut;
    bool m_geometryDirty = true;  // the voxels' static attributes are stale
    DynamicMotion m_dynamic;      // the dynamic meshes' moves since the last voxelization
    // What the voxels' radiance holds (m_radiance.lightsDirty: a light or the geometry changed).
    RadianceState m_radiance;
    int m_frames = 0;
};

}  // namespace svogi
