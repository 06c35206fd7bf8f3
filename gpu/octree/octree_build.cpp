#include "gpu/octree/octree_build.hpp"
#include "core/stage_names.hpp"
#include "gpu/platform/storage_reach.hpp"

#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"
#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace svogi {

namespace {

constexpr std::size_t kTileBytes = SVOGI_TILE_NODES * sizeof(std::uint32_t);
constexpr std::uint32_t kLocalSize = 64;  // of every per-item kernel of the build
// The relayout pass's target pool (the fragment list, pool and info use 3, 5 and 6).

/// A first estimate of `tiles` cut, where the device does not address a binding that large, to
/// the advertised block limit (an underestimate costs a rebuild, whose pool is then checked).
std::size_t reachableEstimate(std::size_t tiles) {
    if (storageBindingReaches(std::uint64_t(tiles) * kTileBytes))
        return tiles;
    return std::max<std::size_t>(advertisedStorageBlockBytes() / kTileBytes, 1);
}

/// Tiles needed at most: the root's, and one per subdivided node of each level but the last.
/// Level k has 8^k nodes, and each fragment subdivides at most 8 of them, its own and 7 of the
/// brick-support margin (octree_flag.comp.glsl), so at most min(8^k, 8 fragmentCount).
std::uint64_t tileUpperBound(std::uint64_t fragmentCount, int levelCount) {
    std::uint64_t tiles = 1, cells = 1;
    for (int level = 0; level + 1 < levelCount; ++level) {
        tiles += std::min(cells, 8 * fragmentCount);
        cells *= 8;
    }
    return tiles;
}

// OctreeBuildParams in std140: 12 scalars of 4 bytes, packed.
static_assert(offsetof(OctreeBuildParams, maxGroupsX) == 32);
static_assert(sizeof(OctreeBuildParams) == 48);
#define SVOGI_BUILD_MEMBER(m) SVOGI_UNIFORM_MEMBER(OctreeBuildParams, "uBuild", m)
constexpr UniformBlockMember kOctreeBuildParamsMembers[] = {
    SVOGI_BUILD_MEMBER(fragmentCount),
    SVOGI_BUILD_MEMBER(firstFragment),
    SVOGI_BUILD_MEMBER(wordsPerFragment),
    SVOGI_BUILD_MEMBER(log2Resolution),
    SVOGI_BUILD_MEMBER(level),
    SVOGI_BUILD_MEMBER(uniformRange),
    SVOGI_BUILD_MEMBER(rangeFirst),
    SVOGI_BUILD_MEMBER(rangeCount),
    SVOGI_BUILD_MEMBER(maxGroupsX),
    SVOGI_BUILD_MEMBER(pad0),
    SVOGI_BUILD_MEMBER(pad1),
    SVOGI_BUILD_MEMBER(pad2),
};
#undef SVOGI_BUILD_MEMBER

// OctreeRelayoutParams in std140: 4 scalars, then three arrays of uvec4 (an array is one member
// of the program's table, named by its first element).
static_assert(offsetof(OctreeRelayoutParams, staticFirst) == 16);
static_assert(sizeof(OctreeRelayoutParams) == 16 + 3 * 16 * SVOGI_RELAYOUT_LEVEL_VECTORS);
#define SVOGI_RELAYOUT_MEMBER(m) SVOGI_UNIFORM_MEMBER(OctreeRelayoutParams, "uRelayout", m)
constexpr UniformBlockMember kOctreeRelayoutParamsMembers[] = {
    SVOGI_RELAYOUT_MEMBER(nodeCount),      SVOGI_RELAYOUT_MEMBER(levelCount),
    SVOGI_RELAYOUT_MEMBER(pad0),           SVOGI_RELAYOUT_MEMBER(pad1),
    SVOGI_RELAYOUT_MEMBER(staticFirst[0]), SVOGI_RELAYOUT_MEMBER(dynamicFirst[0]),
    SVOGI_RELAYOUT_MEMBER(targetFirst[0]),
};
#undef SVOGI_RELAYOUT_MEMBER

/// A chain of levelCount + 1 level ranges, four to a uvec4.
void packLevelChain(std::span<const std::uint32_t> chain,
                    glm::uvec4 (&packed)[SVOGI_RELAYOUT_LEVEL_VECTORS]) {
    SVOGI_CHECK(chain.size() <= 4 * SVOGI_RELAYOUT_LEVEL_VECTORS,
                "octree_build: {} level ranges, more than the relayout's {}", chain.size(),
                4 * SVOGI_RELAYOUT_LEVEL_VECTORS);
    for (std::size_t l = 0; l < chain.size(); ++l)
        packed[l / 4][static_cast<glm::length_t>(l % 4)] = chain[l];
}

}  // namespace

