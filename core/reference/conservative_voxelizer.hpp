#pragma once
// CPU references for the conservative voxelizer (gpu/voxelize/voxelize.hpp,
// VoxelizeMode::Conservative) and for judging the thin one: exact voxel sets, independent of the
// GPU code.
//
// Grid coordinates of the vertices are computed as the GPU computes them (float, see
// core/reference/cpu_voxelizer.hpp, floatGridCoordinates), so both sides start from the same
// triangle; everything after that is double here.
//
// Conservative set C (the exact set): every voxel whose CLOSED box [i, i+1]^3 (grid
// units) meets the closed triangle. The test is the separating-axis theorem for a triangle and
// a box (Akenine-Moeller 2001, "Fast 3D triangle-box overlap testing"): the 3 box axes, the
// triangle normal and the 9 cross products of the triangle's edges with the box axes; an axis
// of zero length separates nothing and is skipped, so zero-area triangles (a point, a segment)
// are handled by the same test. Touching counts: a face lying exactly on a voxel plane marks
// the voxels on BOTH sides, a triangle touching a box at a corner marks it.
//
// Separation: for a box uniformly grown by delta (half-size 1/2 + delta), an axis a separates
// when gap_a > delta * |a|_1 (gap_a: distance between the two projection intervals on a). So
// triangleBoxSeparation() = max over the 13 axes of gap_a / |a|_1, in voxels, is the smallest
// growth at which the box meets the triangle (<= 0: they meet). The tie bracket: voxels with
// 0 < separation <= tieBracket are the ones a float implementation may count either way; the
// GPU counts near-touching as touching within kConservativeTieBracket (1e-4 voxel).
//
// 6-separating thin set: the 6-separating variant of the triangle/box test of Schwarz and
// Seidel 2010 ("Fast Parallel Surface and Solid Voxelization on GPUs", ACM TOG 29(6), SIGGRAPH
// Asia 2010), as public implementations of its pseudo-code compute it (the terms below; the
// paper's own text was not at hand when this was checked). Voxel V = [v, v + 1] with centre c
// is in it when
//  (0) V's closed box meets the triangle's bounding box (the paper loops over those voxels);
//  (a) the triangle's plane meets V's inner diamond (the octahedron |x|+|y|+|z| <= 1/2 around
//      c, whose support along n is (1/2)|n|_inf): |n . (c - v0)| <= (1/2) max(|n_x|, |n_y|,
//      |n_z|), n = (v1 - v0) x (v2 - v0) unnormalised. The paper writes it with the dominant
//      axis (d1, d2 = n . (1/2 - v0) -+ (1/2)|n_dom|, n . p + d1 and n . p + d2 of opposite
//      signs); the conservative test's (1/2)(|n_x| + |n_y| + |n_z|) (the box's support) is
//      replaced by the diamond's (1/2)|n|_inf;
//  (b) in each of the three axis-aligned projections (xy, yz, zx), for each edge e_i from
//      vertex v_i, with n_ei the edge's normal pointing into the projected triangle (the left
//      normal when the dropped normal component is >= 0, else the right one): the projected
//      diamond |u - c_u| + |w - c_w| <= 1/2 reaches the inner side of the edge's line,
//      n_ei . (c - v_i) + (1/2) max(|n_ei,u|, |n_ei,w|) >= 0 (the paper's edge-function offset
//      d_ei = n_ei . (1/2 - v_i) + (1/2) max(|n_ei,u|, |n_ei,w|), evaluated at the voxel's
//      minimum corner; the conservative test has sum max(0, n_ei,k) instead).
// This is not an exact triangle/diamond overlap in the projections: the bounding box in (0) is
// the box's, not the diamond's, and no diamond axis (1, +-1) is tested, so a diamond that
// misses the projected triangle only beyond one of its vertices still passes (e.g. a triangle
// covering only the corner x, y >= 0.95 of the voxel's square). An edge-on projection (dropped
// normal component 0) is a segment, and its edge tests ask that the diamond meet its line.
// Ties (equality) count as inside. Zero-area triangles (n = 0) are not in any thin set.
//
// Tie band: the voxels that some triangle's closed box/triangle test decides within a bracket,
// |separation| <= bracket, in float grid coordinates (as the GPU) or in double ones (as the CGAL
// reference, which is exact in double world coordinates): an exact implementation on either
// input may count them either way, so two conservative sets are fairly compared outside it.
//
// Each set below takes the CPU work limits (core/reference/cpu_work_limits.hpp): its dense
// per-voxel mask and its result list are checked against the memory budget before they are
// allocated, and its loop over the triangles' voxel boxes stops at the time limit.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace svogi {

