#pragma once
// The volume a frame renders with (docs/architecture.md, "Adding a volume"): the voxel structure
// the cones read, with its own voxel and light stages. RenderPipeline plans a frame and runs it
// over this interface alone; the dense volume (gpu/dense/dense_frame_volume.hpp) and the sparse
// voxel octree (gpu/octree/octree_frame_volume.hpp) implement it, and gpu/frame/
// volume_registry.cpp makes the one a RenderOptions names.
//
// A frame calls, in this order: updateVoxels (the voxel stages, when the geometry changed), the
// renderer's shadow maps, relight (injection, filter and more bounces, as the plan says), then
// the cone trace, which binds the volume with bindForSampling for the sampling interface of
// shaders/include/cone_tracing.glsl.

#include "core/grid/voxel_box.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/scene/bounds.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/volume/cone_options.hpp"
#include "gpu/volume/stage_plan.hpp"

#include "shaders/shared/volume_sampling_params.h"

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

namespace svogi {

/// What the voxel stages do in a frame: nothing, a full voxelization, or the dynamic part only.
enum class Revoxelize { None, Full, Dynamic };

/// The voxel stages' part of a frame's plan.
struct VoxelUpdate {
    Revoxelize what = Revoxelize::None;
    /// The box the dynamic meshes left and entered since the last voxelization.
    Bounds3f dynamicRegion;
    /// A dynamic mesh moved since the last voxelization.
    bool dynamicMoved = false;
    /// What a dynamic update voxelizes, for the plan ("the dynamic meshes only: ...").
    std::string dynamicDetail;
    /// Why the voxel stages do not run when `what` is None.
    SkipReason unchangedReason;
};

/// The light stages' part of a frame's plan: re-inject (all, a box, or only opacity), re-filter,
/// bounce again (gpu/frame/frame_plan.hpp makes it).
struct RelightPlan {
    bool voxelsRead = true;  ///< the frame reads voxels at all (else nothing below runs)
    bool inject = false;
    bool filter = false;
    bool opacityOnly = false;  ///< mode ao: no light injected
    bool bounce = false;       ///< more bounces after the filter (RenderOptions::bounces)
    VoxelBox region;           ///< empty: the whole volume
    int lastLevel = 0;         ///< coarsest mip level a cone reads (or every level)
    SkipReason injectReason, filterReason, bounceReason;
    std::string injectDetail, filterDetail;
};

/// The lights a relight injects (none for mode ao, or a scene without lights).
struct RelightLights {
    /// The lights: shadowMaps->lights() when the maps are current, else unshadowed.
    std::span<const GpuLight> lights;
    /// The shadow maps the lights' shadow indices refer to, when they are current; else null.
    const ShadowMapStage* shadowMaps = nullptr;
};

class FrameVolume {
  public:
    virtual ~FrameVolume() = default;

    /// "dense", "octree": the report's and the programs' name for it.
    virtual const char* name() const = 0;
    /// The grid the volume covers.
    virtual const VoxelGridMap& grid() const = 0;

    /// Runs the voxel stages `update` asks for, recording each in `plan`.
    virtual void updateVoxels(const GpuScene& scene, const VoxelUpdate& update, StagePlan& plan,
                              GpuTimer* timer) = 0;
    /// Runs the light stages `relight` asks for (injection, filter, `bounces` - 1 more bounces
    /// gathered with `cone`'s diffuse cones), recording each in `plan`.
    virtual void relight(const RelightPlan& relight, const RelightLights& lights,
                         const ConeTraceOptions& cone, int bounces, StagePlan& plan,
                         GpuTimer* timer) = 0;
    /// What part of the volume a filter of `relight`'s levels and region covers, for the plan;
    /// empty when it covers everything.
    virtual std::string filterScope(int lastLevel, bool regional) const = 0;
    /// The coarsest level filtered everywhere after a filter of `relight`.
    virtual int levelFilteredBy(const RelightPlan& relight) const = 0;

    /// The define that compiles the sampling interface for this volume (SVOGI_VOLUME_DENSE, ...).
    virtual ShaderDefine samplingDefine() const = 0;
    /// The mip levels the cones sample.
    virtual int samplingLevels() const = 0;
    /// Empty when the volume can be sampled; else what it lacks ("a built and filtered
    /// octree ...").
    virtual std::string samplingProblem() const = 0;
    /// Binds the volume's structures for the sampling interface and writes its own members of
    /// `params` (the caller sets the block); false, binding no structure, when it cannot be
    /// sampled yet.
    virtual bool bindForSampling(VolumeSamplingParams& params) const = 0;

    /// Appends what the volume did not allocate because no stage read it: the volume itself
    /// (`noVoxelsReason`) and, when no material of the voxels emits, its emission.
    virtual void noteMemoryLeftOut(std::vector<MemoryLeftOut>& leftOut,
                                   const SkipReason& noVoxelsReason, bool voxelEmission) const = 0;
    /// Adds the GPU bytes of each of its structures to `memory` (the report's "memory_bytes").
    virtual void addMemoryBytes(nlohmann::json& memory) const = 0;
    /// The bytes of the voxel structures proper: the volume (levels, bricks, what its build
    /// keeps), its voxelizer's sums and its injected radiance; not the bounce's scratch nor a
    /// dynamic scene's kept static sums. The one numerator of "bytes per occupied voxel", in the
    /// octree's report and in svogi bench's records alike.
    virtual std::size_t voxelStructureBytes() const = 0;
    /// The report's "volume": its structures, levels and bytes.
    virtual nlohmann::json report() const = 0;
};

}  // namespace svogi