nlohmann::json OctreeBuildOptions::toJson() const {
    return {{"initial_tile_capacity", initialTileCapacity},
            {"memory_budget_bytes", memoryBudgetBytes},
            {"max_groups_x", maxGroupsX}};
}

OctreeBuildStage::OctreeBuildStage(const OctreeBuildOptions& options)
    : m_options(options),
      m_flag(ShaderProgram::fromFiles("octree_flag", {"octree_flag.comp.glsl"})),
      m_allocate(ShaderProgram::fromFiles("octree_allocate", {"octree_allocate.comp.glsl"})),
      m_args(ShaderProgram::fromFiles("octree_args", {"octree_args.comp.glsl"})),
      m_init(ShaderProgram::fromFiles("octree_init", {"octree_init.comp.glsl"})),
      m_relayout(ShaderProgram::fromFiles("octree_relayout", {"octree_relayout.comp.glsl"})),
      m_params("octree_build.params", SVOGI_OCTREE_BUILD_PARAMS_BINDING, "OctreeBuildBlock",
               kOctreeBuildParamsMembers),
      m_relayoutParams("octree_build.relayout_params", SVOGI_OCTREE_RELAYOUT_PARAMS_BINDING,
                       "OctreeRelayoutBlock", kOctreeRelayoutParamsMembers),
      m_info(GlBufferDesc{"octree_info", SVOGI_INFO_WORDS * sizeof(std::uint32_t)}) {
    for (const ShaderProgram* program : {&m_flag, &m_allocate, &m_args, &m_init})
        m_params.check(*program);
    m_relayoutParams.check(m_relayout);
    SVOGI_CHECK(options.memoryBudgetBytes >= kTileBytes,
                "octree_build: a budget of {} bytes holds no tile ({} bytes)",
                options.memoryBudgetBytes, kTileBytes);
}

void OctreeBuildStage::allocatePool(std::size_t tiles) {
    // Bound whole by every pass: past the advertised block limit only where the device reaches.
    requireStorageReach(std::uint64_t(tiles) * kTileBytes,
                        fmt::format("octree_build: a node pool of {} tiles", tiles),
                        "use a coarser grid or a smaller scene");
    m_nodePool = GlBuffer(GlBufferDesc{"octree_node_pool", tiles * kTileBytes});
    m_capacityTiles = tiles;
}

std::vector<std::uint32_t> OctreeBuildStage::nodesPerLevel() const {
    std::vector<std::uint32_t> counts;
    for (std::size_t l = 0; l + 1 < m_levelFirstNode.size(); ++l)
        counts.push_back(m_levelFirstNode[l + 1] - m_levelFirstNode[l]);
    return counts;
}

nlohmann::json OctreeBuildStage::toJson() const {
    return {
        {"stage", "octree_build"}, {"options", m_options.toJson()},     {"levels", m_levelCount},
        {"tiles", m_tileCount},    {"tile_capacity", m_capacityTiles},  {"rebuilds", m_rebuilds},
        {"bytes", bytes()},        {"nodes_per_level", nodesPerLevel()}};
}

