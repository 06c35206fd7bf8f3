#pragma once
// The dense baseline as the volume of a frame (FrameVolume, gpu/volume/frame_volume.hpp):
//   voxelize -> [shadow maps] -> inject_light -> mip_filter -> voxel_bounce
// over the textures of DenseVolume, allocated at the first frame that reads voxels (its size is
// checked at construction, before any large allocation). The static meshes' sums are kept for
// the partial update of dynamic objects; a moved light with a bounded reach re-injects and
// re-filters only the texels it reaches.

#include "core/scene/scene.hpp"
#include "gpu/dense/dense_bounce.hpp"
#include "gpu/dense/inject_light.hpp"
#include "gpu/dense/mip_filter.hpp"
#include "gpu/volume/frame_volume.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"

#include <optional>

namespace svogi {

struct DenseFrameVolumeOptions {
    int resolution = 128;         ///< voxels per side, a power of two
    Bounds3f gridBounds;          ///< the box the grid must hold beside the scene (empty: none)
    int shadowResolution = 1024;  ///< for the precision check of the grid's placement
    std::size_t memoryBudgetBytes = std::size_t{4} << 30;
    VoxelizeOptions voxelize;
    InjectLightOptions inject;
    MipFilterOptions mip;  ///< mip.anisotropic also allocates the directional levels
    /// Dynamic objects updated in part: the static meshes' sums are kept (else a move
    /// re-voxelizes everything).
    bool keepStaticPart = true;
};

class DenseFrameVolume final : public FrameVolume {
  public:
    /// Checks the settings and the memory the volume will take; allocates nothing large.
    DenseFrameVolume(const Scene& scene, const DenseFrameVolumeOptions& options);

    /// The volume's textures; throws svogi::Error when no frame has read voxels yet.
    const DenseVolume& volume() const;

    const char* name() const override { return "dense"; }
    const VoxelGridMap& grid() const override { return m_grid; }
    void updateVoxels(const GpuScene& scene, const VoxelUpdate& update, StagePlan& plan,
                      GpuTimer* timer) override;
    void relight(const RelightPlan& relight, const RelightLights& lights,
                 const ConeTraceOptions& cone, int bounces, StagePlan& plan,
                 GpuTimer* timer) override;
    std::string filterScope(int lastLevel, bool regional) const override;
    int levelFilteredBy(const RelightPlan& relight) const override { return relight.lastLevel; }
    ShaderDefine samplingDefine() const override { return {"SVOGI_VOLUME_DENSE", "1"}; }
    int samplingLevels() const override;
    std::string samplingProblem() const override;
    bool bindForSampling(VolumeSamplingParams& params) const override;
    void noteMemoryLeftOut(std::vector<MemoryLeftOut>& leftOut, const SkipReason& noVoxelsReason,
                           bool voxelEmission) const override;
    void addMemoryBytes(nlohmann::json& memory) const override;
    std::size_t voxelStructureBytes() const override;
    nlohmann::json report() const override;

  private:
    DenseVolume& allocated();

    VoxelizeStage m_voxelize;  // before the grid: its limits are checked before allocation
    VoxelGridMap m_grid;
    bool m_emission;
    bool m_keepStatic;  // the scene has dynamic meshes, updated in part
    std::size_t m_budget;
    bool m_anisotropic;
    std::optional<DenseVolume> m_volume;
    InjectLightStage m_inject;
    MipFilterStage m_mipFilter;
    DenseBounceStage m_bounce;
};

/// The dense volume's textures of a frame's volume (for tests and tools); throws svogi::Error
/// when the frame renders with another volume, or no frame has read voxels yet.
const DenseVolume& denseVolumeOf(const FrameVolume& volume);

}  // namespace svogi
