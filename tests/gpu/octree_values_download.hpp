#pragma once
// Test helper: the octree filter's values per node (core/reference/cpu_octree_bricks.hpp's layout)
// from the GPU's per-tile layout (gpu/octree/octree_filter.hpp): a leaf's own input value, an
// interior node's value at its child tile, 0 for a node without children.
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_filter.hpp"
#include "shaders/shared/octree_types.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace svogi::test {

/// Direction d (-1: isotropic; 0..5 the directional values) of every node of `pool`.
inline std::vector<glm::vec4> octreeValuesPerNode(const OctreeBuildStage& build,
                                                  const OctreeFilterStage& filter,
                                                  const std::vector<std::uint32_t>& pool,
                                                  const std::vector<glm::vec4>& leafValues,
                                                  int direction = -1) {
    const std::uint32_t tiles = filter.tiles();
    const GlBuffer& buffer = direction < 0 ? filter.nodeValues() : filter.directionalValues();
    const std::vector<glm::vec4> perTile =
        buffer.downloadValues<glm::vec4>(direction < 0 ? 0 : std::size_t(direction) * tiles, tiles);
    const std::uint32_t firstLeaf = build.levelFirstNode()[std::size_t(build.levelCount() - 1)];
    std::vector<glm::vec4> values(pool.size(), glm::vec4(0.0f));
    for (std::uint32_t node = 0; node < pool.size(); ++node) {
        if (node >= firstLeaf) {
            values[node] = leafValues.at(node - firstLeaf);
            continue;
        }
        const std::uint32_t child = pool[node] & SVOGI_NODE_CHILD_MASK;
        if (child != 0)
            values[node] = perTile.at(child / SVOGI_TILE_NODES);
    }
    return values;
}

}  // namespace svogi::test
