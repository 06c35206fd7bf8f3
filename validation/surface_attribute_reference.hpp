#pragma once
// Reference voxel attributes for judging the voxelizer's colours and normals: for each voxel,
// the surface point closest to the voxel's centre (CGAL AABB tree over the scene's triangles,
// Epick, polygon soup as in cgal_reference.hpp; zero-area triangles are skipped), and the
// scene's attributes there:
//  - normal: the triangle's vertex normals interpolated barycentrically at that point and
//    renormalised (the unit face normal, oriented by the winding, when the interpolation is 0);
//  - albedo: the material's baseColorFactor (rgb) times its base-colour texture at the
//    interpolated uv, sampled as core/reference/cpu_voxelizer.hpp samples it (bilinear, GL_REPEAT,
//    sRGB-decoded texels, level 0); the factor alone without a texture;
//  - distance: from the voxel centre to that point, in voxels.
// The voxelizer averages over the fragments that land in a voxel, which sit near but not at the
// closest point, so the comparison is statistical (mean, 95th percentile, max): it catches
// wrong materials, swapped channels, flipped or garbage normals, not rounding.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace svogi {

struct SurfaceAttributes {
    glm::vec3 albedo{0.0f};  ///< linear rgb
    glm::vec3 normal{0.0f};  ///< unit
    double distanceVoxels = 0.0;
    std::uint32_t mesh = 0;      ///< index into Scene::meshes
    std::uint32_t triangle = 0;  ///< triangle index within that mesh
};

/// The attributes at the closest surface point of each voxel of `voxels` (linear indices of
/// `grid`, any order; the result is in the same order). Throws svogi::Error when the scene
/// fails Scene::validate, has no triangle of non-zero area, or an index is outside the grid.
/// `progress`, when given, is called about every 1% of the voxels with the fraction done
/// (0..1), and with 1 at the end. Alpha (mask, blend) is not looked at: the albedo is the
/// colour where the surface is, whether or not the voxelizer keeps its fragments. Time: an
/// AABB-tree query per voxel, about 4 us each on a 75k-triangle mesh. A triangle that repeats
/// an earlier one of its mesh index for index is left out of the tree (it has the same closest
/// points and attributes; coincident copies would make each query visit all of them). The
/// tree and the result are checked against `limits`' memory budget first; the queries stop at
/// its time limit.
std::vector<SurfaceAttributes> closestSurfaceAttributes(
    const Scene& scene, const VoxelGridMap& grid, std::span<const std::uint64_t> voxels,
    const std::function<void(double)>& progress = {},
    const CpuWorkLimits& limits = CpuWorkLimits::defaults());

}  // namespace svogi
