// The two conservative sets C, the CGAL one (validation/cgal_reference.hpp: exact, on the
// double world coordinates) and the CPU SAT one (core/reference/conservative_voxelizer.hpp: double
// SAT on the float grid coordinates the GPU computes), differ only by ties: voxels that some
// triangle touches or nearly touches, which conservativeTieBand() lists. On the 4 meshes at 32 and
// 64 this asserts that every difference lies in the band, and prints each difference with the
// triangles that decide it (their separation in float and in double grid coordinates, and
// CGAL's verdict for that triangle alone), so that a reader can see which input each set saw.

#include "validation/cgal_reference.hpp"

#include "core/compare/voxel_set_metrics.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "tests/test_meshes.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

namespace svogi {
namespace {

using Indices = std::vector<std::uint64_t>;

Indices minus(const Indices& a, const Indices& b) {
    Indices out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

bool contains(const Indices& sorted, std::uint64_t i) {
    return std::binary_search(sorted.begin(), sorted.end(), i);
}

// Every triangle that comes within `window` voxels of the voxel, in float or double grid
// coordinates, one line each.
std::string decidingTriangles(const Scene& scene, const VoxelGridMap& map, const glm::ivec3& v,
                              double window) {
    const FloatGridTransform transform = floatGridTransform(map);
    const glm::dvec3 boxMin(v), boxMax = boxMin + 1.0;
    std::string out;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            glm::dvec3 f[3], d[3], w[3];
            for (std::size_t k = 0; k < 3; ++k) {
                const glm::vec3& p = mesh.positions[mesh.indices[3 * t + k]];
                f[k] = floatGridCoordinates(transform, p);
                w[k] = glm::dvec3(p);
                d[k] = map.toGrid(w[k]);
            }
            const double sf = triangleBoxSeparation(f[0], f[1], f[2], boxMin, boxMax);
            const double sd = triangleBoxSeparation(d[0], d[1], d[2], boxMin, boxMax);
            if (std::min(std::abs(sf), std::abs(sd)) > window)
                continue;
            const bool cgal =
                triangleMeetsClosedBox(w[0], w[1], w[2], map.voxelMin(v), map.voxelMax(v));
            out += fmt::format(
                "    mesh {} triangle {}: separation {:+.3e} (float grid) {:+.3e} (double grid), "
                "CGAL {}\n",
                m, t, sf, sd, cgal ? "meets" : "misses");
        }
    }
    return out;
}

class ConservativeTiesOnMesh : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(ConservativeTiesOnMesh, CgalAndSatDifferOnlyInsideTheTieBand) {
    const auto [name, resolution] = GetParam();
    const std::filesystem::path path = test::testMeshPath(name);
    SVOGI_SKIP_IF_MISSING_DATA(path);
    const Scene scene = loadScene(path);
    const VoxelGridMap map = VoxelGridMap::around(scene.bounds(), resolution);

    const Indices cgal = sortedLinearIndices(map, cgalConservativeVoxels(scene, map));
    const Indices satFloat = conservativeVoxelSet(scene, map).voxels;
    ConservativeVoxelizerOptions doubleOptions;
    doubleOptions.floatGridCoordinates = false;
    const Indices satDouble = conservativeVoxelSet(scene, map, doubleOptions).voxels;
    const Indices band = conservativeTieBand(scene, map);

    const std::string what = fmt::format("{} at {}", name, resolution);
    std::printf(
        "[ties] %s: |C| CGAL %zu, SAT float grid %zu, SAT double grid %zu; tie band (%.0e voxel) "
        "%zu\n",
        what.c_str(), cgal.size(), satFloat.size(), satDouble.size(), kConservativeTieBracket,
        band.size());
    struct Difference {
        const char* label;
        Indices voxels;
    };
    const Difference differences[] = {
        {"CGAL only (vs SAT float)", minus(cgal, satFloat)},
        {"SAT float only", minus(satFloat, cgal)},
        {"CGAL only (vs SAT double)", minus(cgal, satDouble)},
        {"SAT double only", minus(satDouble, cgal)},
    };
    for (const Difference& difference : differences) {
        std::printf("[ties] %s: %s: %zu\n", what.c_str(), difference.label,
                    difference.voxels.size());
        for (const std::uint64_t i : difference.voxels) {
            const glm::ivec3 v = map.voxelFromLinearIndex(i);
            std::printf("  voxel (%d, %d, %d), %s the band:\n%s", v.x, v.y, v.z,
                        contains(band, i) ? "inside" : "OUTSIDE",
                        decidingTriangles(scene, map, v, 1e-3).c_str());
            EXPECT_TRUE(contains(band, i)) << what << ": " << difference.label << " voxel (" << v.x
                                           << ", " << v.y << ", " << v.z << ") is no tie";
        }
    }
    std::fflush(stdout);
    RecordProperty("tie_band_" + std::string(name) + "_" + std::to_string(resolution),
                   static_cast<int>(band.size()));
}

INSTANTIATE_TEST_SUITE_P(Meshes, ConservativeTiesOnMesh, test::testMeshParameters(),
                         test::testMeshParameterName);

}  // namespace
}  // namespace svogi
