#include "core/scene/geometry_audit.hpp"

#include "core/error.hpp"
#include "core/scene/position_precision.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_set>
#include <vector>

namespace svogi {

namespace {

// A triangle's three positions sorted, so that every order of them gives the same key; -0 is
// made +0 so that the two zeros (equal positions) compare equal bit for bit.
using TriangleKey = std::array<glm::vec3, 3>;

TriangleKey keyOf(const Mesh& mesh, std::size_t triangle) {
    TriangleKey key;
    for (int k = 0; k < 3; ++k)
        key[k] = mesh.positions[mesh.indices[3 * triangle + k]] + glm::vec3(0.0f);
    const auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    std::sort(key.begin(), key.end(), less);
    return key;
}

std::uint64_t hashOf(const TriangleKey& key) {
    // FNV-1a over the nine coordinates' bits.
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const glm::vec3& p : key)
        for (int k = 0; k < 3; ++k) {
            h ^= std::bit_cast<std::uint32_t>(p[k]);
            h *= 0x100000001b3ull;
        }
    return h;
}

struct KeyedTriangle {
    std::uint64_t hash;
    std::uint32_t mesh;
    std::uint32_t triangle;
};

// The triangles that repeat another: the entries less the distinct keys, found by sorting
// the hashes and comparing the keys within each run of equal hashes (a run is one key but
// for a collision).
std::size_t countDuplicates(const Scene& scene, std::vector<KeyedTriangle>& entries) {
    std::sort(entries.begin(), entries.end(),
              [](const KeyedTriangle& a, const KeyedTriangle& b) { return a.hash < b.hash; });
    std::size_t duplicates = 0;
    std::vector<TriangleKey> distinct;
    for (std::size_t begin = 0; begin < entries.size();) {
        std::size_t end = begin + 1;
        while (end < entries.size() && entries[end].hash == entries[begin].hash)
            ++end;
        if (end - begin > 1) {
            distinct.clear();
            for (std::size_t i = begin; i < end; ++i) {
                const TriangleKey key = keyOf(scene.meshes[entries[i].mesh], entries[i].triangle);
                if (std::find(distinct.begin(), distinct.end(), key) == distinct.end())
                    distinct.push_back(key);
                else
                    ++duplicates;
            }
        }
        begin = end;
    }
    return duplicates;
}

}  // namespace

bool isDegenerateTriangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    if (a == b || b == c || a == c)
        return true;
    // In double: the differences and products of float coordinates lose nothing that matters
    // against the float spacing the height is compared with.
    const glm::dvec3 da(a), db(b), dc(c);
    const glm::dvec3 ab = db - da, ac = dc - da, bc = dc - db;
    const double longest =
        std::sqrt(std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(bc, bc)}));
    const double twiceArea = glm::length(glm::cross(ab, ac));
    const double height = twiceArea / longest;
    const glm::dvec3 farthest = glm::max(glm::abs(da), glm::max(glm::abs(db), glm::abs(dc)));
    return height <= floatSpacingAt(std::max({farthest.x, farthest.y, farthest.z}));
}

std::vector<std::uint32_t> indicesWithoutRepeats(const Mesh& mesh, std::size_t& repeats) {
    // Each triangle rotated so that its smallest index comes first: one key per cyclic order,
    // so the reversed triangle (the other winding) keeps its own key.
    struct Key {
        std::uint32_t a, b, c;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = 0xcbf29ce484222325ull;
            for (const std::uint32_t v : {k.a, k.b, k.c}) {
                h ^= v;
                h *= 0x100000001b3ull;
            }
            return static_cast<std::size_t>(h);
        }
    };
    std::unordered_set<Key, KeyHash> seen;
    seen.reserve(mesh.triangleCount());
    std::vector<std::uint32_t> kept;
    kept.reserve(mesh.indices.size());
    repeats = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t* i = &mesh.indices[3 * t];
        const int first = i[0] <= i[1] && i[0] <= i[2] ? 0 : i[1] <= i[2] ? 1 : 2;
        const Key key{i[first], i[(first + 1) % 3], i[(first + 2) % 3]};
        if (!seen.insert(key).second) {
            ++repeats;
            continue;
        }
        kept.insert(kept.end(), i, i + 3);
    }
    return kept;
}

GeometryAudit auditGeometry(const Scene& scene) {
    GeometryAudit audit;
    std::vector<KeyedTriangle> surfaces;
    surfaces.reserve(scene.triangleCount());
    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const Mesh& mesh = scene.meshes[mi];
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            ++audit.triangles;
            const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1],
                           i2 = mesh.indices[3 * t + 2];
            if (i0 == i1 || i1 == i2 || i0 == i2) {
                ++audit.degenerate;
                ++audit.repeatedIndex;
                continue;
            }
            if (isDegenerateTriangle(mesh.positions[i0], mesh.positions[i1], mesh.positions[i2])) {
                ++audit.degenerate;
                continue;
            }
            surfaces.push_back({hashOf(keyOf(mesh, t)), static_cast<std::uint32_t>(mi),
                                static_cast<std::uint32_t>(t)});
        }
    }
    audit.duplicate = countDuplicates(scene, surfaces);
    return audit;
}

void checkGeometry(const Scene& scene, const GeometryAudit& audit) {
    const std::string where = scene.source.empty() ? scene.name : scene.source.string();
    if (audit.allDegenerate())
        throw Error(FileLoc{where},
                    fmt::format("all {} triangles are degenerate (zero area: a repeated index, "
                                "coincident or collinear vertices): there is no surface to render",
                                audit.triangles));
    // One line each on stderr, as the program's other warnings (`svogi: warning: ...`): spdlog's
    // default logger writes to stdout, where it would break `svogi scene --json`.
    if (audit.degenerate > 0)
        std::fprintf(stderr,
                     "svogi: warning: %s: %zu of %zu triangles are degenerate (zero area: a "
                     "repeated index, coincident or collinear vertices): they mark only points "
                     "and edges\n",
                     where.c_str(), audit.degenerate, audit.triangles);
    if (audit.duplicate > 0)
        std::fprintf(stderr,
                     "svogi: warning: %s: %zu of %zu triangles repeat another triangle's three "
                     "positions: they add no surface and cost voxelization time\n",
                     where.c_str(), audit.duplicate, audit.triangles);
}

}  // namespace svogi