void OctreeBuildStage::run(const GlBuffer& fragments, std::uint32_t fragmentCount,
                           std::uint32_t wordsPerFragment, int resolution, GpuTimer* timer) {
    SVOGI_CHECK(resolution >= 1 && resolution <= static_cast<int>(SVOGI_FRAGMENT_MAX_RESOLUTION) &&
                    std::has_single_bit(static_cast<unsigned>(resolution)),
                "octree_build: resolution {} is not a power of two in 1..{}", resolution,
                SVOGI_FRAGMENT_MAX_RESOLUTION);
    SVOGI_CHECK(wordsPerFragment >= 1, "octree_build: {} words per fragment", wordsPerFragment);
    SVOGI_CHECK(resolution <= (1 << SVOGI_FRAGMENT_COORD_BITS) || wordsPerFragment >= 3,
                "octree_build: at {}^3 a fragment's position needs word 2 (the 11th bit of z), "
                "and the records have {} words",
                resolution, wordsPerFragment);
    const std::uint64_t words = std::uint64_t(fragmentCount) * wordsPerFragment;
    SVOGI_CHECK(words <= std::numeric_limits<std::uint32_t>::max(),
                "octree_build: {} fragments of {} words exceed 32-bit indexing", fragmentCount,
                wordsPerFragment);
    SVOGI_CHECK(fragmentCount == 0 || (fragments && fragments.size() >= words * 4),
                "octree_build: '{}' holds {} bytes, less than {} fragments of {} words",
                fragments.label(), fragments.size(), fragmentCount, wordsPerFragment);

    GpuTimer::Scope scope(timer, stage::kOctreeBuild);
    const int log2N = std::countr_zero(static_cast<unsigned>(resolution));
    const int levels = log2N + 1;
    const std::size_t budgetTiles = m_options.memoryBudgetBytes / kTileBytes;
    const std::uint64_t upperBound = tileUpperBound(fragmentCount, levels);

    std::size_t wanted = m_options.initialTileCapacity;
    if (wanted == 0) {
        // Surfaces need about a third of a tile per voxel (each level a quarter of the one
        // below), and a voxel has one fragment or more, so one tile per fragment is ample for
        // them and covers sparse scattered sets of small N; an underestimate costs a rebuild.
        wanted = static_cast<std::size_t>(
            std::min<std::uint64_t>(upperBound, std::uint64_t(fragmentCount) + 256));
        wanted = reachableEstimate(std::min(wanted, budgetTiles));
    }
    SVOGI_CHECK(wanted <= budgetTiles,
                "octree_build: initialTileCapacity {} tiles ({} bytes) exceeds the budget of {} "
                "bytes",
                wanted, wanted * kTileBytes, budgetTiles * kTileBytes);
    wanted = std::max<std::size_t>(wanted, 1);
    // A pool from an earlier run is kept when large enough.
    if (!m_nodePool || m_capacityTiles < wanted)
        allocatePool(wanted);

    m_rebuilds = 0;
    std::vector<std::uint32_t> info = build(fragments, fragmentCount, wordsPerFragment, log2N);
    if (info[SVOGI_INFO_OVERFLOW] != 0) {
        // Requests counted: exact for every level up to the first that overflowed, too few
        // below it (nodes without tiles have no children to flag), so a lower bound.
        const std::uint64_t requested =
            std::uint64_t(info[SVOGI_INFO_CAPACITY]) + info[SVOGI_INFO_OVERFLOW];
        // An upper bound: levels whose allocation ended below the capacity are exact; the
        // first one that reached it had at most the rest of the requests; below it, each
        // level at most 8 times the one above (and no more than the fragments or cells).
        const std::uint64_t capacity = info[SVOGI_INFO_CAPACITY];
        std::uint64_t bound = 1, exactSum = 0, previous = 1, cells = 1;
        bool exact = true;
        for (int level = 0; level + 1 < levels; ++level) {
            const std::uint64_t endTiles =
                info[SVOGI_INFO_LEVEL_FIRST_NODE + static_cast<std::uint32_t>(level) + 2] /
                SVOGI_TILE_NODES;
            const std::uint64_t beginTiles =
                info[SVOGI_INFO_LEVEL_FIRST_NODE + static_cast<std::uint32_t>(level) + 1] /
                SVOGI_TILE_NODES;
            std::uint64_t occupied;
            if (exact && endTiles < capacity) {
                occupied = endTiles - beginTiles;
                exactSum += occupied;
            } else if (exact) {
                occupied = requested - 1 - exactSum;
                exact = false;
            } else {
                occupied = std::min({previous * 8, 8 * std::uint64_t(fragmentCount), cells});
            }
            bound += occupied;
            previous = occupied;
            cells *= 8;
        }
        bound = std::min(bound, upperBound);
        const std::uint64_t grown = std::min<std::uint64_t>(bound, budgetTiles);
        SVOGI_CHECK(grown >= requested,
                    "octree_build: the node pool needs at least {} tiles ({} bytes), more than "
                    "the budget of {} bytes ({} tiles)",
                    requested, requested * kTileBytes, budgetTiles * kTileBytes, budgetTiles);
        allocatePool(static_cast<std::size_t>(grown));
        m_rebuilds = 1;
        info = build(fragments, fragmentCount, wordsPerFragment, log2N);
        SVOGI_CHECK(info[SVOGI_INFO_OVERFLOW] == 0,
                    "octree_build: the node pool needs more than {} tiles ({} bytes; at least {} "
                    "requested), the most the budget of {} bytes allows",
                    grown, grown * kTileBytes,
                    std::uint64_t(info[SVOGI_INFO_CAPACITY]) + info[SVOGI_INFO_OVERFLOW],
                    budgetTiles * kTileBytes);
    }
    m_levelCount = levels;
    m_tileCount = info[SVOGI_INFO_TILE_COUNTER];
    m_levelFirstNode.assign(info.begin() + SVOGI_INFO_LEVEL_FIRST_NODE,
                            info.begin() + SVOGI_INFO_LEVEL_FIRST_NODE + levels + 1);
    // The capacity is an estimate (a tile per fragment, or the rebuild's bound, often 3 times
    // what is used): what stays allocated is the tiles built, copied into a pool of that size.
    if (m_capacityTiles > m_tileCount && m_tileCount > 0) {
        GlBuffer compact(GlBufferDesc{"octree_node_pool", std::size_t(m_tileCount) * kTileBytes});
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glCopyNamedBufferSubData(m_nodePool.id(), compact.id(), 0, 0, compact.size());
        m_nodePool = std::move(compact);
        m_capacityTiles = m_tileCount;
    }
}

