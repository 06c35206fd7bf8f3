// The CPU reference voxelizer against answers worked out by hand: which pixel centres a
// triangle covers, at which depth, with which averages.
#include "core/reference/cpu_voxelizer.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <tuple>

namespace svogi {
namespace {

// A unit grid with its origin at 0, so grid coordinates are world coordinates.
VoxelGridMap unitGrid(int n) {
    return VoxelGridMap(glm::dvec3(0.0), 1.0, n);
}

Material colour(glm::vec4 c) {
    Material m;
    m.baseColorFactor = c;
    return m;
}

// A scene of triangles (three points each) in one mesh with flat normals.
Scene triangles(const std::vector<glm::vec3>& points, const Material& material) {
    Scene scene;
    scene.materials.push_back(material);
    Mesh mesh;
    for (std::size_t i = 0; i < points.size(); ++i) {
        mesh.positions.push_back(points[i]);
        mesh.indices.push_back(static_cast<std::uint32_t>(i));
    }
    for (std::size_t t = 0; t + 2 < points.size(); t += 3) {
        const glm::vec3 n =
            glm::normalize(glm::cross(points[t + 1] - points[t], points[t + 2] - points[t]));
        for (int k = 0; k < 3; ++k)
            mesh.normals.push_back(n);
    }
    scene.meshes.push_back(mesh);
    return scene;
}

using VoxelSet = std::set<std::tuple<int, int, int>>;

VoxelSet voxelSet(const CpuVoxelization& v) {
    VoxelSet set;
    for (const CpuVoxel& x : v.voxels)
        set.insert({x.voxel.x, x.voxel.y, x.voxel.z});
    return set;
}

TEST(CpuVoxelizer, AxisAlignedSquareCoversTheCentresInside) {
    // x in [2.3, 7.8], y in [3.6, 9.2] at z = 5.5: centres i + 1/2 with i = 2..7 and
    // j = 4..8, i.e. 6 x 5 voxels in layer 5, each from exactly one of the two triangles.
    const glm::vec3 a(2.3f, 3.6f, 5.5f), b(7.8f, 3.6f, 5.5f), c(7.8f, 9.2f, 5.5f),
        d(2.3f, 9.2f, 5.5f);
    const Scene scene = triangles({a, b, c, a, c, d}, colour({0.2f, 0.4f, 0.6f, 1.0f}));
    const CpuVoxelization v = voxelizeOnCpu(scene, unitGrid(16));
    VoxelSet expected;
    for (int i = 2; i <= 7; ++i)
        for (int j = 4; j <= 8; ++j)
            expected.insert({i, j, 5});
    EXPECT_EQ(voxelSet(v), expected);
    EXPECT_EQ(v.stats.fragments, 30u);
    for (const CpuVoxel& x : v.voxels) {
        EXPECT_EQ(x.count, 1u);
        // 0.2, 0.4, 0.6 are 51, 102, 153 in 1/255 units: exact.
        EXPECT_EQ(x.albedoSum, glm::u64vec4(51, 102, 153, 255));
        EXPECT_EQ(x.normalSum, glm::u64vec3(511, 511, 1022));  // (0, 0, 1) exactly
        EXPECT_NEAR(x.albedo.r, 0.2, 1e-12);
        EXPECT_EQ(x.normal, glm::dvec3(0.0, 0.0, 1.0));
    }
}

TEST(CpuVoxelizer, RightTriangleCoversTheCountedCentresAtThePlanesDepth) {
    // Legs of 6.05 along x and y from (1.1, 1.1): centre (i + 1/2, j + 1/2) is inside when
    // i, j >= 1 and (i - 0.6) + (j - 0.6) < 6.05, i.e. i + j <= 7: 1 + 2 + ... + 6 = 21.
    // The plane z = 3.3 + 0.25 x + 0.1 y keeps z dominant; each voxel is at its floor.
    const auto z = [](double x, double y) { return 3.3 + 0.25 * x + 0.1 * y; };
    const auto point = [&](double x, double y) {
        return glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z(x, y)));
    };
    const Scene scene =
        triangles({point(1.1, 1.1), point(7.15, 1.1), point(1.1, 7.15)}, colour(glm::vec4(1.0f)));
    const CpuVoxelization v = voxelizeOnCpu(scene, unitGrid(16));
    VoxelSet expected;
    for (int i = 1; i <= 6; ++i)
        for (int j = 1; i + j <= 7; ++j)
            expected.insert({i, j, static_cast<int>(std::floor(z(i + 0.5, j + 0.5)))});
    EXPECT_EQ(expected.size(), 21u);
    EXPECT_EQ(voxelSet(v), expected);
    EXPECT_EQ(v.stats.edgeTies, 0u);
    EXPECT_GT(v.stats.minDepthMargin, 1e-3);
}

