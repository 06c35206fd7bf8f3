#pragma once
// OpenVDB as an independent second opinion on the conservative set C (cgal_reference.hpp):
// an unsigned distance field d from openvdb::tools::meshToUnsignedDistanceField, sampled at
// the svogi voxel centres. A voxel whose centre is within h/2 of a triangle has the
// triangle inside its box (the ball of radius h/2 about the centre lies in the box), and a
// voxel whose box meets a triangle has its centre within sqrt(3)/2 h (half the diagonal), so
//     {d <= h/2}  ⊆  C  ⊆  {d <= sqrt(3)/2 h},
// and the outer band filtered by the exact triangle-box test must be C itself.
//
// Grid map: OpenVDB indexes voxel *centres* (index (i,j,k) is the point xform(i,j,k)), svogi
// indexes boxes. The transform is linear, voxel size h, translated by origin + h/2, so that
// OpenVDB index (i,j,k) is the centre of svogi voxel (i,j,k) and the indices coincide.
// The narrow band is kBandVoxels wide, more than sqrt(3)/2, so every voxel of the outer set is
// an active voxel of the field. Distances are in world units.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace svogi {

/// The two bands of the distance field and the refined outer band; lists sorted as in
/// cgal_reference.hpp (voxelIndexLess), restricted to the grid.
struct VdbBracket {
    std::vector<glm::ivec3> inner;    ///< d <= h/2
    std::vector<glm::ivec3> outer;    ///< d <= sqrt(3)/2 h
    std::vector<glm::ivec3> refined;  ///< outer filtered by the exact triangle-box test
    double fieldSeconds = 0.0;        ///< wall time of meshToUnsignedDistanceField + the bands
    double refineSeconds = 0.0;       ///< wall time of the exact refinement of the outer band
};

/// Half-width of OpenVDB's narrow band, in voxels (must exceed sqrt(3)/2).
inline constexpr float kVdbBandVoxels = 2.0f;

/// The bracket of C from an OpenVDB unsigned distance field (see the file comment). The field's
/// narrow band (estimated from the triangles' sizes, at most the grid and its band) and the
/// dense mask are checked against `limits`' memory budget first; the field's construction is
/// interrupted, and the band loops stopped, at its time limit.
VdbBracket openvdbBracket(const Scene& scene, const VoxelGridMap& map,
                          const CpuWorkLimits& limits = CpuWorkLimits::defaults());

}  // namespace svogi
