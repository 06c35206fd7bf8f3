#pragma once
// glTF primitive topologies as triangle lists (internal to core/): triangles (mode 4) as they
// are, triangle strips (5) and fans (6) converted with the winding rule of glTF 2.0, 3.7.2.1
// ("Topology Types"). Points (0) and lines (1, 2, 3) have no triangles.

#include <cstdint>
#include <string>
#include <vector>

namespace svogi {

/// Whether `mode` describes triangles (4, 5 or 6).
bool isTriangleMode(int mode);
/// The mode's name as glTF writes it ("TRIANGLE_FAN"), or "unknown mode N".
std::string gltfModeName(int mode);

/// Three indices per triangle for a primitive of `mode` whose vertices, in order, are
/// `vertices` (its index list, or 0..n-1 without one). Triangles are taken as is; strip
/// triangle i is {v_i, v_(i+1+i%2), v_(i+2-i%2)} and fan triangle i is {v_(i+1), v_(i+2), v_0},
/// both counter-clockwise when the first is. A strip or fan triangle that repeats a vertex
/// index (how strips are stitched together) is left out. Empty for other modes.
std::vector<uint32_t> triangleListIndices(int mode, const std::vector<uint32_t>& vertices);

}  // namespace svogi
