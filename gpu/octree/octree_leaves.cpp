#include "gpu/octree/octree_leaves.hpp"
#include "core/stage_names.hpp"

#include "gpu/platform/dispatch.hpp"
#include "gpu/platform/storage_reach.hpp"
#include "gpu/voxelize/voxelize.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace svogi {

namespace {

std::vector<ShaderDefine> leafDefines(bool withEmission) {
    const std::uint32_t words =
        withEmission ? VoxelizeStage::kWordsPerVoxelWithEmission : VoxelizeStage::kWordsPerVoxel;
    return {{"SVOGI_VOXEL_MAX_FRAGMENTS", std::to_string(kVoxelMaxFragments) + "u"},
            {"SVOGI_VOXEL_WORDS", std::to_string(words)},
            {"SVOGI_VOXEL_EMISSION", withEmission ? "1" : "0"},
            {"SVOGI_VOXEL_ALBEDO_SCALE", std::to_string(kVoxelAlbedoScale)},
            {"SVOGI_VOXEL_NORMAL_SCALE", std::to_string(kVoxelNormalScale)}};
}

/// Keeps a buffer of at least `bytes` (GL buffers need a size > 0).
void ensureBuffer(GlBuffer& buffer, const char* label, std::size_t bytes) {
    bytes = std::max<std::size_t>(bytes, 16);
    if (!buffer || buffer.size() < bytes)
        buffer = GlBuffer(GlBufferDesc{label, bytes});
}

// OctreeLeavesParams in std140: 8 scalars of 4 bytes, packed.
static_assert(offsetof(OctreeLeavesParams, firstSlot) == 28);
static_assert(offsetof(OctreeLeavesParams, emissionUnit) == 24);
static_assert(sizeof(OctreeLeavesParams) == 32);

#define SVOGI_LEAVES_MEMBER(m) SVOGI_UNIFORM_MEMBER(OctreeLeavesParams, "uLeaves", m)
constexpr UniformBlockMember kOctreeLeavesParamsMembers[] = {
    SVOGI_LEAVES_MEMBER(fragmentCount),    SVOGI_LEAVES_MEMBER(firstFragment),
    SVOGI_LEAVES_MEMBER(wordsPerFragment), SVOGI_LEAVES_MEMBER(log2Resolution),
    SVOGI_LEAVES_MEMBER(firstLeafNode),    SVOGI_LEAVES_MEMBER(leafCount),
    SVOGI_LEAVES_MEMBER(emissionUnit),     SVOGI_LEAVES_MEMBER(firstSlot),
};
#undef SVOGI_LEAVES_MEMBER

}  // namespace

nlohmann::json OctreeLeavesOptions::toJson() const {
    nlohmann::json json = {{"memory_budget_bytes", memoryBudgetBytes}, {"keep_sums", keepSums}};
    if (sumChunkBytes > 0)
        json["sum_chunk_bytes"] = sumChunkBytes;
    return json;
}

OctreeLeavesStage::OctreeLeavesStage(const OctreeLeavesOptions& options)
    : m_options(options),
      m_sum{ShaderProgram::fromFiles("octree_leaves_sum", {"octree_leaves_sum.comp.glsl"},
                                     leafDefines(false)),
            ShaderProgram::fromFiles("octree_leaves_sum_emission", {"octree_leaves_sum.comp.glsl"},
                                     leafDefines(true))},
      m_resolve{ShaderProgram::fromFiles("octree_leaves_resolve",
                                         {"octree_leaves_resolve.comp.glsl"}, leafDefines(false)),
                ShaderProgram::fromFiles("octree_leaves_resolve_emission",
                                         {"octree_leaves_resolve.comp.glsl"}, leafDefines(true))},
      m_params("octree_leaves.params", SVOGI_OCTREE_LEAVES_PARAMS_BINDING, "OctreeLeavesBlock",
               kOctreeLeavesParamsMembers) {
    for (const ShaderProgram* program : {&m_sum[0], &m_sum[1], &m_resolve[0], &m_resolve[1]})
        m_params.check(*program);
}

