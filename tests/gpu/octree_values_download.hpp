#pragma once
// Test helper: the octree filter's values per node (core/reference/cpu_octree_bricks.hpp's layout)
// from the GPU's per-tile layout (gpu/octree/octree_filter.hpp): a leaf's own input value, an
// interior node's value at its child tile, 0 for a node without children.
#include "core/reference/packed_attributes.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_filter.hpp"
#include "shaders/shared/octree_types.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <utility>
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

/// `values` rounded to binary16 as the leaves store them (packLeafRadiance): the CPU
/// reference's input for a dense volume of the same values as the leaves.
inline std::vector<glm::vec4> inLeafFormat(std::vector<glm::vec4> values) {
    for (glm::vec4& v : values) {
        const auto packed = packLeafRadiance(v);
        v = unpackLeafRadiance(packed[0], packed[1]);
    }
    return values;
}

/// Leaf values as the filter reads them (SVOGI_LEAF_RADIANCE_BYTES per slot): `values` is
/// rounded in place (inLeafFormat), so that a CPU reference computed from it reads exactly what
/// the GPU does, and uploaded packed.
inline GlBuffer leafValueBuffer(std::vector<glm::vec4>& values) {
    values = inLeafFormat(std::move(values));
    std::vector<std::uint32_t> words;
    words.reserve(2 * values.size());
    for (const glm::vec4& v : values) {
        const auto packed = packLeafRadiance(v);  // exact: v is a half already
        words.insert(words.end(), packed.begin(), packed.end());
    }
    return GlBuffer::fromValues("test_leaf_values", std::span<const std::uint32_t>(words));
}

/// The first `count` leaf slots of a leaf radiance buffer (octree_inject, voxel_bounce), decoded.
inline std::vector<glm::vec4> downloadLeafRadiance(const GlBuffer& buffer, std::uint32_t count) {
    const auto words = buffer.downloadValues<std::uint32_t>(0, 2 * std::size_t(count));
    std::vector<glm::vec4> values(count);
    for (std::uint32_t i = 0; i < count; ++i)
        values[i] = unpackLeafRadiance(words[2 * i], words[2 * i + 1]);
    return values;
}

}  // namespace svogi::test
