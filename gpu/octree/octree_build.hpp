#pragma once
// Stage "octree_build": the sparse voxel octree's node pool from a voxel fragment list
// (docs/architecture.md, step 2; docs/octree.md; layout in shaders/shared/octree_types.h).
//
// Level by level, l = 0 .. L-2 (L = log2 N + 1), all on the GPU with no read-back in between:
//  1. flag (octree_flag.comp.glsl, one invocation per fragment): descend from the root to
//     level l and atomicOr the flag bit of the node the fragment lands in;
//  2. allocate (octree_allocate.comp.glsl, one invocation per node of level l, indirect): a
//     flagged node takes a tile of 8 from the atomic tile counter; past the capacity it gets
//     none and the overflow word counts the request;
//  3. args (octree_args.comp.glsl, one invocation): ends level l + 1's node range at the tile
//     counter and writes its indirect dispatch arguments into the info buffer;
//  4. initialise (octree_init.comp.glsl, indirect): clears the new tiles.
// Then one more flag pass at the leaf level: leaves keep the flag bit as their "occupied" mark
// (a leaf gets no tile, so nothing else tells an occupied leaf from its empty siblings).
// Allocation order follows GPU scheduling, so two builds of the same input may differ in node
// order but never in structure; compare them with canonicalCells (core/reference/cpu_octree.hpp).
//
// After the build the info buffer is read back once: on overflow the pool is grown to an upper
// bound of the tiles needed (the levels that completed are exact, the rest bounded by 8 x
// the level above and by the fragment count), within memoryBudgetBytes, and the build runs
// once more (rebuilds() == 1). When even the tiles requested cannot fit the budget (or a
// binding of that size, past GL_MAX_SHADER_STORAGE_BLOCK_SIZE, that the device does not address
// whole: gpu/platform/storage_reach.hpp), run throws svogi::Error naming the numbers.
//
// Options (OctreeBuildOptions):
//   initialTileCapacity (0): node pool capacity in tiles of 8 nodes (32 bytes each) for the
//     first build; 0 estimates it from the fragment count. After the build the pool is copied
//     into one of exactly the tiles built (what stays allocated); the next run reuses it when it
//     is large enough, else allocates its estimate again.
//   memoryBudgetBytes (1 GiB): most bytes the node pool may take.
//
// Inputs:  fragments: SSBO of fragmentCount records of wordsPerFragment uint32 words; words 0 and
//          2 hold the voxel position, 11 bits per axis (octree_types.h); N = resolution, a
//          power of two in 1..2048.
// Outputs: nodePool(): uint32 nodeChild[] at SVOGI_NODE_POOL_BINDING layout (tileCount() * 8
//          words used); info(): SVOGI_INFO_WORDS uint32 words (tile counter, capacity,
//          overflow, level count, levelFirstNode[0..L], indirect dispatch arguments).

#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"

#include "shaders/shared/octree_build_params.h"
#include "shaders/shared/octree_relayout_params.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svogi {

struct OctreeBuildOptions {
    /// Node pool capacity in tiles for the first build; 0: estimated from the fragment count.
    std::size_t initialTileCapacity = 0;
    /// Most bytes the node pool may take (grown pools included).
    std::size_t memoryBudgetBytes = std::size_t(1) << 30;
    /// Most work groups in x of the 2-D grids over fragments and nodes; 0: 65,535 (every
    /// implementation's limit). Tests set a small value to reach the second dimension cheaply.
    std::uint32_t maxGroupsX = 0;

    nlohmann::json toJson() const;
};

/// A node pool kept for dynamic updates (OctreeBuildStage::snapshot): the static meshes'
/// octree, into which insert() puts the dynamic meshes' fragments each frame.
struct OctreeSnapshot {
    GlBuffer pool;  ///< tileCount * 8 nodeChild words
    std::uint32_t tileCount = 0;
    std::vector<std::uint32_t> levelFirstNode;  ///< levelCount + 1 entries
    int levelCount = 0;
};

class OctreeBuildStage {
  public:
    explicit OctreeBuildStage(const OctreeBuildOptions& options = {});

    /// Builds the octree of `fragments` (timed as "octree_build" when timer is not null).
    /// Throws svogi::Error for bad arguments or a pool that cannot fit the budget.
    void run(const GlBuffer& fragments, std::uint32_t fragmentCount, std::uint32_t wordsPerFragment,
             int resolution, GpuTimer* timer = nullptr);

