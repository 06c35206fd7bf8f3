#pragma once
// Stage "octree_leaves": the attributes of the octree's leaves from the voxel fragment list
// (docs/octree.md, "Leaves, node cells, bricks and filtering"). Two passes:
//  1. sum (octree_leaves_sum.comp.glsl, one invocation per fragment): descend from the root to
//     the fragment's leaf and add its quantised attributes to that leaf's fixed-point sums with
//     integer atomics (the dense accumulator's layout and quantisation, gpu/voxelize/voxelize.hpp),
//     so the sums do not depend on fragment order;
//  2. resolve (octree_leaves_resolve.comp.glsl, one invocation per leaf node): the sums divided
//     by the count with the dense resolve's arithmetic (shaders/include/fixed_point.glsl).
// A leaf's attributes therefore equal the dense voxelizer's texel of the same cell: albedo bit
// for bit, emission up to fp16 rounding (both sides store halves), the normal up to its
// 10-10-10-2 quantisation (each component within 1/1023; core/reference/packed_attributes.hpp).
// The sums are scratch, freed after the resolve (OctreeLeavesOptions::keepSums keeps them).
//
// Options (OctreeLeavesOptions):
// | key                 | default | unit  | meaning                                  |
// |---------------------|---------|-------|------------------------------------------|
// | memory_budget_bytes | 1 GiB   | bytes | most bytes of sums and attribute buffers |
// | keep_sums           | false   | -     | keep the fixed-point sums after the run  |
//
// Inputs:  the fragment list (SSBO, fragmentCount records of wordsPerFragment words, 6 with
//          emission; octree_types.h) and the OctreeBuildStage built from it (node pool, level
//          ranges); emissionUnit: the fragment list's emission unit (0 without emission).
// Outputs, SoA, indexed by leaf = leaf node index - firstLeafNode() (leafCount() entries;
//          empty sibling leaves hold 0):
//   albedo():   uint, RGBA8 as packUnorm4x8: mean linear base colour, a = mean opacity;
//   normal():   uint, packLeafNormal (shaders/include/packed_attributes.glsl): mean unit normal
//               (renormalised), 10-10-10-2, the occupied bit where a fragment landed;
//   emission(): 2 uint, packLeafEmission: mean emitted radiance as fp16 RGB (clamped to
//               65504); empty without emission.
// Internal: sums(): the fixed-point sums, VoxelizeStage::kWordsPerVoxel(WithEmission) words
//   per leaf, only with keepSums (tests). They are one binding where the device addresses it
//   (gpu/platform/storage_reach.hpp), else the slots are summed in chunks of the largest
//   binding it does, each chunk a pass over every fragment and a resolve (chunks(); Sponza at
//   2048^3: 2.3 GB of sums, 2 chunks); keepSums needs one chunk.

#include "gpu/octree/octree_build.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"

#include "shaders/shared/octree_leaves_params.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

namespace svogi {

struct OctreeLeavesOptions {
    /// Most bytes the sums and the attribute buffers may take.
    std::size_t memoryBudgetBytes = std::size_t(1) << 30;
    /// Keep the fixed-point sums after the run (for tests; they are scratch otherwise).
    bool keepSums = false;
    /// Most bytes of sums in one chunk (0: the largest binding the device addresses, see
    /// storageBindingLimit; tests set less to sum in chunks).
    std::size_t sumChunkBytes = 0;

    nlohmann::json toJson() const;
};

/// Dynamic objects (docs/dynamic_objects.md): what a run keeps of an earlier one.
struct OctreeLeavesReuse {
    /// The first fragment summed (the dynamic meshes' first, behind the kept static ones).
    std::uint32_t firstFragment = 0;
    /// Sums that leaf slots [0, keptLeaves) start from (the static leaves' sums of a run over
    /// the static fragments; OctreeBuildStage::insert keeps those slots in place).
    const GlBuffer* keptSums = nullptr;
    std::uint32_t keptLeaves = 0;
    /// When not null, receives a copy of this run's sums before they are resolved.
    GlBuffer* saveSums = nullptr;
};

class OctreeLeavesStage {
  public:
    explicit OctreeLeavesStage(const OctreeLeavesOptions& options = {});

    /// Sums and resolves the leaves of `octree` (built from these fragments). Times
    /// "octree_leaves" when timer is not null. Throws svogi::Error for bad arguments, buffers
    /// over the budget, or a leaf with more fragments than its 32-bit sums hold
    /// (kVoxelMaxFragments; read back only when the list has more fragments than that).
    /// With `reuse`, only fragments [reuse.firstFragment, fragmentCount) are summed, over the
    /// kept sums.
    void run(const GlBuffer& fragments, std::uint32_t fragmentCount, std::uint32_t wordsPerFragment,
             const OctreeBuildStage& octree, double emissionUnit, GpuTimer* timer = nullptr,
             const OctreeLeavesReuse& reuse = {});

    const OctreeLeavesOptions& options() const { return m_options; }
    /// Leaf node slots of the last run (the leaf level's node range).
    std::uint32_t leafCount() const { return m_leafCount; }
    /// Node index of leaf slot 0.
    std::uint32_t firstLeafNode() const { return m_firstLeafNode; }
    bool hasEmission() const { return m_hasEmission; }
    /// Words per leaf of sums().
    std::uint32_t sumWords() const { return m_sumWords; }
    /// Chunks of leaf slots the last run summed one after the other (1 where one binding holds
    /// every sum).
    std::uint32_t chunks() const { return m_chunks; }
    const GlBuffer& sums() const { return m_sums; }
    const GlBuffer& albedo() const { return m_albedo; }
    const GlBuffer& normal() const { return m_normal; }
    const GlBuffer& emission() const { return m_emission; }
    /// GPU bytes held: sums and attributes.
    std::size_t bytes() const {
        return m_sums.size() + m_albedo.size() + m_normal.size() + m_emission.size();
    }
    /// {stage, options, leaves, bytes}.
    nlohmann::json toJson() const;

  private:
    OctreeLeavesOptions m_options;
    ShaderProgram m_sum[2];                     // [withEmission]
    ShaderProgram m_resolve[2];                 // [withEmission]
    UniformBlock<OctreeLeavesParams> m_params;  // set before each pass
    GlBuffer m_sums;
    GlBuffer m_albedo;
    GlBuffer m_normal;
    GlBuffer m_emission;
    GlBuffer m_status;  // 16 bytes: the overflowed leaves' count
    std::uint32_t m_leafCount = 0;
    std::uint32_t m_firstLeafNode = 0;
    std::uint32_t m_sumWords = 0;
    std::uint32_t m_chunks = 0;
    bool m_hasEmission = false;
};

}  // namespace svogi
