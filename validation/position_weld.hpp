#pragma once
// Merges a mesh's vertices that sit at exactly the same position, for the references that read
// topology (CGAL's solid set, and through it the leak test; cgal_reference.hpp). Exporters split
// a vertex wherever its normal or UV differs (glTF's Box is 24 vertices for 8 corners), so the
// faces of a closed surface share no index across a crease and the soup, read by index, has
// border edges everywhere. Welding gives those references the surface's real connectivity; the
// positions, and so every triangle as a point set, are unchanged, and the GPU's input is not
// touched.
//
// "Same position" is exact: the three floats are bit-equal, with -0 and +0 taken as one value.
// Exporters write the split copies of a vertex from one value, so they are bit-equal; no
// tolerance is used, since one would also merge distinct vertices of a fine feature and close
// real cracks, which the reference must see as they are.

#include "core/reference/cpu_work_limits.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace svogi {

/// A mesh's distinct positions and, for each vertex, which one it is.
struct WeldedPositions {
    std::vector<glm::vec3> positions;    ///< distinct, in the order of their first vertex
    std::vector<std::uint32_t> indexOf;  ///< per input vertex: its index into `positions`
};

/// Bytes the weld holds per input vertex at its peak: a sort order and the remap (4 bytes
/// each) and the distinct positions (12 bytes each, at most one per vertex).
inline constexpr std::uint64_t kWeldBytesPerVertex = 20;

/// Welds bit-equal positions (see the file comment). The weld's memory is checked against
/// `limits` first, named "<what>: the position weld of N vertices". At most 2^32 vertices.
WeldedPositions weldEqualPositions(std::span<const glm::vec3> positions,
                                   const CpuWorkLimits& limits, std::string_view what);

}  // namespace svogi