    /// A copy of the last build's pool and level ranges.
    OctreeSnapshot snapshot() const;
    /// Dynamic objects (docs/dynamic_objects.md): a copy of `base` (a build of the static
    /// fragments) with fragments [firstFragment, firstFragment + fragmentCount) of `fragments`
    /// inserted. The static nodes are restored, not rebuilt: the flag and allocate passes run
    /// over the inserted fragments only, a flagged static node that has its tile keeps it, and
    /// new tiles go after the static ones. A relayout pass then puts each level's static nodes
    /// first and its new nodes after them, the layout every later stage reads, so that the
    /// static leaves keep their leaf slots (0 .. base's leaf count - 1). Timed as
    /// "octree_build". The result equals a build of all the fragments up to node order.
    void insert(const OctreeSnapshot& base, const GlBuffer& fragments, std::uint32_t firstFragment,
                std::uint32_t fragmentCount, std::uint32_t wordsPerFragment,
                GpuTimer* timer = nullptr);

    const OctreeBuildOptions& options() const { return m_options; }
    /// The node pool (nodeChild words); valid after run.
    const GlBuffer& nodePool() const { return m_nodePool; }
    /// The info buffer (SVOGI_INFO_WORDS words); valid after run.
    const GlBuffer& info() const { return m_info; }
    /// Levels of the last build, log2(N) + 1.
    int levelCount() const { return m_levelCount; }
    /// Tiles allocated by the last build, tile 0 included.
    std::uint32_t tileCount() const { return m_tileCount; }
    /// Capacity of the node pool in tiles.
    std::size_t tileCapacity() const { return m_capacityTiles; }
    /// Nodes of each level's range (8 per tile; level 0 is tile 0), from the info buffer as
    /// read back after the last build.
    std::vector<std::uint32_t> nodesPerLevel() const;
    /// levelFirstNode[0 .. levelCount()] of the last build.
    const std::vector<std::uint32_t>& levelFirstNode() const { return m_levelFirstNode; }
    /// Rebuilds the last run needed after a pool overflow (0 or 1).
    int rebuilds() const { return m_rebuilds; }
    /// Bytes of GPU memory held: node pool and info buffer.
    std::size_t bytes() const { return m_nodePool.size() + m_info.size(); }
    /// {stage, options, levels, tiles, tile_capacity, rebuilds, bytes, nodes_per_level}.
    nlohmann::json toJson() const;

  private:
    /// One pass over all levels; returns the info words read back.
    std::vector<std::uint32_t> build(const GlBuffer& fragments, std::uint32_t fragmentCount,
                                     std::uint32_t wordsPerFragment, int log2N);
    void allocatePool(std::size_t tiles);
    /// One insert pass over all levels into the restored pool; returns the info words.
    std::vector<std::uint32_t> insertPass(const OctreeSnapshot& base, const GlBuffer& fragments,
                                          std::uint32_t firstFragment, std::uint32_t fragmentCount,
                                          std::uint32_t wordsPerFragment);
    /// Binds the buffers, sets the parameters and runs levels 0 .. L-1 over fragments
    /// [firstFragment, + fragmentCount): flag, allocate (over `base`'s static range too when not
    /// null), args, init; returns the info words read back.
    std::vector<std::uint32_t> runLevels(const GlBuffer& fragments, std::uint32_t firstFragment,
                                         std::uint32_t fragmentCount,
                                         std::uint32_t wordsPerFragment, std::uint32_t levels,
                                         const OctreeSnapshot* base);

    OctreeBuildOptions m_options;
    ShaderProgram m_flag;
    ShaderProgram m_allocate;
    ShaderProgram m_args;
    ShaderProgram m_init;
    ShaderProgram m_relayout;
    UniformBlock<OctreeBuildParams> m_params;             // set before each pass of runLevels
    UniformBlock<OctreeRelayoutParams> m_relayoutParams;  // set before the relayout pass
    GlBuffer m_nodePool;
    GlBuffer m_info;
    std::size_t m_capacityTiles = 0;
    int m_levelCount = 0;
    std::uint32_t m_tileCount = 0;
    std::vector<std::uint32_t> m_levelFirstNode;
    int m_rebuilds = 0;
};

}  // namespace svogi
