#include "validation/position_weld.hpp"

#include "core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>

namespace svogi {

namespace {

// The position as three bit patterns, -0 read as +0: equal keys are the same position.
std::array<std::uint32_t, 3> positionKey(const glm::vec3& p) {
    const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f == 0.0f ? 0.0f : f); };
    return {bits(p.x), bits(p.y), bits(p.z)};
}

}  // namespace

WeldedPositions weldEqualPositions(std::span<const glm::vec3> positions,
                                   const CpuWorkLimits& limits, std::string_view what) {
    const std::size_t n = positions.size();
    limits.requireMemory(fmt::format("{}: the position weld of {} vertices", what, n),
                         std::uint64_t{n} * kWeldBytesPerVertex,
                         fmt::format("{} bytes per vertex: a sort order, a remap and the "
                                     "distinct positions",
                                     kWeldBytesPerVertex));
    SVOGI_CHECK(n <= std::uint64_t{UINT32_MAX}, "{}: {} vertices, more than 32-bit indices hold",
                what, n);
    // Sorting by (key, index) puts each position's vertices together, first vertex first (no
    // hash map: the sort's memory is the order itself, and the result does not depend on a
    // hash).
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), std::uint32_t{0});
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const auto ka = positionKey(positions[a]), kb = positionKey(positions[b]);
        return ka != kb ? ka < kb : a < b;
    });
    limits.checkTime(std::string(what) + ": the position weld");
    WeldedPositions out;
    // First each vertex's first vertex at its position...
    out.indexOf.resize(n);
    for (std::size_t i = 0; i < n;) {
        const std::uint32_t first = order[i];
        const auto key = positionKey(positions[first]);
        for (; i < n && positionKey(positions[order[i]]) == key; ++i)
            out.indexOf[order[i]] = first;
    }
    order = {};
    out.positions.reserve(n);  // as charged above
    // ...then, in vertex order, a new index for each first vertex, which comes before the
    // vertices that share its position and so already has its index when they ask for it.
    for (std::size_t v = 0; v < n; ++v) {
        const std::uint32_t first = out.indexOf[v];
        if (first == v) {
            out.indexOf[v] = static_cast<std::uint32_t>(out.positions.size());
            out.positions.push_back(positions[v]);
        } else {
            out.indexOf[v] = out.indexOf[first];
        }
    }
    return out;
}

}  // namespace svogi
