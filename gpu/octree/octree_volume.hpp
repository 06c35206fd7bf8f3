#pragma once
// The sparse voxel octree as one volume (docs/octree.md): the stages that make it, in order,
// and what cone tracing reads from it. The static part (fragment list, build, leaf attributes,
// node cells and brick pointers) is rebuilt only when geometry changes; light injection into the
// leaves and the bottom-up filter run when a light moves.
//
//   voxelize_fragments -> octree_build -> octree_leaves -> octree_cells   (static)
//   octree_inject (leaf radiance) -> octree_filter (node values, bricks)        (per light change)
//
// Cone tracing samples it through shaders/include/octree_volume_sampling.glsl (the sampling
// interface of cone_tracing.glsl): the node pool (SSBO SVOGI_NODE_POOL_BINDING) to descend,
// the brick pool (3D texture) to filter inside a node.

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_cells.hpp"
#include "gpu/octree/octree_filter.hpp"
#include "gpu/octree/octree_leaves.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"

#include <nlohmann/json.hpp>

namespace svogi {

struct OctreeVolumeOptions {
    /// Most bytes each of the octree's structures may take (fragment list, node pool, leaves,
    /// bricks), passed to each stage's own budget.
    std::size_t memoryBudgetBytes = std::size_t(1) << 30;
    /// Coverage of the voxel-fragment draw (gpu/voxelize/voxelize.hpp).
    VoxelizeMode voxelize = VoxelizeMode::Thin;
    /// The rasterizer or the compute voxelizer (gpu/voxelize/voxelize.hpp).
    VoxelizeMethod voxelizer = VoxelizeMethod::Raster;
    /// 6 directional values and bricks per interior node (OctreeFilterOptions::anisotropic).
    bool anisotropic = true;
    /// The brick pools' texel format (OctreeFilterOptions::brickFormat).
    BrickFormat brickFormat = BrickFormat::Rgba16f;
    /// Keep the voxel fragment list after the build (for tests or incremental updates); by
    /// default it is freed, since nothing after the build reads it.
    bool keepFragments = false;
    /// Dynamic objects: a scene with dynamic meshes keeps its static fragments for
    /// updateDynamic (false: builds it as any other scene, for a full-rebuild comparison).
    bool keepStaticPart = true;

    nlohmann::json toJson() const;
};

class OctreeVolume {
  public:
    OctreeVolume(const VoxelGridMap& grid, const OctreeVolumeOptions& options = {});

    /// The static part: fragments, build, leaf attributes, node cells and brick pointers; the
    /// fragment list is freed after it unless OctreeVolumeOptions::keepFragments.
    ///
    /// Dynamic objects (a scene with a dynamic part, GpuScene::triangles): the static meshes'
    /// fragments are voxelized first and kept, the dynamic meshes' after them, and the list
    /// is kept for updateDynamic.
    void build(const GpuScene& scene, GpuTimer* timer = nullptr);
    /// The dynamic meshes moved: re-voxelizes only them, behind the kept static fragments, and
    /// inserts them into the kept static octree (OctreeBuildStage::insert); the leaves start
    /// from the static leaves' kept sums and add only the dynamic fragments; the cells and
    /// brick pointers are made again, and the caller re-injects and re-filters. Needs a build()
    /// of a scene with a dynamic part (svogi::Error).
    void updateDynamic(const GpuScene& scene, GpuTimer* timer = nullptr);
    /// Whether the last build kept the static fragments for dynamic updates.
    bool hasDynamicPart() const { return m_hasDynamicPart; }
    /// Fragments of the static meshes (the kept ones) in the last build.
    std::uint32_t staticFragmentCount() const { return m_staticFragments; }
    /// Leaf slots of the kept static octree.
    std::uint32_t staticLeafCount() const { return m_staticLeaves; }
    /// Bytes of the kept static octree: its node pool and its leaves' sums (the static
    /// fragments are counted in the fragment list's bytes).
    std::size_t staticPartBytes() const {
        return m_staticOctree.pool.size() + m_staticLeafSums.size();
    }
    /// Node values and bricks from per-leaf premultiplied values (OctreeInjectStage's
    /// radiance(), or anything of that layout).
    void filter(const GlBuffer& leafValues, GpuTimer* timer = nullptr);

    const VoxelGridMap& grid() const { return m_grid; }
    int resolution() const { return m_grid.resolution(); }
    /// Octree levels, log2(N) + 1; mip level m of the sampling interface is octree level
    /// levelCount() - 1 - m.
    int levelCount() const { return m_build.levelCount(); }

    const VoxelFragmentListStage& fragments() const { return m_fragments; }
    const OctreeBuildStage& octree() const { return m_build; }
    const OctreeLeavesStage& leaves() const { return m_leaves; }
    const OctreeCellsStage& cells() const { return m_cells; }
    const OctreeFilterStage& bricks() const { return m_filter; }

    /// Nodes per level, pool bytes, brick bytes, bytes per occupied voxel, and the dense
    /// volume's bytes at the same resolution for comparison.
    nlohmann::json report() const;
    std::size_t bytes() const;

  private:
    VoxelGridMap m_grid;
    bool m_hasDynamicPart = false;
    std::uint32_t m_staticFragments = 0;
    OctreeSnapshot m_staticOctree;  // the static meshes' octree
    GlBuffer m_staticLeafSums;      // their leaves' sums
    std::uint32_t m_staticLeaves = 0;
    OctreeVolumeOptions m_options;
    VoxelFragmentListStage m_fragments;
    OctreeBuildStage m_build;
    OctreeLeavesStage m_leaves;
    OctreeCellsStage m_cells;
    OctreeFilterStage m_filter;
};

}  // namespace svogi