/// The GPU conservative mode's tolerance, in voxels: it counts a voxel whose box comes within
/// this distance (box growth) of a triangle as touched.
inline constexpr double kConservativeTieBracket = 1e-4;

/// Smallest uniform growth of the box [boxMin, boxMax] (same units as the points) at which it
/// meets triangle (a, b, c), by the 13-axis SAT; <= 0 when the closed box and the closed
/// triangle meet.
double triangleBoxSeparation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                             const glm::dvec3& boxMin, const glm::dvec3& boxMax);
/// Whether the closed box grown by `tolerance` meets the closed triangle.
bool triangleOverlapsBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                         const glm::dvec3& boxMin, const glm::dvec3& boxMax,
                         double tolerance = 0.0);
/// How far the thin mode's rasterizer may place a fragment outside the exact triangle, in
/// voxels: vertices are snapped to 1/2^8 pixel (GL_SUBPIXEL_BITS 8), i.e. up to 2^-9 per
/// projected coordinate, sqrt(2) 2^-9 in the projection plane; the depth then comes from the
/// plane at that point, which for a dominant-axis projection is at most sqrt(3) times farther
/// from the triangle in 3-D: sqrt(6) / 512, about 0.0048 voxel.
inline const double kThinSnapTolerance = std::sqrt(6.0) / 512.0;

/// The 6-separating rule above for one voxel (grid units, voxel `v` spans [v, v + 1]). With a
/// tolerance t > 0, each of its tests is relaxed by distance t (the bounding box grown by t,
/// the plane's and the edges' offsets by t times their axis length): the rule for a triangle
/// grown by about t, used to bound how far a snapping rasterizer may stray; t < 0 tightens each
/// test by |t| likewise (the tie band's inner edge).
bool inSixSeparatingSet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                        const glm::ivec3& v, double tolerance = 0.0);

struct ConservativeVoxelizerOptions {
    /// Voxels with 0 < separation <= tieBracket are listed in `bracket`, not in `voxels`.
    double tieBracket = kConservativeTieBracket;
    /// Grid coordinates as the GPU computes them (float); false: VoxelGridMap::toGrid.
    bool floatGridCoordinates = true;
};

struct ConservativeVoxelization {
    /// C: voxels (linear indices, ascending) whose closed box meets some triangle.
    std::vector<std::uint64_t> voxels;
    /// Voxels not in C within the tie bracket of some triangle (ascending).
    std::vector<std::uint64_t> bracket;
    std::uint64_t triangles = 0;  ///< triangles in the scene
    std::uint64_t zeroArea = 0;   ///< of which with a zero normal
    std::uint64_t boxTests = 0;   ///< triangle-box SAT tests run
};

/// C over the grid (only voxels inside it), triangle by triangle over each triangle's voxel
/// bounding box.
ConservativeVoxelization conservativeVoxelSet(
    const Scene& scene, const VoxelGridMap& grid, const ConservativeVoxelizerOptions& options = {},
    const CpuWorkLimits& limits = CpuWorkLimits::defaults());

/// The tie band above over the grid (linear indices, ascending): every voxel for which some
/// triangle has min(|s_float|, |s_double|) <= bracket, s_float and s_double its
/// triangleBoxSeparation in float grid coordinates (floatGridCoordinates) and in double ones
/// (VoxelGridMap::toGrid). Throws svogi::Error when `bracket` is negative or not finite.
std::vector<std::uint64_t> conservativeTieBand(
    const Scene& scene, const VoxelGridMap& grid, double bracket = kConservativeTieBracket,
    const CpuWorkLimits& limits = CpuWorkLimits::defaults());

/// The 6-separating set's tie band over the grid (linear indices, ascending): every voxel that
/// some triangle puts in its set with inSixSeparatingSet's tolerance +bracket but not with
/// -bracket (every test tightened by that distance), in float grid coordinates: the voxels a
/// float implementation of the test (the compute voxelizer) may count either way. Throws
/// svogi::Error when `bracket` is negative or not finite.
std::vector<std::uint64_t> sixSeparatingTieBand(
    const Scene& scene, const VoxelGridMap& grid, double bracket = kConservativeTieBracket,
    const CpuWorkLimits& limits = CpuWorkLimits::defaults());

/// The 6-separating set over the grid (linear indices, ascending), with inSixSeparatingSet's
/// tolerance (0: the exact rule). Throws svogi::Error for a negative or non-finite tolerance.
std::vector<std::uint64_t> sixSeparatingVoxelSet(
    const Scene& scene, const VoxelGridMap& grid, bool floatGridCoordinates = true,
    double tolerance = 0.0, const CpuWorkLimits& limits = CpuWorkLimits::defaults());

}  // namespace svogi
