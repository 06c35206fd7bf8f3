#pragma once
// glTF morph targets at their default weights (internal to core/): glTF 2.0, 3.7.2.2 — the
// rendered attribute is the base one plus the sum of weight_i times target i's displacement,
// with the node's weights when it has them, else the mesh's. svogi renders this static pose:
// animations of the weights are not applied.

#include "core/io/load_gltf_accessor.hpp"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace svogi {

/// One weight per morph target of `mesh`'s primitives: `node.weights` when not empty, else
/// `mesh.weights`; a target neither gives a weight to has weight 0.
std::vector<float> defaultMorphWeights(const tinygltf::Node& node, const tinygltf::Mesh& mesh);

/// Adds each target's `semantic` displacement (POSITION, NORMAL or TANGENT: VEC3) times its
/// weight to `values`, whose elements are `stride` floats (3, or 4 for a tangent: w is left
/// as it is). A target without the semantic, or with weight 0, adds nothing. Throws (through
/// `reader`) when a displacement accessor's count differs from the vertex count.
void addMorphDisplacements(const GltfAccessorReader& reader, const tinygltf::Primitive& primitive,
                           const std::vector<float>& weights, const char* semantic, bool quantized,
                           size_t stride, std::vector<float>& values,
                           const std::string& primitiveName);

/// Warns once when a target with a non-zero weight displaces attributes svogi does not morph
/// (TEXCOORD_n, COLOR_n).
void warnAboutUnmorphedAttributes(const std::string& path, const tinygltf::Primitive& primitive,
                                  const std::vector<float>& weights,
                                  const std::string& primitiveName);

}  // namespace svogi
