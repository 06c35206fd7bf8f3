#pragma once
// The sparse voxel octree as the volume of a frame (FrameVolume, gpu/volume/frame_volume.hpp):
//   voxelize_fragments -> octree_build -> octree_leaves -> octree_cells -> [shadow maps] ->
//   octree_inject -> octree_filter -> voxel_bounce
// Its size is known only once it is built, so before allocation only the resolution is checked;
// each structure checks the memory budget when it allocates. A moved dynamic object is inserted
// into a restored copy of the static octree (OctreeVolume::updateDynamic); the filter always
// covers every node.

#include "core/scene/scene.hpp"
#include "gpu/octree/octree_bounce.hpp"
#include "gpu/octree/octree_inject.hpp"
#include "gpu/octree/octree_volume.hpp"
#include "gpu/volume/frame_volume.hpp"

namespace svogi {

struct OctreeFrameVolumeOptions {
    int resolution = 128;         ///< voxels per side, a power of two, at most 2048
    Bounds3f gridBounds;          ///< the box the grid must hold beside the scene (empty: none)
    int shadowResolution = 1024;  ///< for the precision check of the grid's placement
    OctreeVolumeOptions octree;
    InjectLightOptions inject;
};

class OctreeFrameVolume final : public FrameVolume {
  public:
    OctreeFrameVolume(const Scene& scene, const OctreeFrameVolumeOptions& options);

    const OctreeVolume& octree() const { return m_octree; }

    const char* name() const override { return "octree"; }
    const VoxelGridMap& grid() const override { return m_octree.grid(); }
    void updateVoxels(const GpuScene& scene, const VoxelUpdate& update, StagePlan& plan,
                      GpuTimer* timer) override;
    void relight(const RelightPlan& relight, const RelightLights& lights,
                 const ConeTraceOptions& cone, int bounces, StagePlan& plan,
                 GpuTimer* timer) override;
    std::string filterScope(int lastLevel, bool regional) const override;
    int levelFilteredBy(const RelightPlan& relight) const override;
    ShaderDefine samplingDefine() const override { return {"SVOGI_VOLUME_OCTREE", "1"}; }
    int samplingLevels() const override;
    std::string samplingProblem() const override;
    bool bindForSampling(VolumeSamplingParams& params) const override;
    void noteMemoryLeftOut(std::vector<MemoryLeftOut>& leftOut, const SkipReason& noVoxelsReason,
                           bool voxelEmission) const override;
    void addMemoryBytes(nlohmann::json& memory) const override;
    std::size_t voxelStructureBytes() const override;
    nlohmann::json report() const override;

  private:
    OctreeVolume m_octree;
    OctreeInjectStage m_inject;
    OctreeBounceStage m_bounce;
};

/// The octree of a frame's volume (for tests and tools); throws svogi::Error when the frame
/// renders with another volume.
const OctreeVolume& octreeOf(const FrameVolume& volume);

}  // namespace svogi
