#pragma once
// What a scene's triangle soup repeats and where it degenerates, for the references of
// `svogi validate` (tools/validation/voxelizer_validation.hpp): a reference that is a union over
// triangles of a per-triangle set (CGAL's conservative set C, the 6-separating set, their tie
// bands, OpenVDB's bracket) gets the same set from a soup in which every triangle that repeats
// an earlier one is left out, so a file that writes one triangle 1,000 times costs one
// triangle's work there. "Repeats" is exact: the same three positions, bit for bit, in the same
// order (a rotated or mirrored copy is kept, since the float tests that follow are computed per
// vertex order). The solid set is NOT such a union (two copies of a face cancel in a parity
// fill, and make the mesh non-manifold), so it keeps the original soup.
// Three counts of repeats, one per consumer: this one (what a set reference can drop without
// changing its set), GeometryAudit's duplicates (core/scene/geometry_audit.hpp: the same positions
// in any order in any mesh, what `svogi scene` and the reports tell the user) and the GPU scene's
// exact repeats (indicesWithoutRepeats there: the same indices in the same cyclic order in one
// mesh, what it can leave undrawn without changing a pixel). Likewise the census's degenerate
// classes are exact (zero area in double, as the CGAL references see it) where the audit's
// allow one float32 step (what the GPU's float positions can hold).

#include "core/scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace svogi {

/// Counts over a scene's triangles. The degenerate classes are disjoint: repeatedIndex (two of
/// the three indices equal), then, among the others, coincident (three distinct indices at one
/// point) and collinear (zero area in double arithmetic, not one point).
struct TriangleCensus {
    std::uint64_t triangles = 0;
    std::uint64_t repeatedIndex = 0;
    std::uint64_t coincident = 0;
    std::uint64_t collinear = 0;
    std::uint64_t duplicates = 0;  ///< triangles whose positions repeat an earlier triangle's

    std::uint64_t degenerate() const { return repeatedIndex + coincident + collinear; }
    nlohmann::json toJson() const;
};

/// The census of `scene` (Scene::validate must hold).
TriangleCensus triangleCensus(const Scene& scene);

/// `scene`'s meshes (positions and indices only, one default material) without the triangles
/// that repeat an earlier one (see the file comment); the first of each kept, order kept.
struct UniqueTriangles {
    Scene scene;
    TriangleCensus census;  ///< of the original scene
};
UniqueTriangles withoutRepeatedTriangles(const Scene& scene);

}  // namespace svogi
