#pragma once
// The settings of a frame (RenderOptions): the volume and its resolution, the image, the
// voxelizer, the cone model, the shadow maps, the injection and the filter, the stage plan, more
// bounces and dynamic objects. `svogi render`, the viewer and the bench fill them from their
// command lines (tools/render_arguments.hpp); RenderPipeline renders with them.

#include "core/reference/brick_format.hpp"
#include "core/scene/bounds.hpp"
#include "gpu/dense/mip_filter.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/volume/cone_options.hpp"
#include "gpu/volume/voxel_lighting.hpp"
#include "gpu/voxelize/voxelize.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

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

/// How a frame takes a moved dynamic object (core/scene/dynamic_objects.hpp): partial re-voxelizes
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
    /// (gpu/voxelize/voxelize_compute.hpp); both give the sets
    /// core/reference/conservative_voxelizer.hpp defines for the mode, up to ties.
    VoxelizeMethod voxelizer = VoxelizeMethod::Raster;
    ConeTraceOptions cone;
    ShadowMapOptions shadow;
    InjectLightOptions inject;
    MipFilterOptions mip;  ///< mip.anisotropic also allocates the directional volume levels
    /// The octree's brick pools' texel format (core/reference/brick_format.hpp); the dense
    /// volume's textures stay RGBA16F.
    BrickFormat brickFormat = BrickFormat::Rgba16f;
    /// Leave out the stages, cones, levels and voxels the image does not read (the stage
    /// plan); false runs the full plan, every stage and cone (the same image, for checking).
    bool skipUnneeded = true;
    /// Bounces of light the voxels hold (voxel_bounce: DenseBounceStage, OctreeBounceStage): 1, the
    /// injected direct light; each more gathers the voxels' own light once more (--bounces, at most
    /// 8).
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

/// The memory budget the options give the voxel structures and the shadow maps, bytes: 4 GiB
/// when memoryBudgetBytes is 0.
std::size_t memoryBudgetOf(const RenderOptions& options);

}  // namespace svogi
