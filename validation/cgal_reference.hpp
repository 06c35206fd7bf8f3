#pragma once
// Exact CPU references for the voxelizer, computed with CGAL on the grid map the GPU uses
// (core/grid/voxel_grid_map.hpp). The scene's triangles are read as a polygon soup, without any
// repair, so that the reference sees exactly the triangles the GPU is given.
//
//  - Conservative set C: every voxel of the grid whose *closed* box
//    [origin + h*(i,j,k), origin + h*(i+1,j+1,k+1)] meets a triangle (CGAL::do_intersect of
//    Triangle_3 and Bbox_3 with the Epick kernel, whose filtered predicates are exact on the
//    double coordinates). Candidates come from each triangle's bounding box. Degenerate
//    (collinear) triangles are tested as their edges, so no point of the soup is lost.
//  - Solid set: every voxel of the grid whose centre is strictly inside a closed mesh
//    (CGAL::Side_of_triangle_mesh, ON_BOUNDED_SIDE), unioned over the scene's meshes. The
//    changes to the soup, none of which moves a triangle's points: vertices at bit-equal
//    positions are welded first (position_weld.hpp: exporters split a cube's 8 corners into
//    24 vertices, which read by index has no shared edge), so closedness is decided on the
//    positions; a closed, manifold mesh with inconsistent face orientation is re-oriented
//    (the inside is the same); and a triangle that repeats an index once welded (zero area,
//    no inside of its own, and a polygon CGAL's orientation cannot walk around:
//    orient_polygon_soup loops on it, growing its lists until memory runs out) is left out, as
//    the GPU's parity fill, which rasterizes no fragment for a zero-area triangle, leaves it
//    out. When the welded soup is not a closed manifold mesh but the soup as indexed is (two
//    closed shells that touch at a corner: welded, that corner is non-manifold), the soup as
//    indexed is used, as it was before the weld.
//
// Both take the CPU work limits (core/reference/cpu_work_limits.hpp): the dense N^3 mask, the voxel
// list, the position weld and CGAL's soup, mesh and tree are checked against the memory budget
// before they are built, and the loops stop at the time limit.
//
// Voxel lists are ordered by VoxelGridMap::linearIndex (k, then j, then i) and hold no
// duplicates, so two lists can be compared with std::includes and voxelIndexLess.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace svogi {

/// Order of the reference voxel lists: z, then y, then x (VoxelGridMap::linearIndex order).
bool voxelIndexLess(const glm::ivec3& a, const glm::ivec3& b);

/// Whether the triangle (a, b, c) meets the closed box [lo, hi], exactly (CGAL Epick). A
/// degenerate triangle is the union of its edges (a point when all three coincide).
bool triangleMeetsClosedBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                            const glm::dvec3& lo, const glm::dvec3& hi);

/// The exact conservative set C (see the file comment), sorted. `seconds`, when given,
/// receives the wall time of the computation; `progress`, when given, is called now and then
/// with the fraction of triangles done.
std::vector<glm::ivec3> cgalConservativeVoxels(
    const Scene& scene, const VoxelGridMap& map, double* seconds = nullptr,
    const std::function<void(double)>& progress = {},
    const CpuWorkLimits& limits = CpuWorkLimits::defaults());

/// What the solid set did to the scene's soups, for the report.
struct SolidSetNotes {
    /// A mesh whose welded soup was used and had fewer positions than vertices.
    struct Weld {
        std::string mesh;
        std::size_t vertices = 0;   ///< the mesh's vertices
        std::size_t positions = 0;  ///< its distinct positions, the vertices of the soup
    };
    std::vector<std::string> reorientedMeshes;
    std::vector<Weld> weldedMeshes;
};

/// The solid set (see the file comment), sorted. Each mesh's vertices are welded by position
/// first (listed in `notes->weldedMeshes` when given and something was welded); a closed mesh
/// whose faces are oriented inconsistently is oriented (CGAL's orient_polygon_soup, then
/// orient_to_bound_a_volume) and listed in `notes->reorientedMeshes`. Throws svogi::Error
/// naming the mesh when one of the scene's meshes is not closed once welded, or not manifold
/// once oriented ("open mesh: no solid reference"). `seconds`, when given, receives the wall
/// time; `progress` as above (fraction of slices).
std::vector<glm::ivec3> cgalSolidVoxels(const Scene& scene, const VoxelGridMap& map,
                                        double* seconds = nullptr,
                                        const std::function<void(double)>& progress = {},
                                        SolidSetNotes* notes = nullptr,
                                        const CpuWorkLimits& limits = CpuWorkLimits::defaults());

}  // namespace svogi
