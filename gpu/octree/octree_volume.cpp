#include "gpu/octree/octree_volume.hpp"

#include "core/error.hpp"
#include "gpu/voxelize/dense_volume.hpp"

#include "shaders/shared/octree_types.h"

#include <cstdint>
#include <vector>

namespace svogi {

namespace {

// Every stage of the octree gets the volume's budget as its own.
template <typename StageOptions>
StageOptions withBudget(const OctreeVolumeOptions& o) {
    StageOptions options;
    options.memoryBudgetBytes = o.memoryBudgetBytes;
    return options;
}

OctreeFilterOptions filterOptions(const OctreeVolumeOptions& o) {
    OctreeFilterOptions options = withBudget<OctreeFilterOptions>(o);
    options.anisotropic = o.anisotropic;
    options.brickFormat = o.brickFormat;
    return options;
}

VoxelFragmentListOptions fragmentListOptions(const OctreeVolumeOptions& o) {
    VoxelFragmentListOptions options = withBudget<VoxelFragmentListOptions>(o);
    options.mode = o.voxelize;
    options.method = o.voxelizer;
    return options;
}

}  // namespace

nlohmann::json OctreeVolumeOptions::toJson() const {
    return {{"memory_budget_bytes", memoryBudgetBytes},
            {"voxelize", voxelizeModeName(voxelize)},
            {"voxelizer", voxelizeMethodName(voxelizer)},
            {"anisotropic", anisotropic},
            {"brick_format", brickFormatName(brickFormat)},
            {"keep_fragments", keepFragments},
            {"keep_static_part", keepStaticPart}};
}

OctreeVolume::OctreeVolume(const VoxelGridMap& grid, const OctreeVolumeOptions& options)
    : m_grid(grid),
      m_options(options),
      m_fragments(fragmentListOptions(options)),
      m_build(withBudget<OctreeBuildOptions>(options)),
      m_leaves(withBudget<OctreeLeavesOptions>(options)),
      m_cells(),
      m_filter(filterOptions(options)) {}

void OctreeVolume::build(const GpuScene& scene, GpuTimer* timer) {
    m_hasDynamicPart = m_options.keepStaticPart && scene.triangles(ScenePart::Dynamic).count > 0;
    if (!m_hasDynamicPart) {
        m_staticFragments = 0;
        m_staticOctree = OctreeSnapshot();
        m_staticLeafSums = GlBuffer();
        m_fragments.run(scene, m_grid, timer);
        const GlBuffer& list = m_fragments.fragments();
        const std::uint32_t count = m_fragments.fragmentCount();
        const std::uint32_t words = m_fragments.wordsPerFragment();
        m_build.run(list, count, words, m_grid.resolution(), timer);
        m_leaves.run(list, count, words, m_build, m_fragments.emissionUnit(), timer);
        m_cells.run(m_build, timer);
        if (!m_options.keepFragments)
            m_fragments.release();
        return;
    }
    // The static part, once: the static meshes' fragments, their octree and their leaves'
    // sums, all kept; then the dynamic meshes go in as on every move.
    m_fragments.run(scene, m_grid, timer, ScenePart::Static);
    m_staticFragments = m_fragments.fragmentCount();
    const std::uint32_t words = m_fragments.wordsPerFragment();
    m_build.run(m_fragments.fragments(), m_staticFragments, words, m_grid.resolution(), timer);
    m_staticOctree = m_build.snapshot();
    OctreeLeavesReuse save;
    save.saveSums = &m_staticLeafSums;
    m_leaves.run(m_fragments.fragments(), m_staticFragments, words, m_build,
                 m_fragments.emissionUnit(), timer, save);
    m_staticLeaves = m_leaves.leafCount();
    updateDynamic(scene, timer);
}

void OctreeVolume::updateDynamic(const GpuScene& scene, GpuTimer* timer) {
    SVOGI_CHECK(m_hasDynamicPart && m_fragments.fragments() && m_staticOctree.pool,
                "octree: a dynamic update needs a build of a scene with dynamic meshes first");
    // The dynamic meshes' fragments behind the static ones, inserted into the static octree:
    // the static nodes and leaf sums are restored, not rebuilt.
    m_fragments.run(scene, m_grid, timer, ScenePart::Dynamic, m_staticFragments);
    const GlBuffer& list = m_fragments.fragments();
    const std::uint32_t count = m_fragments.fragmentCount();
    const std::uint32_t words = m_fragments.wordsPerFragment();
    m_build.insert(m_staticOctree, list, m_staticFragments, count - m_staticFragments, words,
                   timer);
    OctreeLeavesReuse reuse;
    reuse.firstFragment = m_staticFragments;
    reuse.keptSums = &m_staticLeafSums;
    reuse.keptLeaves = m_staticLeaves;
    m_leaves.run(list, count, words, m_build, m_fragments.emissionUnit(), timer, reuse);
    m_cells.run(m_build, timer);
}

void OctreeVolume::filter(const GlBuffer& leafValues, GpuTimer* timer) {
    m_filter.run(m_build, m_cells, leafValues, timer, &m_leaves.normal());
}

std::size_t OctreeVolume::bytes() const {
    return m_fragments.bytes() + m_build.bytes() + m_leaves.bytes() + m_cells.bytes() +
           m_filter.bytes() + staticPartBytes();
}

nlohmann::json OctreeVolume::report() const {
    const int n = m_grid.resolution();
    // Occupied leaves are the flagged nodes of the leaf level (empty siblings are leaf slots
    // too): one read-back, for reports only.
    std::uint64_t occupied = 0;
    if (m_build.levelCount() >= 1 && m_leaves.leafCount() > 0) {
        const std::vector<std::uint32_t> leaves = m_build.nodePool().downloadValues<std::uint32_t>(
            m_leaves.firstLeafNode(), m_leaves.leafCount());
        for (const std::uint32_t word : leaves)
            occupied += (word & SVOGI_NODE_FLAG) != 0 ? 1 : 0;
    }
    const bool emission = m_fragments.hasEmission();
    const std::size_t total = bytes();
    return {
        {"kind", "octree"},
        {"options", m_options.toJson()},
        {"resolution", n},
        {"levels", m_build.levelCount()},
        {"nodes_per_level", m_build.nodesPerLevel()},
        {"tiles", m_build.tileCount()},
        {"fragments", m_fragments.fragmentCount()},
        {"static_fragments", m_hasDynamicPart ? m_staticFragments : m_fragments.fragmentCount()},
        {"leaf_slots", m_leaves.leafCount()},
        {"occupied_leaves", occupied},
        {"bricks_per_axis", m_filter.bricksPerAxis()},
        {"anisotropic", m_filter.anisotropic()},
        {"bytes",
         {{"fragment_list", m_fragments.bytes()},
          // The list's size while the static part ran (freed after it unless keepFragments).
          {"fragment_list_during_build",
           std::size_t(m_fragments.capacity()) * m_fragments.wordsPerFragment() * 4},
          {"node_pool", m_build.bytes()},
          {"node_cells", m_cells.bytes()},
          {"leaf_attributes", m_leaves.bytes()},
          {"node_values", m_filter.nodeValues().size()},
          {"brick_pool", m_filter.brickPool().bytes()},
          {"directional_values", m_filter.anisotropic() ? m_filter.directionalValues().size() : 0},
          {"directional_brick_pool", m_filter.directionalPool().bytes()},
          // The filter's node and directional values while it ran (scratch, freed after it).
          {"filter_peak", m_filter.peakBytes()},
          {"static_part", staticPartBytes()},
          {"total", total}}},
        // What the dense path would allocate over the same grid, computed, never allocated.
        {"dense_bytes_same_resolution",
         {{"isotropic", denseVolumeBytes(n, emission, false)},
          {"anisotropic", denseVolumeBytes(n, emission, true)}}}};
}

}  // namespace svogi
