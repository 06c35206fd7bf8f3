#include "gpu/dense/dense_frame_volume.hpp"
#include "core/setting_names.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "core/scene/scene_lighting.hpp"
#include "gpu/dense/dense_sampling.hpp"
#include "gpu/volume/volume_grid.hpp"

#include <algorithm>
#include <bit>

namespace svogi {

namespace {

// The dense grid, checked before anything is allocated: a bad resolution fails here, with the
// voxelizer's and the volume's limits, rather than halfway through the set-up.
VoxelGridMap checkedDenseGrid(const Scene& scene, const DenseFrameVolumeOptions& o,
                              const VoxelizeStage& vox) {
    const bool emission = hasVoxelEmission(scene);
    vox.checkSettings(o.resolution, emission);
    // Dynamic objects updated in part keep the static meshes' sums of the whole grid.
    const bool keepsStatic = hasDynamicMeshes(scene) && o.keepStaticPart;
    const std::size_t need =
        denseVolumeBytes(o.resolution, emission, o.mip.anisotropic) +
        vox.accumulatorBytesFor(o.resolution, emission) +
        (keepsStatic ? VoxelizeStage::accumulatorBytes(o.resolution, emission, o.resolution) : 0);
    SVOGI_CHECK(need <= o.memoryBudgetBytes,
                "{}: the dense volume and its voxelization need {:.1f} MiB, over the memory "
                "budget of {:.1f} MiB",
                settingName("res", std::to_string(o.resolution)),
                static_cast<double>(need) / 1048576.0,
                static_cast<double>(o.memoryBudgetBytes) / 1048576.0);
    return gridAround(scene, o.resolution, o.gridBounds, o.shadowResolution);
}

}  // namespace

DenseFrameVolume::DenseFrameVolume(const Scene& scene, const DenseFrameVolumeOptions& o)
    : m_voxelize(o.voxelize),
      m_grid(checkedDenseGrid(scene, o, m_voxelize)),
      m_emission(hasVoxelEmission(scene)),
      m_keepStatic(hasDynamicMeshes(scene) && o.keepStaticPart),
      m_budget(o.memoryBudgetBytes),
      m_anisotropic(o.mip.anisotropic),
      m_inject(o.inject),
      m_mipFilter(o.mip) {}

DenseVolume& DenseFrameVolume::allocated() {
    if (!m_volume)
        m_volume = DenseVolume::allocate(m_grid, m_emission, m_budget, m_anisotropic);
    return *m_volume;
}

const DenseVolume& DenseFrameVolume::volume() const {
    SVOGI_CHECK(m_volume.has_value(),
                "the dense volume is not allocated: no frame has read voxels yet");
    return *m_volume;
}

const DenseVolume& denseVolumeOf(const FrameVolume& volume) {
    const auto* dense = dynamic_cast<const DenseFrameVolume*>(&volume);
    SVOGI_CHECK(dense != nullptr, "the frames render with the {} volume, not the dense volume",
                volume.name());
    return dense->volume();
}

void DenseFrameVolume::updateVoxels(const GpuScene& scene, const VoxelUpdate& update,
                                    StagePlan& plan, GpuTimer* timer) {
    std::string detail;
    if (update.what == Revoxelize::Full) {
        // A scene with dynamic meshes keeps its static sums for the partial updates.
        m_voxelize.run(scene, allocated(), timer,
                       m_keepStatic ? VoxelizeUpdate::KeepStatic : VoxelizeUpdate::Full);
        if (update.dynamicMoved && !m_keepStatic)
            detail = fmt::format("everything: a dynamic mesh moved ({})",
                                 settingName("dynamic-update", "full"));
    } else if (update.what == Revoxelize::Dynamic) {
        const VoxelBox box = voxelBoxOf(m_grid, update.dynamicRegion, 1);
        m_voxelize.run(scene, allocated(), timer, VoxelizeUpdate::Dynamic, box);
        const glm::ivec3 size = box.size();
        detail = fmt::format("{}; resolved {}x{}x{} voxels of {}^3, the box they left and entered",
                             update.dynamicDetail, size.x, size.y, size.z, m_grid.resolution());
    }
    plan.decide(stage::kVoxelize, update.what != Revoxelize::None, update.unchangedReason, detail);
}

void DenseFrameVolume::relight(const RelightPlan& relight, const RelightLights& lights,
                               const ConeTraceOptions& cone, int bounces, StagePlan& plan,
                               GpuTimer* timer) {
    plan.decide(stage::kInjectLight, relight.inject, relight.injectReason, relight.injectDetail);
    plan.decide(stage::kMipFilter, relight.filter, relight.filterReason, relight.filterDetail);
    if (relight.inject)
        m_inject.run(allocated(), lights.lights, lights.shadowMaps, timer, relight.region);
    if (relight.filter)
        m_mipFilter.run(allocated(), timer, MipFilterScope{relight.lastLevel, relight.region});
    plan.decide(stage::kVoxelBounce, relight.bounce, relight.bounceReason,
                fmt::format("{} more bounces", bounces - 1));
    if (relight.bounce)
        m_bounce.run(allocated(), m_mipFilter, cone, bounces, timer);
}

std::string DenseFrameVolume::filterScope(int lastLevel, bool regional) const {
    const int count = static_cast<int>(std::bit_width(static_cast<unsigned>(m_grid.resolution())));
    const int last = std::max(count - 1, 0);
    std::string levels;
    if (lastLevel < last)
        levels = fmt::format("levels 1 to {} of {}: no cone reads a coarser one", lastLevel, last);
    const std::string where = regional ? "the texels above the injected box" : "";
    return levels.empty() || where.empty() ? levels + where : levels + "; " + where;
}

int DenseFrameVolume::samplingLevels() const {
    return volume().levels();
}

std::string DenseFrameVolume::samplingProblem() const {
    return m_volume ? std::string() : std::string("an allocated dense volume");
}

bool DenseFrameVolume::bindForSampling(VolumeSamplingParams& params) const {
    if (!m_volume) {
        params.anisotropic = 0;  // nothing to sample yet
        return false;
    }
    svogi::bindForSampling(*m_volume, params);
    return true;
}

void DenseFrameVolume::noteMemoryLeftOut(std::vector<MemoryLeftOut>& leftOut,
                                         const SkipReason& noVoxelsReason,
                                         bool voxelEmission) const {
    const int n = m_grid.resolution();
    if (!m_volume) {
        const std::size_t bytes = denseVolumeBytes(n, m_emission, m_anisotropic) +
                                  m_voxelize.accumulatorBytesFor(n, m_emission);
        leftOut.push_back({"dense_volume", bytes, noVoxelsReason, ""});
    }
    if (!voxelEmission) {
        const auto voxels =
            static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
        // RGBA16F per voxel, and the voxelizer's emission sums.
        const std::size_t accumulator =
            m_voxelize.accumulatorBytesFor(n, true) - m_voxelize.accumulatorBytesFor(n, false);
        leftOut.push_back(
            {"emission_voxels", voxels * 8 + accumulator, SkipCause::NoVoxelEmits, ""});
    }
}

void DenseFrameVolume::addMemoryBytes(nlohmann::json& memory) const {
    memory["dense_volume"] = m_volume ? m_volume->bytes() : 0;
    const std::size_t kept = m_voxelize.staticSumsBytes();
    memory["voxelize_accumulator"] = m_voxelize.bytes() - kept;
    if (kept > 0)
        memory["voxelize_static_sums"] = kept;  // dynamic objects: the static part's sums
    memory["voxel_bounce"] = m_bounce.bytes();
}

std::size_t DenseFrameVolume::voxelStructureBytes() const {
    return (m_volume ? m_volume->bytes() : 0) + m_voxelize.bytes() - m_voxelize.staticSumsBytes();
}

nlohmann::json DenseFrameVolume::report() const {
    return m_volume ? m_volume->memoryReport()
                    : nlohmann::json{{"kind", "dense"}, {"allocated", false}};
}

}  // namespace svogi