TEST(CpuVoxelizer, DominantAxisProjectionFollowsTheAxes) {
    // The same triangle with its coordinates rotated (x, y, z) -> (z, x, y) is x-dominant and
    // must give the rotated voxel set; rotated again, y-dominant.
    const std::vector<glm::vec3> base = {
        {1.13f, 2.21f, 4.37f}, {9.91f, 3.33f, 5.52f}, {4.42f, 8.87f, 3.18f}};
    const CpuVoxelization zv =
        voxelizeOnCpu(triangles(base, colour(glm::vec4(1.0f))), unitGrid(16));
    ASSERT_FALSE(zv.voxels.empty());
    std::vector<glm::vec3> once, twice;
    for (const glm::vec3& p : base) {
        once.push_back({p.z, p.x, p.y});
        twice.push_back({p.y, p.z, p.x});
    }
    const CpuVoxelization xv =
        voxelizeOnCpu(triangles(once, colour(glm::vec4(1.0f))), unitGrid(16));
    const CpuVoxelization yv =
        voxelizeOnCpu(triangles(twice, colour(glm::vec4(1.0f))), unitGrid(16));
    VoxelSet rotatedOnce, rotatedTwice;
    for (const auto& [i, j, k] : voxelSet(zv)) {
        rotatedOnce.insert({k, i, j});
        rotatedTwice.insert({j, k, i});
    }
    EXPECT_EQ(voxelSet(xv), rotatedOnce);
    EXPECT_EQ(voxelSet(yv), rotatedTwice);
}

TEST(CpuVoxelizer, SharedEdgeThroughCentresCountsEachCentreOnce) {
    // A 4 x 4 square split along its diagonal, which passes exactly through 4 pixel centres:
    // each centre goes to exactly one triangle (the tie rule), 16 fragments in all.
    const glm::vec3 a(1.0f, 1.0f, 2.5f), b(5.0f, 1.0f, 2.5f), c(5.0f, 5.0f, 2.5f),
        d(1.0f, 5.0f, 2.5f);
    const Scene scene = triangles({a, b, c, a, c, d}, colour(glm::vec4(1.0f)));
    const CpuVoxelization v = voxelizeOnCpu(scene, unitGrid(8));
    EXPECT_EQ(v.voxels.size(), 16u);
    EXPECT_EQ(v.stats.fragments, 16u);
    EXPECT_EQ(v.stats.edgeTies, 8u);  // 4 centres, seen by both triangles
    for (const CpuVoxel& x : v.voxels)
        EXPECT_EQ(x.count, 1u);
}

TEST(CpuVoxelizer, OverlappingTrianglesAverageExactly) {
    // Two coplanar copies of one triangle, red-ish and blue-ish: every voxel holds both.
    const std::vector<glm::vec3> t = {{1.2f, 1.3f, 3.7f}, {6.6f, 1.4f, 3.7f}, {2.1f, 6.8f, 3.7f}};
    Scene scene = triangles({t[0], t[1], t[2], t[0], t[2], t[1]}, colour({0.8f, 0.2f, 0.4f, 1.0f}));
    scene.materials.push_back(colour({0.2f, 0.6f, 0.0f, 1.0f}));
    Mesh second = scene.meshes[0];
    second.indices = {3, 4, 5};
    second.material = 1;
    scene.meshes[0].indices = {0, 1, 2};
    scene.meshes.push_back(second);
    const CpuVoxelization v = voxelizeOnCpu(scene, unitGrid(8));
    ASSERT_FALSE(v.voxels.empty());
    for (const CpuVoxel& x : v.voxels) {
        ASSERT_EQ(x.count, 2u);
        EXPECT_EQ(x.albedoSum, glm::u64vec4(204 + 51, 51 + 153, 102 + 0, 510));
        EXPECT_NEAR(x.albedo.r, 0.5, 1e-12);
        EXPECT_NEAR(x.albedo.g, 0.4, 1e-12);
        EXPECT_NEAR(x.albedo.b, 0.2, 1e-12);
        // Opposite windings, opposite flat normals: the mean direction cancels.
        EXPECT_EQ(x.normal, glm::dvec3(0.0));
    }
}

