#include "core/reference/cpu_octree.hpp"

#include "core/error.hpp"
#include "shaders/shared/octree_types.h"

#include <algorithm>
#include <bit>
#include <tuple>

namespace svogi {

namespace {

/// Spreads the low 21 bits of v to every third bit (voxels up to 2048 per side use 11).
std::uint64_t spreadBits(std::uint32_t v) {
    std::uint64_t x = v & 0x1FFFFFu;
    x = (x | (x << 32)) & 0x001F00000000FFFFull;
    x = (x | (x << 16)) & 0x001F0000FF0000FFull;
    x = (x | (x << 8)) & 0x100F00F00F00F00Full;
    x = (x | (x << 4)) & 0x10C30C30C30C30C3ull;
    x = (x | (x << 2)) & 0x1249249249249249ull;
    return x;
}

std::uint64_t mortonCode(const glm::uvec3& v) {
    return spreadBits(v.x) | (spreadBits(v.y) << 1) | (spreadBits(v.z) << 2);
}

std::uint32_t compactBits(std::uint64_t x) {
    x &= 0x1249249249249249ull;
    x = (x | (x >> 2)) & 0x10C30C30C30C30C3ull;
    x = (x | (x >> 4)) & 0x100F00F00F00F00Full;
    x = (x | (x >> 8)) & 0x001F0000FF0000FFull;
    x = (x | (x >> 16)) & 0x001F00000000FFFFull;
    x = (x | (x >> 32)) & 0x1FFFFFull;
    return static_cast<std::uint32_t>(x);
}

glm::uvec3 mortonDecode(std::uint64_t m) {
    return {compactBits(m), compactBits(m >> 1), compactBits(m >> 2)};
}

bool canonicalLess(const glm::uvec3& a, const glm::uvec3& b) {
    return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
}

}  // namespace

void sortCellsCanonically(std::vector<glm::uvec3>& cells) {
    std::sort(cells.begin(), cells.end(), canonicalLess);
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

OctreeCells canonicalCells(std::span<const std::uint32_t> nodeChild, int levelCount) {
    SVOGI_CHECK(levelCount >= 1 && levelCount <= static_cast<int>(SVOGI_MAX_LEVELS),
                "octree walk: level count {} outside 1..{}", levelCount, SVOGI_MAX_LEVELS);
    SVOGI_CHECK(nodeChild.size() >= SVOGI_TILE_NODES, "octree walk: a pool of {} nodes has no root",
                nodeChild.size());
    OctreeCells cells(static_cast<std::size_t>(levelCount));
    std::vector<bool> reached(nodeChild.size(), false);
    struct Entry {
        std::uint32_t node;
        glm::uvec3 cell;
    };
    // Breadth first, one level at a time.
    std::vector<Entry> current{{0u, glm::uvec3(0u)}};
    reached[0] = true;
    for (int level = 0; level < levelCount; ++level) {
        const bool leaf = level == levelCount - 1;
        std::vector<Entry> next;
        for (const Entry& e : current) {
            const std::uint32_t word = nodeChild[e.node];
            const std::uint32_t child = word & SVOGI_NODE_CHILD_MASK;
            const bool flagged = (word & SVOGI_NODE_FLAG) != 0;
            if (leaf) {
                SVOGI_CHECK(child == 0, "octree walk: leaf node {} (level {}) has children at {}",
                            e.node, level, child);
                if (flagged)
                    cells[static_cast<std::size_t>(level)].push_back(e.cell);
                continue;
            }
            SVOGI_CHECK(!flagged, "octree walk: interior node {} (level {}) keeps its flag bit",
                        e.node, level);
            if (child == 0)
                continue;
            SVOGI_CHECK(child % SVOGI_TILE_NODES == 0,
                        "octree walk: node {} points at {}, not a multiple of 8", e.node, child);
            SVOGI_CHECK(std::size_t(child) + SVOGI_TILE_NODES <= nodeChild.size(),
                        "octree walk: node {} points at {}, beyond the pool of {} nodes", e.node,
                        child, nodeChild.size());
            cells[static_cast<std::size_t>(level)].push_back(e.cell);
            for (std::uint32_t c = 0; c < SVOGI_TILE_NODES; ++c) {
                const std::uint32_t node = child + c;
                SVOGI_CHECK(!reached[node], "octree walk: node {} reached twice (again from {})",
                            node, e.node);
                reached[node] = true;
                next.push_back({node, e.cell * 2u + glm::uvec3(c & 1u, (c >> 1) & 1u, c >> 2)});
            }
        }
        // Every tile of leaves must hold at least one occupied leaf: one whose leaves are all
        // empty would be octree where no fragment fell. (Interior tiles may be all empty: the
        // brick-support margin subdivides nodes next to geometry, whose children hold none.)
        if (level + 1 == levelCount - 1) {
            const bool nextIsLeaf = true;
            for (std::size_t t = 0; t < next.size(); t += SVOGI_TILE_NODES) {
                bool any = false;
                for (std::size_t c = 0; c < SVOGI_TILE_NODES; ++c) {
                    const std::uint32_t word = nodeChild[next[t + c].node];
                    any = any || (nextIsLeaf ? (word & SVOGI_NODE_FLAG) != 0
                                             : (word & SVOGI_NODE_CHILD_MASK) != 0);
                }
                SVOGI_CHECK(any, "octree walk: tile at node {} (level {}) has no occupied node",
                            next[t].node, level + 1);
            }
        }
        current = std::move(next);
    }
    for (std::vector<glm::uvec3>& level : cells)
        sortCellsCanonically(level);
    return cells;
}

CpuOctree::CpuOctree(std::span<const glm::uvec3> voxels, int resolution)
    : m_resolution(resolution) {
    constexpr int kMax = SVOGI_FRAGMENT_MAX_RESOLUTION;
    SVOGI_CHECK(resolution >= 1 && resolution <= kMax &&
                    std::has_single_bit(static_cast<unsigned>(resolution)),
                "cpu octree: resolution {} is not a power of two in 1..{}", resolution, kMax);
    const int log2N = std::countr_zero(static_cast<unsigned>(resolution));
    const int levels = log2N + 1;
    const auto n = static_cast<std::uint32_t>(resolution);

    // Morton order of the voxels is Morton order at every level (a cell's code is a prefix of
    // its voxels' codes), which fixes the allocation order: level by level, in Morton order of
    // the parent cells.
    std::vector<std::uint64_t> codes;
    codes.reserve(voxels.size());
    for (const glm::uvec3& v : voxels) {
        SVOGI_CHECK(v.x < n && v.y < n && v.z < n, "cpu octree: voxel ({}, {}, {}) outside {}^3",
                    v.x, v.y, v.z, n);
        codes.push_back(mortonCode(v));
    }
    std::sort(codes.begin(), codes.end());
    codes.erase(std::unique(codes.begin(), codes.end()), codes.end());

    // Per level, the occupied cells' codes (sorted, unique); interior levels then gain the
    // brick-support margin below.
    std::vector<std::vector<std::uint64_t>> levelCodes(static_cast<std::size_t>(levels));
    for (int level = 0; level < levels; ++level) {
        const int shift = 3 * (log2N - level);
        std::vector<std::uint64_t>& lc = levelCodes[static_cast<std::size_t>(level)];
        for (std::uint64_t c : codes) {
            const std::uint64_t cell = c >> shift;
            if (lc.empty() || lc.back() != cell)
                lc.push_back(cell);
        }
    }

    // The brick-support margin (docs/octree.md, "Which nodes get a brick"): a node's brick
    // holds its children and the first children of its upper neighbours, and is read for the
    // lower half of those cells, so for every occupied cell c of level l + 2 whose coordinates
    // are even along a set e of axes, the node of level l + 1 at (c >> 1) - e must exist: its
    // parent, of level l, is subdivided too. Those parents lie in the subdivided set of their
    // own level already (by the same rule one level up), so each level's set stays a subset of
    // the children of the one above.
    for (int level = 0; level + 2 < levels; ++level) {
        std::vector<std::uint64_t>& lc = levelCodes[static_cast<std::size_t>(level)];
        for (std::uint64_t code : levelCodes[static_cast<std::size_t>(level) + 2]) {
            const glm::uvec3 c = mortonDecode(code);
            const glm::uvec3 half = c >> 1u;
            for (unsigned e = 1; e < 8; ++e) {
                const glm::uvec3 side(e & 1u, (e >> 1) & 1u, (e >> 2) & 1u);
                bool usable = true;
                for (int a = 0; a < 3; ++a)
                    usable = usable && (side[a] == 0 || ((c[a] & 1u) == 0 && half[a] >= 1u));
                if (usable)
                    lc.push_back(mortonCode((half - side) >> 1u));
            }
        }
        std::sort(lc.begin(), lc.end());
        lc.erase(std::unique(lc.begin(), lc.end()), lc.end());
    }

    m_levelFirstNode.assign(static_cast<std::size_t>(levels) + 1, 0u);
    m_levelFirstNode[1] = SVOGI_TILE_NODES;
    for (int level = 1; level < levels; ++level) {
        const auto parents =
            static_cast<std::uint32_t>(levelCodes[static_cast<std::size_t>(level - 1)].size());
        m_levelFirstNode[static_cast<std::size_t>(level) + 1] =
            m_levelFirstNode[static_cast<std::size_t>(level)] + parents * SVOGI_TILE_NODES;
    }
    m_nodeChild.assign(m_levelFirstNode.back(), 0u);

    // nodeOf[i]: node of level l's i-th occupied cell. The i-th occupied cell of level l gets
    // the i-th tile of level l + 1.
    std::vector<std::uint32_t> nodeOf;
    if (!levelCodes[0].empty())
        nodeOf.push_back(0u);
    for (int level = 0; level < levels; ++level) {
        const auto l = static_cast<std::size_t>(level);
        if (level == levels - 1) {
            for (std::uint32_t node : nodeOf)
                m_nodeChild[node] = SVOGI_NODE_FLAG;
            break;
        }
        for (std::size_t i = 0; i < nodeOf.size(); ++i)
            m_nodeChild[nodeOf[i]] =
                m_levelFirstNode[l + 1] + static_cast<std::uint32_t>(i) * SVOGI_TILE_NODES;
        std::vector<std::uint32_t> childNodeOf;
        childNodeOf.reserve(levelCodes[l + 1].size());
        std::size_t parent = 0;
        for (std::uint64_t code : levelCodes[l + 1]) {
            while (levelCodes[l][parent] != code >> 3)
                ++parent;
            childNodeOf.push_back(m_nodeChild[nodeOf[parent]] +
                                  static_cast<std::uint32_t>(code & 7u));
        }
        nodeOf = std::move(childNodeOf);
    }

    m_cells.resize(static_cast<std::size_t>(levels));
    for (int level = 0; level < levels; ++level) {
        std::vector<glm::uvec3>& cells = m_cells[static_cast<std::size_t>(level)];
        for (std::uint64_t code : levelCodes[static_cast<std::size_t>(level)])
            cells.push_back(mortonDecode(code));
        sortCellsCanonically(cells);
    }
}

std::uint32_t CpuOctree::nodeCount(int level) const {
    SVOGI_CHECK(level >= 0 && level < levelCount(), "cpu octree: level {} outside 0..{}", level,
                levelCount() - 1);
    const auto l = static_cast<std::size_t>(level);
    return m_levelFirstNode[l + 1] - m_levelFirstNode[l];
}

std::vector<std::uint32_t> CpuOctree::nodesPerLevel() const {
    std::vector<std::uint32_t> counts;
    for (int level = 0; level < levelCount(); ++level)
        counts.push_back(nodeCount(level));
    return counts;
}

const std::vector<glm::uvec3>& CpuOctree::occupiedCells(int level) const {
    SVOGI_CHECK(level >= 0 && level < levelCount(), "cpu octree: level {} outside 0..{}", level,
                levelCount() - 1);
    return m_cells[static_cast<std::size_t>(level)];
}

}  // namespace svogi
