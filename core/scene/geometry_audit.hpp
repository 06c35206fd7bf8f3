#pragma once
// What a scene's triangles are worth, counted once after loading (finishScene) and reported by
// `svogi scene` and every report (describeScene). Two kinds of triangle cost without adding
// a surface:
// - degenerate: zero area as float32 positions can express it. A repeated index, two
//   coincident vertices, or a third vertex within one float32 step (at the triangle's largest
//   coordinate) of the line through the other two: its height over its longest edge is at
//   most floatSpacingAt(its largest |coordinate|). The test is relative to where the triangle
//   lies, not to its size, so a thin sliver that floats can hold (1 m long, 0.1 mm high) and a
//   tiny triangle near the origin both count as surfaces. The voxelizers keep the rule their
//   contracts give them (the rasterizer marks their points, gpu/voxelize/voxelize.hpp; CGAL's
//   reference their edges, validation/cgal_reference.hpp): a line or a point, no surface.
// - duplicate: a non-degenerate triangle whose three positions, in any order (rotated or
//   reversed: the same surface either way round, the same voxels), are those of an earlier
//   triangle of the scene (any mesh). It is voxelized twice and changes nothing but the time.
// `svogi validate` counts its own, exact classes for its references (core/scene/triangle_census.hpp
// says why the three notions of a repeat differ).

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svogi {

struct GeometryAudit {
    std::size_t triangles = 0;
    /// Zero-area triangles (all kinds, below).
    std::size_t degenerate = 0;
    /// Of those, the ones with a repeated vertex index.
    std::size_t repeatedIndex = 0;
    /// Non-degenerate triangles that repeat an earlier one's three positions.
    std::size_t duplicate = 0;

    bool allDegenerate() const { return triangles > 0 && degenerate == triangles; }
};

/// Zero area as float32 positions can express it (the header's definition); positions must be
/// finite.
bool isDegenerateTriangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

/// The mesh's indices less its exact repeats: a triangle whose three vertex indices, in the
/// same cyclic order, are those of an earlier triangle of the same mesh (the same corners, the
/// same winding, the same material: drawn twice, it adds nothing to any pixel or voxel but a
/// second, equal vote to the voxels' averages, and the time). A file that writes one face
/// 5,001 times took `svogi render` 15 s at 16^3 on llvmpipe, nearly all of it rasterizing
/// the same triangle into the shadow maps. `repeats` receives how many were left out. The
/// other duplicates of GeometryAudit (other order, other mesh) are drawn: there the winding or
/// the material may differ.
std::vector<std::uint32_t> indicesWithoutRepeats(const Mesh& mesh, std::size_t& repeats);

/// Counts the degenerate and duplicate triangles of a scene that has passed Scene::validate().
/// Memory: 16 bytes per triangle for the duplicate search.
GeometryAudit auditGeometry(const Scene& scene);

/// The end of loading: throws svogi::Error naming the scene's file when every triangle is
/// degenerate (nothing would be drawn), and warns once on stderr, with the counts, when some
/// are degenerate or duplicate.
void checkGeometry(const Scene& scene, const GeometryAudit& audit);

}  // namespace svogi
