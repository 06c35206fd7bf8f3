#include "gpu/octree/octree_frame_volume.hpp"
#include "core/setting_names.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "gpu/octree/octree_sampling.hpp"
#include "gpu/volume/volume_grid.hpp"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <bit>
#include <utility>

namespace svogi {

namespace {

// The octree's size is known only once it is built, so before allocation only the
// resolution can be checked (11 bits per axis in a fragment record); each structure then
// checks the budget when it allocates.
VoxelGridMap checkedOctreeGrid(const Scene& scene, const OctreeFrameVolumeOptions& o) {
    SVOGI_CHECK(o.resolution <= static_cast<int>(SVOGI_FRAGMENT_MAX_RESOLUTION),
                "{}: the octree holds at most {} voxels per side (11 bits per axis)",
                settingName("res", std::to_string(o.resolution)), SVOGI_FRAGMENT_MAX_RESOLUTION);
    return gridAround(scene, o.resolution, o.gridBounds, o.shadowResolution);
}

}  // namespace

OctreeFrameVolume::OctreeFrameVolume(const Scene& scene, const OctreeFrameVolumeOptions& o)
    : m_octree(checkedOctreeGrid(scene, o), o.octree), m_inject(o.inject) {}

const OctreeVolume& octreeOf(const FrameVolume& volume) {
    const auto* octree = dynamic_cast<const OctreeFrameVolume*>(&volume);
    SVOGI_CHECK(octree != nullptr, "the frames render with the {} volume, not the octree",
                volume.name());
    return octree->octree();
}

void OctreeFrameVolume::updateVoxels(const GpuScene& scene, const VoxelUpdate& update,
                                     StagePlan& plan, GpuTimer* timer) {
    Revoxelize what = update.what;
    // A partial update needs a build that kept the static fragments (full mode keeps none).
    if (what == Revoxelize::Dynamic && !m_octree.hasDynamicPart())
        what = Revoxelize::Full;
    const bool ran = what != Revoxelize::None;
    const bool dynamic = what == Revoxelize::Dynamic;
    plan.decide(stage::kVoxelizeFragments, ran, update.unchangedReason,
                dynamic ? update.dynamicDetail : std::string());
    // What each structure stage did in a dynamic update (OctreeVolume::updateDynamic).
    const std::pair<const char*, const char*> structureStages[] = {
        {stage::kOctreeBuild, "the dynamic fragments inserted into the kept static octree"},
        {stage::kOctreeLeaves, "the dynamic fragments added to the static leaves' kept sums"},
        {stage::kOctreeCells, "the cells and brick pointers of the whole tree"}};
    for (const auto& [stage, part] : structureStages)
        plan.decide(stage, ran, update.unchangedReason, dynamic ? part : std::string());
    if (what == Revoxelize::Full)
        m_octree.build(scene, timer);
    else if (dynamic)
        m_octree.updateDynamic(scene, timer);
}

void OctreeFrameVolume::relight(const RelightPlan& relight, const RelightLights& lights,
                                const ConeTraceOptions& cone, int bounces, StagePlan& plan,
                                GpuTimer* timer) {
    plan.decide(stage::kOctreeInject, relight.inject, relight.injectReason, relight.injectDetail);
    plan.decide(stage::kOctreeFilter, relight.filter, relight.filterReason, relight.filterDetail);
    if (relight.inject)
        m_inject.run(m_octree.octree(), m_octree.cells(), m_octree.leaves(), m_octree.grid(),
                     lights.lights, lights.shadowMaps, timer, relight.region);
    if (relight.filter)
        m_octree.filter(m_inject.radiance(), timer);
    plan.decide(stage::kVoxelBounce, relight.bounce, relight.bounceReason,
                fmt::format("{} more bounces", bounces - 1));
    if (relight.bounce)
        m_bounce.run(m_octree, m_inject.radiance(), cone, bounces, timer);
}

std::string OctreeFrameVolume::filterScope(int /*lastLevel*/, bool regional) const {
    return regional ? "every node (the octree's filter is not limited to a region)" : "";
}

int OctreeFrameVolume::levelFilteredBy(const RelightPlan& /*relight*/) const {
    return std::bit_width(static_cast<unsigned>(grid().resolution())) - 1;
}

int OctreeFrameVolume::samplingLevels() const {
    return std::max(m_octree.levelCount(), 1);
}

std::string OctreeFrameVolume::samplingProblem() const {
    const OctreeFilterStage& bricks = m_octree.bricks();
    if (m_octree.levelCount() > 0 && bricks.bricksPerAxis() > 0)
        return {};
    return fmt::format("a built and filtered octree (levels {}, bricks per axis {})",
                       m_octree.levelCount(), bricks.bricksPerAxis());
}

bool OctreeFrameVolume::bindForSampling(VolumeSamplingParams& params) const {
    return svogi::bindForSampling(m_octree, params);
}

void OctreeFrameVolume::noteMemoryLeftOut(std::vector<MemoryLeftOut>& leftOut,
                                          const SkipReason& noVoxelsReason,
                                          bool voxelEmission) const {
    if (m_octree.levelCount() == 0) {
        leftOut.push_back(
            {"octree_volume", std::nullopt, noVoxelsReason, "the octree is sized when built"});
        return;
    }
    if (!voxelEmission)
        // Two words of packed fp16 per leaf slot (packLeafEmission).
        leftOut.push_back({"emission_voxels",
                           static_cast<std::size_t>(m_octree.leaves().leafCount()) * 8,
                           SkipCause::NoVoxelEmits, ""});
}

void OctreeFrameVolume::addMemoryBytes(nlohmann::json& memory) const {
    memory["octree_volume"] = m_octree.bytes();
    memory["octree_inject"] = m_inject.bytes();
    memory["voxel_bounce"] = m_bounce.bytes();
}

std::size_t OctreeFrameVolume::voxelStructureBytes() const {
    return m_octree.bytes() + m_inject.bytes();
}

nlohmann::json OctreeFrameVolume::report() const {
    nlohmann::json report = m_octree.report();
    const std::uint64_t occupied = report["occupied_leaves"].get<std::uint64_t>();
    report["voxel_structure_bytes"] = voxelStructureBytes();
    report["bytes_per_occupied_voxel"] =
        occupied > 0 ? static_cast<double>(voxelStructureBytes()) / static_cast<double>(occupied)
                     : 0.0;
    return report;
}

}  // namespace svogi