TEST(CpuVoxelizer, EmissionUnitIsAPowerOfTwoThatFitsTheMaximum) {
    EXPECT_EQ(voxelEmissionUnit(0.0f), 0.0);
    EXPECT_EQ(voxelEmissionUnit(1e4f), std::ldexp(1.0, 14 - 31));
    EXPECT_EQ(voxelEmissionUnit(2.0f), std::ldexp(1.0, 1 - 31));  // exactly 2^31 units
    EXPECT_EQ(voxelEmissionUnit(0.75f), std::ldexp(1.0, -31));
    EXPECT_THROW(voxelEmissionUnit(std::numeric_limits<float>::infinity()), Error);
    for (float e : {1e-3f, 0.5f, 17.0f, 1e4f, 3e7f}) {
        const double units = e / voxelEmissionUnit(e);
        EXPECT_LE(units, std::ldexp(1.0, 31)) << e;
        EXPECT_GT(units, std::ldexp(1.0, 30)) << e;
    }
}

TEST(CpuVoxelizer, HighEmissionAveragesWithoutOverflow) {
    // An emissive (1e4) and a black triangle over the same voxels: the mean is 5e3.
    const std::vector<glm::vec3> t = {{1.2f, 1.3f, 3.7f}, {6.6f, 1.4f, 3.7f}, {2.1f, 6.8f, 3.7f}};
    Scene scene = triangles({t[0], t[1], t[2], t[0], t[1], t[2]}, colour(glm::vec4(1.0f)));
    Material light = colour(glm::vec4(1.0f));
    light.emissiveFactor = glm::vec3(1.0f);
    light.emissiveStrength = 1e4f;
    scene.materials.push_back(light);
    Mesh second = scene.meshes[0];
    second.indices = {3, 4, 5};
    second.material = 1;
    scene.meshes[0].indices = {0, 1, 2};
    scene.meshes.push_back(second);
    const CpuVoxelization v = voxelizeOnCpu(scene, unitGrid(8));
    ASSERT_FALSE(v.voxels.empty());
    const std::uint64_t units = static_cast<std::uint64_t>(1e4 / v.emissionUnit);
    for (const CpuVoxel& x : v.voxels) {
        ASSERT_EQ(x.count, 2u);
        EXPECT_EQ(x.emissionSum, glm::u64vec3(units));
        EXPECT_EQ(x.emission, glm::dvec3(5e3));
    }
}

TEST(CpuVoxelizer, AlphaModesDecideOpacityAndCoverage) {
    const std::vector<glm::vec3> t = {{1.2f, 1.3f, 3.7f}, {6.6f, 1.4f, 3.7f}, {2.1f, 6.8f, 3.7f}};
    Material mask = colour({1.0f, 1.0f, 1.0f, 0.3f});
    mask.alphaMode = AlphaMode::Mask;
    mask.alphaCutoff = 0.5f;
    const CpuVoxelization masked = voxelizeOnCpu(triangles(t, mask), unitGrid(8));
    EXPECT_TRUE(masked.voxels.empty());
    EXPECT_GT(masked.stats.maskedOut, 0u);

    mask.alphaCutoff = 0.25f;  // kept, and then fully opaque
    const CpuVoxelization kept = voxelizeOnCpu(triangles(t, mask), unitGrid(8));
    ASSERT_FALSE(kept.voxels.empty());
    EXPECT_EQ(kept.voxels[0].albedoSum.a, 255u);

    Material blend = colour({1.0f, 1.0f, 1.0f, 0.4f});
    blend.alphaMode = AlphaMode::Blend;
    const CpuVoxelization blended = voxelizeOnCpu(triangles(t, blend), unitGrid(8));
    ASSERT_FALSE(blended.voxels.empty());
    EXPECT_EQ(blended.voxels[0].albedoSum.a, 102u);  // 0.4 * 255

    const CpuVoxelization opaque =
        voxelizeOnCpu(triangles(t, colour({1.0f, 1.0f, 1.0f, 0.4f})), unitGrid(8));
    EXPECT_EQ(opaque.voxels[0].albedoSum.a, 255u);
}