std::vector<std::uint32_t> OctreeBuildStage::build(const GlBuffer& fragments,
                                                   std::uint32_t fragmentCount,
                                                   std::uint32_t wordsPerFragment, int log2N) {
    const auto levels = static_cast<std::uint32_t>(log2N + 1);
    std::array<std::uint32_t, SVOGI_INFO_WORDS> initial{};
    initial[SVOGI_INFO_TILE_COUNTER] = 1;  // tile 0: the root
    initial[SVOGI_INFO_CAPACITY] = static_cast<std::uint32_t>(m_capacityTiles);
    initial[SVOGI_INFO_LEVEL_COUNT] = levels;
    initial[SVOGI_INFO_LEVEL_FIRST_NODE + 1] = SVOGI_TILE_NODES;
    // Level 0's range is tile 0: one group of kLocalSize covers it.
    initial[SVOGI_INFO_DISPATCH + 0] = 1;
    initial[SVOGI_INFO_DISPATCH + 1] = 1;
    initial[SVOGI_INFO_DISPATCH + 2] = 1;
    m_info.uploadValues(std::span<const std::uint32_t>(initial));
    // Only tile 0 is cleared here; every other tile is cleared by the init pass when allocated.
    const std::array<std::uint32_t, SVOGI_TILE_NODES> rootTile{};
    m_nodePool.uploadValues(std::span<const std::uint32_t>(rootTile));

    return runLevels(fragments, 0, fragmentCount, wordsPerFragment, levels, nullptr);
}

std::vector<std::uint32_t> OctreeBuildStage::runLevels(
    const GlBuffer& fragments, std::uint32_t firstFragment, std::uint32_t fragmentCount,
    std::uint32_t wordsPerFragment, std::uint32_t levels, const OctreeSnapshot* base) {
    if (fragmentCount > 0)
        fragments.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_FRAGMENT_LIST_BINDING);
    m_nodePool.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    m_info.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_OCTREE_INFO_BINDING);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, m_info.id());
    OctreeBuildParams params{};
    params.fragmentCount = fragmentCount;
    params.firstFragment = firstFragment;
    params.wordsPerFragment = wordsPerFragment;
    params.log2Resolution = levels - 1;
    params.maxGroupsX = m_options.maxGroupsX > 0 ? m_options.maxGroupsX : 65535u;
    // The uploads and copies before must land before the shaders read the buffers.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT);

    const glm::uvec3 fragmentGroups = deviceDispatchGrid1d(fragmentCount, kLocalSize);
    const auto dispatchOffset = [](std::uint32_t level) {
        return static_cast<GLintptr>((SVOGI_INFO_DISPATCH + 3u * level) * sizeof(std::uint32_t));
    };
    for (std::uint32_t level = 0; level < levels; ++level) {
        params.level = level;
        params.uniformRange = 0;
        m_params.set(params);
        m_flag.dispatch(fragmentGroups);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        if (level + 1 == levels)
            break;  // leaves keep their flags

        if (base != nullptr) {
            // The restored static nodes of this level: those the inserted fragments flagged get
            // a tile (or keep theirs).
            const std::uint32_t first = base->levelFirstNode[level];
            const std::uint32_t count = base->levelFirstNode[level + 1] - first;
            params.uniformRange = 1;
            params.rangeFirst = first;
            params.rangeCount = count;
            m_params.set(params);
            m_allocate.dispatch(deviceDispatchGrid1d(count, kLocalSize));
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        }
        params.uniformRange = 0;  // the range from the info buffer
        params.rangeFirst = 0;
        params.rangeCount = 0;
        m_params.set(params);
        m_allocate.use();
        glDispatchComputeIndirect(dispatchOffset(level));
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

        m_args.dispatch({1u, 1u, 1u});
        // The init pass and the next allocate pass take their sizes from what args wrote.
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);

        params.level = level + 1;
        m_params.set(params);
        m_init.use();
        glDispatchComputeIndirect(dispatchOffset(level + 1));
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    // The one read-back of the build: counts, ranges and the overflow word.
    return m_info.downloadValues<std::uint32_t>(0, SVOGI_INFO_WORDS);
}