nlohmann::json OctreeLeavesStage::toJson() const {
    return {{"stage", "octree_leaves"},
            {"options", m_options.toJson()},
            {"leaves", m_leafCount},
            {"sum_chunks", m_chunks},
            {"bytes", bytes()}};
}

void OctreeLeavesStage::run(const GlBuffer& fragments, std::uint32_t fragmentCount,
                            std::uint32_t wordsPerFragment, const OctreeBuildStage& octree,
                            double emissionUnit, GpuTimer* timer, const OctreeLeavesReuse& reuse) {
    SVOGI_CHECK(wordsPerFragment == SVOGI_FRAGMENT_WORDS ||
                    wordsPerFragment == SVOGI_FRAGMENT_WORDS + SVOGI_FRAGMENT_EMISSION_WORDS,
                "octree_leaves: {} words per fragment (3, or 6 with emission)", wordsPerFragment);
    SVOGI_CHECK(octree.levelCount() >= 1, "octree_leaves: the octree was not built");
    SVOGI_CHECK(
        fragmentCount == 0 ||
            (fragments && fragments.size() >= std::size_t(fragmentCount) * wordsPerFragment * 4),
        "octree_leaves: '{}' holds fewer than {} fragments", fragments.label(), fragmentCount);
    const bool withEmission = wordsPerFragment != SVOGI_FRAGMENT_WORDS;
    SVOGI_CHECK(!withEmission || emissionUnit > 0.0,
                "octree_leaves: emission without an emission unit");
    GpuTimer::Scope scope(timer, stage::kOctreeLeaves);

    const std::vector<std::uint32_t>& first = octree.levelFirstNode();
    const auto leafLevel = static_cast<std::size_t>(octree.levelCount() - 1);
    m_firstLeafNode = first[leafLevel];
    m_leafCount = first[leafLevel + 1] - first[leafLevel];
    m_hasEmission = withEmission;
    m_sumWords =
        withEmission ? VoxelizeStage::kWordsPerVoxelWithEmission : VoxelizeStage::kWordsPerVoxel;
    const std::size_t sumBytes = std::size_t(m_leafCount) * m_sumWords * 4;
    const std::size_t attributeBytes = std::size_t(m_leafCount) * (4 + 4 + (withEmission ? 8 : 0));
    SVOGI_CHECK(sumBytes + attributeBytes <= m_options.memoryBudgetBytes,
                "octree_leaves: {} leaves need {} bytes, more than the budget of {} bytes",
                m_leafCount, sumBytes + attributeBytes, m_options.memoryBudgetBytes);
    // The sums of all slots in one binding where the device addresses it, else in chunks of
    // slots, each summed over every fragment (a pass per chunk): Sponza at 2048^3 has 75 M
    // slots, 2.3 GB of sums, past the 2 GiB any binding may have (storage_reach.hpp).
    const std::uint64_t slotBytes = std::uint64_t{m_sumWords} * 4;
    const std::uint64_t chunkLimit = m_options.sumChunkBytes > 0
                                         ? std::uint64_t{m_options.sumChunkBytes}
                                         : storageBindingLimit(sumBytes);
    const auto chunkSlots = static_cast<std::uint32_t>(
        std::min<std::uint64_t>(std::max<std::uint32_t>(m_leafCount, 1),
                                std::max<std::uint64_t>(chunkLimit / slotBytes, 1)));
    const std::uint32_t chunks =
        std::max<std::uint32_t>(1, (m_leafCount + chunkSlots - 1) / chunkSlots);
    SVOGI_CHECK(chunks == 1 || !m_options.keepSums,
                "octree_leaves: the sums of {} leaves come in {} chunks, and keepSums keeps one",
                m_leafCount, chunks);
    m_chunks = chunks;
    ensureBuffer(m_sums, "octree_leaf_sums", std::size_t(chunkSlots) * slotBytes);
    ensureBuffer(m_albedo, "octree_leaf_albedo", std::size_t(m_leafCount) * 4);
    ensureBuffer(m_normal, "octree_leaf_normal", std::size_t(m_leafCount) * 4);
    if (withEmission)
        ensureBuffer(m_emission, "octree_leaf_emission", std::size_t(m_leafCount) * 8);
    SVOGI_CHECK(reuse.firstFragment <= fragmentCount, "octree_leaves: first fragment {} of {}",
                reuse.firstFragment, fragmentCount);
    const std::size_t keptBytes = std::size_t(reuse.keptLeaves) * slotBytes;
    if (reuse.keptSums != nullptr && reuse.keptLeaves > 0)
        SVOGI_CHECK(reuse.keptLeaves <= m_leafCount && reuse.keptSums->size() >= keptBytes,
                    "octree_leaves: {} kept leaves do not fit the {} leaf slots", reuse.keptLeaves,
                    m_leafCount);
    if (reuse.saveSums != nullptr && sumBytes > 0)
        *reuse.saveSums = GlBuffer(GlBufferDesc{"octree_static_leaf_sums", sumBytes});
    ensureBuffer(m_status, "octree_leaf_status", 16);
    m_status.clearToZero();

    const std::uint32_t summed = fragmentCount - reuse.firstFragment;
    OctreeLeavesParams params{};
    params.fragmentCount = summed;
    params.firstFragment = reuse.firstFragment;
    params.wordsPerFragment = wordsPerFragment;
    params.log2Resolution = static_cast<std::uint32_t>(leafLevel);
    params.firstLeafNode = m_firstLeafNode;
    if (withEmission)
        params.emissionUnit = static_cast<float>(emissionUnit);
    ShaderProgram& sum = m_sum[withEmission ? 1 : 0];
    ShaderProgram& resolve = m_resolve[withEmission ? 1 : 0];
    for (std::uint32_t c = 0; c < chunks; ++c) {
        params.firstSlot = c * chunkSlots;
        params.leafCount = std::min(chunkSlots, m_leafCount - params.firstSlot);
        const std::size_t chunkOffset = std::size_t(params.firstSlot) * slotBytes;
        const std::size_t chunkBytes = std::size_t(params.leafCount) * slotBytes;
        m_sums.clearToZero();
        if (reuse.keptSums != nullptr && keptBytes > chunkOffset) {
            glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
            glCopyNamedBufferSubData(
                reuse.keptSums->id(), m_sums.id(), static_cast<GLintptr>(chunkOffset), 0,
                static_cast<GLsizeiptr>(std::min(keptBytes - chunkOffset, chunkBytes)));
        }
        // The clear and the copy must land before the atomics.
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        if (fragmentCount > 0)
            fragments.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_FRAGMENT_LIST_BINDING);
        octree.nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
        octree.info().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_OCTREE_INFO_BINDING);
        m_sums.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_SUM_BINDING);
        m_params.set(params);
        dispatch1d(sum, summed);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        if (reuse.saveSums != nullptr && chunkBytes > 0) {
            glCopyNamedBufferSubData(m_sums.id(), reuse.saveSums->id(), 0,
                                     static_cast<GLintptr>(chunkOffset),
                                     static_cast<GLsizeiptr>(chunkBytes));
            glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        m_albedo.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_ALBEDO_BINDING);
        m_normal.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_NORMAL_BINDING);
        if (withEmission)
            m_emission.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_EMISSION_BINDING);
        m_status.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LEAF_STATUS_BINDING);
        dispatch1d(resolve, params.leafCount);  // the sum pass's parameters, the same chunk
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    }
    // A leaf's count is at most the list's length, so only a list longer than a leaf's sums
    // hold can overflow one (as in the dense voxelizer); only such a list pays the read-back.
    if (fragmentCount > kVoxelMaxFragments) {
        const std::uint32_t overflowed = m_status.downloadValues<std::uint32_t>().at(0);
        SVOGI_CHECK(overflowed == 0,
                    "octree_leaves: {} leaves received more than {} fragments, beyond their "
                    "32-bit sums; use a finer grid",
                    overflowed, kVoxelMaxFragments);
    }
    // The sums are scratch: freed, unless kept for inspection.
    if (!m_options.keepSums)
        m_sums = GlBuffer();
}

}  // namespace svogi