TEST(CpuVoxelizer, DropsDegenerateTrianglesAndDepthsOutsideTheGrid) {
    const std::vector<glm::vec3> line = {
        {1.2f, 1.3f, 3.7f}, {2.2f, 2.3f, 3.7f}, {3.2f, 3.3f, 3.7f}};
    const CpuVoxelization degenerate =
        voxelizeOnCpu(triangles(line, colour(glm::vec4(1.0f))), unitGrid(8));
    EXPECT_TRUE(degenerate.voxels.empty());
    EXPECT_EQ(degenerate.stats.degenerate, 1u);

    // In the grid's x and y range, but below it in depth.
    const std::vector<glm::vec3> below = {
        {1.2f, 1.3f, -0.7f}, {6.6f, 1.4f, -0.7f}, {2.1f, 6.8f, -0.7f}};
    const CpuVoxelization outside =
        voxelizeOnCpu(triangles(below, colour(glm::vec4(1.0f))), unitGrid(8));
    EXPECT_TRUE(outside.voxels.empty());
    EXPECT_GT(outside.stats.outsideGrid, 0u);
}

TEST(CpuVoxelizer, SnappingMovesCoverageLikeTheRasterizer) {
    // An edge at x = 2.5 + 1/1024 misses the centres at x = 2.5 exactly, but snapped to
    // 1/256 of a pixel it lies on them, where the tie rule decides: the left edge keeps them.
    const float x0 = 2.5f + 1.0f / 1024.0f;
    const std::vector<glm::vec3> t = {{x0, 1.3f, 3.7f}, {6.6f, 1.3f, 3.7f}, {x0, 6.8f, 3.7f}};
    const Scene scene = triangles(t, colour(glm::vec4(1.0f)));
    const CpuVoxelization exact = voxelizeOnCpu(scene, unitGrid(8), {.subpixelBits = -1});
    const CpuVoxelization snapped = voxelizeOnCpu(scene, unitGrid(8), {.subpixelBits = 8});
    EXPECT_EQ(exact.find({2, 2, 3}), nullptr);
    ASSERT_NE(snapped.find({2, 2, 3}), nullptr);
    EXPECT_GT(snapped.stats.edgeTies, 0u);
    EXPECT_GT(snapped.voxels.size(), exact.voxels.size());
}

TEST(CpuVoxelizer, SamplesTexturesBilinearlyInLinearSpace) {
    Texture t;
    t.width = 2;
    t.height = 2;
    t.rgba8 = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 0};
    // Texel centres give the texels (row 0 at v = 0.25).
    const auto expectNear = [](const glm::dvec4& a, const glm::dvec4& b) {
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(a[c], b[c], 1e-6) << "channel " << c;
    };
    expectNear(sampleBaseColorTexture(t, {0.25, 0.25}), {1.0, 0.0, 0.0, 1.0});
    expectNear(sampleBaseColorTexture(t, {0.75, 0.75}), {1.0, 1.0, 1.0, 0.0});
    expectNear(sampleBaseColorTexture(t, {0.25, 0.75}), {0.0, 0.0, 1.0, 1.0});
    // Between two texels: the mean of the decoded values, and GL_REPEAT wraps.
    EXPECT_NEAR(sampleBaseColorTexture(t, {0.5, 0.25}).r, 0.5, 1e-6);
    EXPECT_NEAR(sampleBaseColorTexture(t, {1.0, 0.25}).r, 0.5, 1e-6);
    EXPECT_NEAR(sampleBaseColorTexture(t, {1.25, 0.25}).r, 1.0, 1e-6);
}

}  // namespace
}  // namespace svogi