OctreeSnapshot OctreeBuildStage::snapshot() const {
    SVOGI_CHECK(m_levelCount >= 1 && m_nodePool, "octree_build: no build to keep");
    OctreeSnapshot s;
    s.tileCount = m_tileCount;
    s.levelFirstNode = m_levelFirstNode;
    s.levelCount = m_levelCount;
    s.pool =
        GlBuffer(GlBufferDesc{"octree_static_node_pool", std::size_t(m_tileCount) * kTileBytes});
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glCopyNamedBufferSubData(m_nodePool.id(), s.pool.id(), 0, 0,
                             static_cast<GLsizeiptr>(s.pool.size()));
    return s;
}

std::vector<std::uint32_t> OctreeBuildStage::insertPass(const OctreeSnapshot& base,
                                                        const GlBuffer& fragments,
                                                        std::uint32_t firstFragment,
                                                        std::uint32_t fragmentCount,
                                                        std::uint32_t wordsPerFragment) {
    const auto levels = static_cast<std::uint32_t>(base.levelCount);
    // The static nodes as the static build left them.
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    glCopyNamedBufferSubData(base.pool.id(), m_nodePool.id(), 0, 0,
                             static_cast<GLsizeiptr>(base.pool.size()));
    // New tiles continue after the static ones; level 0 (the root) gets none of its own, so
    // the chain of new levels starts with an empty level-0 range.
    std::array<std::uint32_t, SVOGI_INFO_WORDS> initial{};
    initial[SVOGI_INFO_TILE_COUNTER] = base.tileCount;
    initial[SVOGI_INFO_CAPACITY] = static_cast<std::uint32_t>(m_capacityTiles);
    initial[SVOGI_INFO_LEVEL_COUNT] = levels;
    initial[SVOGI_INFO_LEVEL_FIRST_NODE + 0] = base.tileCount * SVOGI_TILE_NODES;
    initial[SVOGI_INFO_LEVEL_FIRST_NODE + 1] = base.tileCount * SVOGI_TILE_NODES;
    initial[SVOGI_INFO_DISPATCH + 0] = 0;
    initial[SVOGI_INFO_DISPATCH + 1] = 1;
    initial[SVOGI_INFO_DISPATCH + 2] = 1;
    m_info.uploadValues(std::span<const std::uint32_t>(initial));
    return runLevels(fragments, firstFragment, fragmentCount, wordsPerFragment, levels, &base);
}

