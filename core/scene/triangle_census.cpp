#include "core/scene/triangle_census.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>

namespace svogi {

namespace {

using PositionKey = std::array<std::uint32_t, 9>;  // the three positions' float bits, in order

PositionKey keyOf(const Mesh& mesh, std::size_t t) {
    PositionKey key;
    for (std::size_t c = 0; c < 3; ++c) {
        const glm::vec3& p = mesh.positions[mesh.indices[3 * t + c]];
        for (int i = 0; i < 3; ++i)
            key[3 * c + static_cast<std::size_t>(i)] = std::bit_cast<std::uint32_t>(p[i]);
    }
    return key;
}

struct TriangleId {
    std::uint32_t mesh;
    std::uint64_t triangle;
};

// Marks, per mesh and triangle, whether it repeats an earlier triangle of the scene (in mesh,
// then triangle order): a sort of all triangles by their position key, the first of each run
// kept.
std::vector<std::vector<bool>> repeatedTriangles(const Scene& scene) {
    std::vector<TriangleId> ids;
    ids.reserve(scene.triangleCount());
    for (std::uint32_t m = 0; m < scene.meshes.size(); ++m)
        for (std::uint64_t t = 0; t < scene.meshes[m].triangleCount(); ++t)
            ids.push_back({m, t});
    std::vector<PositionKey> keys(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
        keys[i] = keyOf(scene.meshes[ids[i].mesh], ids[i].triangle);
    std::vector<std::uint32_t> order(ids.size());
    std::iota(order.begin(), order.end(), 0u);
    // Stable on equal keys, so the earliest of a run comes first.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    std::vector<std::vector<bool>> repeated(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        repeated[m].assign(scene.meshes[m].triangleCount(), false);
    for (std::size_t i = 1; i < order.size(); ++i)
        if (keys[order[i]] == keys[order[i - 1]])
            repeated[ids[order[i]].mesh][ids[order[i]].triangle] = true;
    return repeated;
}

}  // namespace

nlohmann::json TriangleCensus::toJson() const {
    return {{"triangles", triangles},          {"degenerate", degenerate()},
            {"repeated_index", repeatedIndex}, {"coincident", coincident},
            {"collinear", collinear},          {"duplicates", duplicates}};
}

namespace {

TriangleCensus censusOf(const Scene& scene, const std::vector<std::vector<bool>>& repeated) {
    TriangleCensus census;
    for (const Mesh& mesh : scene.meshes)
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            ++census.triangles;
            const std::uint32_t* idx = &mesh.indices[3 * t];
            if (idx[0] == idx[1] || idx[1] == idx[2] || idx[2] == idx[0]) {
                ++census.repeatedIndex;
                continue;
            }
            const glm::dvec3 a(mesh.positions[idx[0]]), b(mesh.positions[idx[1]]),
                c(mesh.positions[idx[2]]);
            if (a == b && b == c)
                ++census.coincident;
            else if (glm::cross(b - a, c - a) == glm::dvec3(0.0))
                ++census.collinear;
        }
    for (const std::vector<bool>& mesh : repeated)
        census.duplicates += static_cast<std::uint64_t>(std::count(mesh.begin(), mesh.end(), true));
    return census;
}

}  // namespace

TriangleCensus triangleCensus(const Scene& scene) {
    return censusOf(scene, repeatedTriangles(scene));
}

UniqueTriangles withoutRepeatedTriangles(const Scene& scene) {
    UniqueTriangles out;
    const std::vector<std::vector<bool>> repeated = repeatedTriangles(scene);
    out.census = censusOf(scene, repeated);
    out.scene.name = scene.name;
    out.scene.source = scene.source;
    out.scene.materials.resize(1);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        Mesh unique;
        unique.name = mesh.name;
        unique.positions = mesh.positions;
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
            if (!repeated[m][t])
                unique.indices.insert(unique.indices.end(), mesh.indices.begin() + 3 * t,
                                      mesh.indices.begin() + 3 * t + 3);
        if (!unique.indices.empty())
            out.scene.meshes.push_back(std::move(unique));
    }
    return out;
}

}  // namespace svogi
