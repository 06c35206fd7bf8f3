// A dense voxel with more fragments than its 32-bit sums hold (kVoxelMaxFragments: the normal
// sums add up to 1022 per fragment) is refused with a clear error, never resolved from a wrapped
// sum; at the limit it is resolved. One triangle over one voxel's centre, drawn
// kVoxelMaxFragments + 1 times (indices: 50 MB), gives the voxel that many fragments. Each copy
// has its own three vertex indices (kCornerCopies copies of each corner at the same position),
// since the GPU scene draws an exact repeat of a triangle only once (indicesWithoutRepeats). The
// octree's leaves are tested the same way from a synthetic fragment list (octree_leaves_test).
#include "core/error.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/scene/scene_lighting.hpp"
#include "gl_test_environment.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace svogi;

namespace {

Scene repeatedTriangle(std::uint32_t copies) {
    Scene scene;
    scene.name = "repeated_triangle";
    Material white;
    white.name = "white";
    scene.materials.push_back(white);
    Mesh mesh;
    mesh.name = "triangle";
    // A triangle at z = 0.5 over the centre (0.25, 0.25) of one voxel of the 4^3 grid that the
    // second triangle's bounds give (0.5 m voxels, one of padding on each side).
    // Vertices 0..2: the bounds triangle; then corner k of the small triangle kCornerCopies
    // times each, at 3 + k * kCornerCopies.
    constexpr std::uint32_t kCornerCopies = 162;  // 162^3 = 4,251,528 distinct index triples
    static_assert(std::uint64_t(kCornerCopies) * kCornerCopies * kCornerCopies >
                  kVoxelMaxFragments + 1);
    mesh.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 1.0f}};
    for (const glm::vec3 corner : {glm::vec3(0.01f, 0.01f, 0.5f), glm::vec3(0.49f, 0.1f, 0.5f),
                                   glm::vec3(0.1f, 0.49f, 0.5f)})
        mesh.positions.insert(mesh.positions.end(), kCornerCopies, corner);
    mesh.indices.reserve(std::size_t(copies) * 3 + 3);
    // Ascending index ranges per corner: every triple is its own rotation's canonical form, so
    // no two copies are an exact repeat.
    for (std::uint32_t i = 0; i < copies; ++i)
        mesh.indices.insert(
            mesh.indices.end(),
            {3u + i % kCornerCopies, 3u + kCornerCopies + (i / kCornerCopies) % kCornerCopies,
             3u + 2 * kCornerCopies + i / (kCornerCopies * kCornerCopies)});
    mesh.indices.insert(mesh.indices.end(), {0u, 1u, 2u});
    computeVertexNormals(mesh);
    scene.meshes.push_back(std::move(mesh));
    scene.lights.push_back(makeDefaultSun());
    return scene;
}

// The dense voxelizer alone (no G-buffer or shadow maps of 4.2 million triangles).
void voxelize(const Scene& scene) {
    const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), 4);
    const GpuScene gpuScene(scene);
    DenseVolume volume = DenseVolume::allocate(grid, false, std::size_t(1) << 30);
    VoxelizeStage stage;
    stage.run(gpuScene, volume);
}

TEST(FragmentOverflow, ADenseVoxelPastItsSumsIsRefused) {
    EXPECT_NO_THROW(voxelize(repeatedTriangle(kVoxelMaxFragments - 1)));  // + the bounds one
    try {
        voxelize(repeatedTriangle(kVoxelMaxFragments + 1));
        FAIL() << "a voxel past its sums was resolved";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("beyond their 32-bit sums"), std::string::npos)
            << e.what();
    }
}

}  // namespace