void OctreeBuildStage::insert(const OctreeSnapshot& base, const GlBuffer& fragments,
                              std::uint32_t firstFragment, std::uint32_t fragmentCount,
                              std::uint32_t wordsPerFragment, GpuTimer* timer) {
    SVOGI_CHECK(base.levelCount >= 1 && base.pool &&
                    base.levelFirstNode.size() == std::size_t(base.levelCount) + 1,
                "octree_build: insert needs a kept build");
    SVOGI_CHECK(
        fragmentCount == 0 ||
            (fragments && fragments.size() >= (std::uint64_t(firstFragment) + fragmentCount) *
                                                  wordsPerFragment * 4),
        "octree_build: '{}' holds fewer than {} fragments", fragments.label(),
        std::uint64_t(firstFragment) + fragmentCount);
    GpuTimer::Scope scope(timer, stage::kOctreeBuild);
    const int levels = base.levelCount;
    const std::size_t budgetTiles = m_options.memoryBudgetBytes / kTileBytes;
    // New tiles: at most one per inserted fragment's node per level (tileUpperBound), first
    // estimated as the fragments' count, as a build does.
    const std::uint64_t bound = base.tileCount + tileUpperBound(fragmentCount, levels) - 1;
    std::size_t wanted = static_cast<std::size_t>(std::min<std::uint64_t>(
        {bound, std::uint64_t(base.tileCount) + fragmentCount + 256, budgetTiles}));
    m_rebuilds = 0;
    std::vector<std::uint32_t> info;
    for (int attempt = 0; attempt < 2; ++attempt) {
        SVOGI_CHECK(wanted >= base.tileCount,
                    "octree_build: the static octree's {} tiles exceed the budget of {} tiles",
                    base.tileCount, budgetTiles);
        if (!m_nodePool || m_capacityTiles < wanted)
            allocatePool(wanted);
        info = insertPass(base, fragments, firstFragment, fragmentCount, wordsPerFragment);
        if (info[SVOGI_INFO_OVERFLOW] == 0)
            break;
        const std::uint64_t requested =
            std::uint64_t(info[SVOGI_INFO_CAPACITY]) + info[SVOGI_INFO_OVERFLOW];
        SVOGI_CHECK(attempt == 0 && std::min<std::uint64_t>(bound, budgetTiles) >= requested,
                    "octree_build: the dynamic insert needs at least {} tiles ({} bytes), more "
                    "than the budget of {} bytes allows",
                    requested, requested * kTileBytes, budgetTiles * kTileBytes);
        wanted = static_cast<std::size_t>(std::min<std::uint64_t>(bound, budgetTiles));
        m_rebuilds = 1;
    }
    const std::uint32_t tiles = info[SVOGI_INFO_TILE_COUNTER];
    // The two chains of level ranges, and the level-contiguous layout they go to.
    std::vector<std::uint32_t> dynamicFirst(std::size_t(levels) + 1),
        target(std::size_t(levels) + 1);
    for (int l = 0; l <= levels; ++l)
        dynamicFirst[std::size_t(l)] =
            info[SVOGI_INFO_LEVEL_FIRST_NODE + static_cast<std::uint32_t>(l)];
    target[0] = 0;
    for (std::size_t l = 0; l < std::size_t(levels); ++l)
        target[l + 1] = target[l] + (base.levelFirstNode[l + 1] - base.levelFirstNode[l]) +
                        (dynamicFirst[l + 1] - dynamicFirst[l]);
    SVOGI_CHECK(target[std::size_t(levels)] == tiles * SVOGI_TILE_NODES,
                "octree_build: the insert's level ranges cover {} nodes, its tiles {}",
                target[std::size_t(levels)], tiles * SVOGI_TILE_NODES);

    GlBuffer laidOut(GlBufferDesc{"octree_node_pool", std::size_t(tiles) * kTileBytes});
    m_nodePool.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    laidOut.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_RELAYOUT_TARGET_BINDING);
    OctreeRelayoutParams relayout{};
    relayout.nodeCount = tiles * SVOGI_TILE_NODES;
    relayout.levelCount = static_cast<std::uint32_t>(levels);
    packLevelChain(base.levelFirstNode, relayout.staticFirst);
    packLevelChain(dynamicFirst, relayout.dynamicFirst);
    packLevelChain(target, relayout.targetFirst);
    m_relayoutParams.set(relayout);
    dispatch1d(m_relayout, tiles * SVOGI_TILE_NODES);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);

    m_nodePool = std::move(laidOut);
    m_capacityTiles = tiles;
    m_tileCount = tiles;
    m_levelCount = levels;
    m_levelFirstNode = target;
    // The info buffer as a build of the same octree would leave it.
    std::array<std::uint32_t, SVOGI_INFO_WORDS> laidOutInfo{};
    laidOutInfo[SVOGI_INFO_TILE_COUNTER] = tiles;
    laidOutInfo[SVOGI_INFO_CAPACITY] = tiles;
    laidOutInfo[SVOGI_INFO_LEVEL_COUNT] = static_cast<std::uint32_t>(levels);
    for (std::size_t l = 0; l <= std::size_t(levels); ++l)
        laidOutInfo[SVOGI_INFO_LEVEL_FIRST_NODE + l] = target[l];
    m_info.uploadValues(std::span<const std::uint32_t>(laidOutInfo));
}

}  // namespace svogi
