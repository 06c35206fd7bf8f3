#include "core/reference/cpu_octree_bricks.hpp"
#include "core/reference/volume_filter.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace svogi {

namespace {

constexpr std::uint32_t kChildMask = 0x7FFFFFFFu;  // SVOGI_NODE_CHILD_MASK

void checkLevels(std::span<const std::uint32_t> nodeChild, int levelCount) {
    SVOGI_CHECK(levelCount >= 1 && levelCount <= 12, "octree: {} levels (1..12)", levelCount);
    SVOGI_CHECK(nodeChild.size() >= 8, "octree: a pool of {} nodes has no root tile",
                nodeChild.size());
}

}  // namespace

std::vector<OctreeNodeCell> octreeNodeCells(std::span<const std::uint32_t> nodeChild,
                                            int levelCount) {
    checkLevels(nodeChild, levelCount);
    std::vector<OctreeNodeCell> cells(nodeChild.size());
    cells[0] = {0, glm::uvec3(0u)};
    std::vector<std::uint32_t> frontier{0u};
    for (int level = 0; level + 1 < levelCount; ++level) {
        std::vector<std::uint32_t> next;
        for (std::uint32_t node : frontier) {
            const std::uint32_t child = nodeChild[node] & kChildMask;
            if (child == 0)
                continue;
            SVOGI_CHECK(child % 8 == 0 && child + 8 <= nodeChild.size(),
                        "octree: node {} points at {}, outside the pool", node, child);
            for (std::uint32_t c = 0; c < 8; ++c) {
                const glm::uvec3 octant(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u);
                SVOGI_CHECK(cells[child + c].level < 0, "octree: node {} reached twice", child + c);
                cells[child + c] = {level + 1, 2u * cells[node].cell + octant};
                next.push_back(child + c);
            }
        }
        frontier = std::move(next);
    }
    return cells;
}

std::uint32_t octreeFindNode(std::span<const std::uint32_t> nodeChild, const glm::uvec3& cell,
                             int level, int levelCount) {
    checkLevels(nodeChild, levelCount);
    std::uint32_t node = 0;
    for (int l = 0; l < level; ++l) {
        const std::uint32_t child = nodeChild[node] & kChildMask;
        if (child == 0)
            return kOctreeNoNode;
        const glm::uvec3 bit = (cell >> static_cast<unsigned>(level - 1 - l)) & 1u;
        node = child + (bit.x | (bit.y << 1) | (bit.z << 2));
        SVOGI_CHECK(node < nodeChild.size(), "octree: node {} outside the pool", node);
    }
    return node;
}

std::vector<glm::vec4> octreeNodeValues(std::span<const std::uint32_t> nodeChild,
                                        std::span<const std::uint32_t> levelFirstNode,
                                        std::span<const glm::vec4> leafValues) {
    SVOGI_CHECK(levelFirstNode.size() >= 2, "octree: no level ranges");
    const std::size_t levels = levelFirstNode.size() - 1;
    const std::uint32_t firstLeaf = levelFirstNode[levels - 1];
    const std::uint32_t end = levelFirstNode[levels];
    SVOGI_CHECK(end <= nodeChild.size() && leafValues.size() >= end - firstLeaf,
                "octree: {} leaf values for {} leaves in a pool of {}", leafValues.size(),
                end - firstLeaf, nodeChild.size());
    std::vector<glm::vec4> values(nodeChild.size(), glm::vec4(0.0f));
    for (std::uint32_t node = firstLeaf; node < end; ++node)
        values[node] = leafValues[node - firstLeaf];
    // Children lie in later ranges, so a backwards sweep has them ready.
    for (std::uint32_t node = firstLeaf; node-- > 0;) {
        const std::uint32_t child = nodeChild[node] & kChildMask;
        if (child == 0)
            continue;
        std::array<glm::vec4, 8> children;
        for (std::uint32_t c = 0; c < 8; ++c)
            children[c] = values[child + c];
        values[node] = isotropicParent(children);
    }
    return values;
}

std::uint32_t brickPoolBricksPerAxis(std::uint32_t brickCount) {
    std::uint32_t b = 1;
    while (std::uint64_t(b) * b * b < brickCount)
        ++b;
    return b;
}

glm::vec4 octreeBrickSample(std::span<const std::uint32_t> nodeChild,
                            std::span<const glm::vec4> nodeValues, int levelCount,
                            const glm::uvec3& cell, int level, const glm::ivec3& sample) {
    SVOGI_CHECK(level >= -1 && level + 1 < levelCount, "octree: no brick at level {} of {}", level,
                levelCount);
    const glm::ivec3 child = 2 * glm::ivec3(cell) + sample;
    const int size = 1 << (level + 1);
    if (glm::any(glm::lessThan(child, glm::ivec3(0))) ||
        glm::any(glm::greaterThanEqual(child, glm::ivec3(size))))
        return glm::vec4(0.0f);
    const std::uint32_t node = octreeFindNode(nodeChild, glm::uvec3(child), level + 1, levelCount);
    return node == kOctreeNoNode ? glm::vec4(0.0f) : nodeValues[node];
}

glm::vec4 denseBrickSample(std::span<const glm::vec4> childLevel, int n, const glm::uvec3& cell,
                           const glm::ivec3& sample) {
    SVOGI_CHECK(childLevel.size() == std::size_t(n) * n * n, "denseBrickSample: {} texels for {}^3",
                childLevel.size(), n);
    const glm::ivec3 t = 2 * glm::ivec3(cell) + sample;
    if (glm::any(glm::lessThan(t, glm::ivec3(0))) ||
        glm::any(glm::greaterThanEqual(t, glm::ivec3(n))))
        return glm::vec4(0.0f);
    return childLevel[static_cast<std::size_t>(t.x) +
                      std::size_t(n) * (static_cast<std::size_t>(t.y) +
                                        std::size_t(n) * static_cast<std::size_t>(t.z))];
}

}  // namespace svogi
