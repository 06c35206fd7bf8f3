// validation/surface_attribute_reference.hpp: on a flat quad with known vertex normals the
// closest point is the orthogonal projection, so normal, albedo and distance follow by hand;
// on an icosphere whose vertex normals are its positions the normals must be radial; a scene
// of zero-area triangles has no surface.
#include "validation/surface_attribute_reference.hpp"

#include "validation/cgal_reference.hpp"

#include "core/error.hpp"
#include "core/io/image.hpp"
#include "core/io/scene_loader.hpp"
#include "tests/test_meshes.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>

namespace svogi {
namespace {

constexpr float kPlaneZ = 0.3f;

// The square [-1, 1]^2 at z = kPlaneZ as triangles (0, 1, 2) and (0, 2, 3), counter-clockwise
// seen from +z, with a different normal at each corner.
Scene makeQuad(bool withNormals) {
    Scene scene;
    scene.name = "quad";
    Mesh mesh;
    mesh.name = "quad";
    mesh.positions = {{-1, -1, kPlaneZ}, {1, -1, kPlaneZ}, {1, 1, kPlaneZ}, {-1, 1, kPlaneZ}};
    if (withNormals)
        mesh.normals = {glm::normalize(glm::vec3(-0.3f, -0.2f, 1.0f)),
                        glm::normalize(glm::vec3(0.4f, -0.1f, 1.0f)),
                        glm::normalize(glm::vec3(0.2f, 0.5f, 1.0f)),
                        glm::normalize(glm::vec3(-0.1f, 0.3f, 1.0f))};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(mesh);
    Material material;
    material.baseColorFactor = glm::vec4(0.2f, 0.5f, 0.7f, 1.0f);
    scene.materials.push_back(material);
    return scene;
}

std::vector<std::uint64_t> allVoxels(const VoxelGridMap& grid) {
    std::vector<std::uint64_t> voxels(grid.voxelCount());
    std::iota(voxels.begin(), voxels.end(), std::uint64_t{0});
    return voxels;
}

double angleDegrees(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::degrees(
        std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

TEST(SurfaceAttributeReference, FlatQuadGivesTheProjectedAttributes) {
    const Scene scene = makeQuad(true);
    const Mesh& mesh = scene.meshes[0];
    // Voxel centres at x, y = -15/16 .. 15/16: every projection lies inside the square.
    const VoxelGridMap grid(glm::dvec3(-1.0), 0.125, 16);
    const std::vector<std::uint64_t> voxels = allVoxels(grid);
    std::vector<double> reported;
    const std::vector<SurfaceAttributes> result =
        closestSurfaceAttributes(scene, grid, voxels, [&](double f) { reported.push_back(f); });
    ASSERT_EQ(result.size(), voxels.size());
    ASSERT_FALSE(reported.empty());
    EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
    EXPECT_EQ(reported.back(), 1.0);

    for (std::size_t q = 0; q < voxels.size(); ++q) {
        const glm::dvec3 c = grid.voxelCenter(grid.voxelFromLinearIndex(voxels[q]));
        // The square's own coordinates s, t in [0, 1]; below the diagonal (s >= t) the point
        // is v0 + s (v1 - v0) + t (v2 - v1), above it v0 + t (v3 - v0) + s (v2 - v3).
        const double s = (c.x + 1.0) / 2.0, t = (c.y + 1.0) / 2.0;
        glm::dvec3 expected;
        if (s >= t)
            expected = (1.0 - s) * glm::dvec3(mesh.normals[0]) +
                       (s - t) * glm::dvec3(mesh.normals[1]) + t * glm::dvec3(mesh.normals[2]);
        else
            expected = (1.0 - t) * glm::dvec3(mesh.normals[0]) + s * glm::dvec3(mesh.normals[2]) +
                       (t - s) * glm::dvec3(mesh.normals[3]);
        expected = glm::normalize(expected);
        const SurfaceAttributes& a = result[q];
        ASSERT_NEAR(a.normal.x, expected.x, 1e-5) << "voxel " << voxels[q];
        ASSERT_NEAR(a.normal.y, expected.y, 1e-5) << "voxel " << voxels[q];
        ASSERT_NEAR(a.normal.z, expected.z, 1e-5) << "voxel " << voxels[q];
        ASSERT_NEAR(a.distanceVoxels, std::abs(c.z - kPlaneZ) / 0.125, 1e-5);
        ASSERT_EQ(a.albedo, glm::vec3(0.2f, 0.5f, 0.7f));
        ASSERT_EQ(a.mesh, 0u);
        if (std::abs(s - t) > 1e-9) {
            ASSERT_EQ(a.triangle, s > t ? 0u : 1u) << "voxel " << voxels[q];
        }
    }
}

TEST(SurfaceAttributeReference, FaceNormalAndTextureWithoutVertexAttributes) {
    Scene scene = makeQuad(false);
    // A constant texture: bilinear sampling anywhere gives its decoded texel.
    Texture texture;
    texture.width = 2;
    texture.height = 2;
    // (Assigned, not inserted: GCC 12 at -O3 warns falsely about insert into an empty vector.)
    texture.rgba8.assign(16, 255);
    for (std::size_t t = 0; t < 4; ++t) {
        texture.rgba8[4 * t + 0] = 128;
        texture.rgba8[4 * t + 1] = 64;
    }
    scene.textures.push_back(texture);
    scene.materials[0].baseColorTexture.texture = 0;
    const glm::vec3 expectedAlbedo =
        glm::vec3(0.2f, 0.5f, 0.7f) *
        glm::vec3(srgbToLinear(128.0f / 255.0f), srgbToLinear(64.0f / 255.0f), 1.0f);
    // Reversed winding turns the face normal round.
    Scene reversed = scene;
    reversed.meshes[0].indices = {0, 2, 1, 0, 3, 2};

    const VoxelGridMap grid(glm::dvec3(-1.0), 0.25, 8);
    const std::vector<std::uint64_t> voxels{0, 100, 511, 200};
    for (const auto& [s, z] : {std::pair{&scene, 1.0f}, std::pair{&reversed, -1.0f}}) {
        const std::vector<SurfaceAttributes> result = closestSurfaceAttributes(*s, grid, voxels);
        ASSERT_EQ(result.size(), voxels.size());
        for (const SurfaceAttributes& a : result) {
            EXPECT_EQ(a.normal, glm::vec3(0.0f, 0.0f, z));
            EXPECT_NEAR(a.albedo.r, expectedAlbedo.r, 1e-6);
            EXPECT_NEAR(a.albedo.g, expectedAlbedo.g, 1e-6);
            EXPECT_NEAR(a.albedo.b, expectedAlbedo.b, 1e-6);
        }
    }
}

// An icosahedron subdivided `levels` times onto the unit sphere, vertex normals = positions.
Scene makeIcosphere(int levels) {
    const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
    Mesh mesh;
    mesh.name = "icosphere";
    mesh.positions = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                      {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (glm::vec3& p : mesh.positions)
        p = glm::normalize(p);
    mesh.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                    4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                    6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto found = midpoints.find(key);
            if (found != midpoints.end())
                return found->second;
            mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            const auto index = static_cast<std::uint32_t>(mesh.positions.size() - 1);
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<std::uint32_t> finer;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1],
                                c = mesh.indices[t + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        mesh.indices = finer;
    }
    mesh.normals = mesh.positions;
    Scene scene;
    scene.name = "icosphere";
    scene.meshes.push_back(mesh);
    scene.materials.emplace_back();
    return scene;
}

TEST(SurfaceAttributeReference, IcosphereNormalsAreRadial) {
    const Scene scene = makeIcosphere(3);
    ASSERT_EQ(scene.triangleCount(), 1280u);
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 32);
    const double h = grid.voxelSize();
    std::vector<std::uint64_t> surface;
    for (std::uint64_t v = 0; v < grid.voxelCount(); ++v) {
        const double r = glm::length(grid.voxelCenter(grid.voxelFromLinearIndex(v)));
        if (std::abs(r - 1.0) < h)
            surface.push_back(v);
    }
    ASSERT_GT(surface.size(), 1000u);
    const std::vector<SurfaceAttributes> result = closestSurfaceAttributes(scene, grid, surface);
    double worstAngle = 0.0, worstDistance = 0.0;
    for (std::size_t q = 0; q < surface.size(); ++q) {
        const glm::dvec3 c = grid.voxelCenter(grid.voxelFromLinearIndex(surface[q]));
        const SurfaceAttributes& a = result[q];
        EXPECT_NEAR(glm::length(glm::dvec3(a.normal)), 1.0, 1e-6);
        worstAngle = std::max(worstAngle, angleDegrees(glm::dvec3(a.normal), c));
        worstDistance = std::max(worstDistance, a.distanceVoxels);
        // The facets lie inside the sphere by at most their sagitta, ~0.005 here.
        EXPECT_NEAR(a.distanceVoxels, std::abs(glm::length(c) - 1.0) / h, 0.01 / h);
        EXPECT_EQ(a.albedo, glm::vec3(1.0f));
    }
    EXPECT_LT(worstAngle, 2.0);
    EXPECT_LT(worstDistance, 1.1);
    std::printf(
        "icosphere, N = 32, %zu voxels: worst normal angle %.3f degrees, worst distance "
        "%.3f voxels\n",
        surface.size(), worstAngle, worstDistance);
}

// Every voxel of the conservative reference touches a triangle, so its centre is within half
// a voxel diagonal of the surface.
TEST(SurfaceAttributeReference, ConservativeVoxelsOfTheBunnyTouchTheSurface) {
    const std::filesystem::path path = test::testMeshPath("bunny00");
    SVOGI_SKIP_IF_MISSING_DATA(path);
    const Scene scene = loadScene(path);
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 128);
    std::vector<std::uint64_t> voxels;
    for (const glm::ivec3& v : cgalConservativeVoxels(scene, grid))
        voxels.push_back(grid.linearIndex(v));
    int calls = 0;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<SurfaceAttributes> result =
        closestSurfaceAttributes(scene, grid, voxels, [&](double) { ++calls; });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(result.size(), voxels.size());
    EXPECT_GE(calls, 100);
    EXPECT_LE(calls, 102);
    double worst = 0.0;
    for (const SurfaceAttributes& a : result) {
        worst = std::max(worst, a.distanceVoxels);
        ASSERT_NEAR(glm::length(glm::dvec3(a.normal)), 1.0, 1e-5);
        ASSERT_LT(a.triangle, scene.meshes[a.mesh].triangleCount());
    }
    EXPECT_LE(worst, std::sqrt(3.0) / 2.0 + 1e-6);
    std::printf("bunny00, N = 128, %zu voxels, %zu triangles: %.3f s, worst distance %.4f voxels\n",
                voxels.size(), scene.triangleCount(), seconds, worst);
}

TEST(SurfaceAttributeReference, NoAreaNoSurface) {
    Scene scene;
    scene.name = "degenerate";
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 1, 0}};
    mesh.indices = {0, 1, 2, 3, 3, 1, 0, 0, 0};
    scene.meshes.push_back(mesh);
    scene.materials.emplace_back();
    const VoxelGridMap grid(glm::dvec3(-1.0), 0.5, 8);
    try {
        closestSurfaceAttributes(scene, grid, std::vector<std::uint64_t>{0});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("non-zero area"), std::string::npos) << e.what();
    }
    // With one real triangle the rest are skipped, and a voxel outside the grid is an error.
    scene.meshes[0].indices.insert(scene.meshes[0].indices.end(), {0, 3, 1});
    const std::vector<SurfaceAttributes> result =
        closestSurfaceAttributes(scene, grid, std::vector<std::uint64_t>{0, 511});
    EXPECT_EQ(result[0].triangle, 3u);
    EXPECT_EQ(result[1].triangle, 3u);
    EXPECT_THROW(closestSurfaceAttributes(scene, grid, std::vector<std::uint64_t>{512}), Error);
}

}  // namespace
}  // namespace svogi
