#pragma once
// Dynamic objects (docs/dynamic_objects.md): the meshes marked dynamic (glTF extras
// "svogi_dynamic", or svogi render --dynamic NAME) are re-voxelized each frame they move, into
// their own part of the voxel structures, while the static meshes are voxelized once. They
// move by translation along a path of points (--path) or by the viewer's drag. Plain data, no GL.

#include "core/scene/bounds.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace svogi {

/// Marks the meshes that `names` name dynamic: a name matches a mesh's name, or every
/// primitive "NAME#k" of a glTF mesh NAME. Throws svogi::Error naming a name that matches no
/// mesh (and listing the scene's mesh names), before marking anything.
void markDynamicMeshes(Scene& scene, std::span<const std::string> names);
/// Indices of the dynamic meshes, in Scene::meshes order.
std::vector<std::size_t> dynamicMeshIndices(const Scene& scene);
bool hasDynamicMeshes(const Scene& scene);
/// Triangles of the dynamic meshes.
std::size_t dynamicTriangleCount(const Scene& scene);
/// The box of the dynamic meshes (empty when there are none).
Bounds3f dynamicBounds(const Scene& scene);
/// Moves every position of `mesh` by `delta` (normals stay: a translation turns none).
void translateMesh(Mesh& mesh, const glm::vec3& delta);

/// The dynamic meshes' moves since the last voxelization (what the next frame re-voxelizes:
/// docs/dynamic_objects.md) and each mesh's offset from where it was loaded.
class DynamicMotion {
  public:
    explicit DynamicMotion(std::size_t meshCount) : m_offsets(meshCount, glm::vec3(0.0f)) {}
    /// Moves dynamic mesh `mesh` of `scene` by `delta` metres and records the box it left and
    /// entered; svogi::Error for a mesh that does not exist or is static, or a move that is not
    /// finite.
    void translate(Scene& scene, std::size_t mesh, const glm::vec3& delta);
    /// Records that dynamic mesh `mesh` of `scene` moved by `delta` metres from `left` (its
    /// bounds before the move): for a scene that another owner moved (the viewer's split view
    /// shares one scene between two pipelines). The same errors as translate().
    void record(const Scene& scene, std::size_t mesh, const Bounds3f& left, const glm::vec3& delta);
    /// The offset of mesh `mesh` from where it was loaded.
    glm::vec3 offset(std::size_t mesh) const;
    /// A dynamic mesh moved since the last clear().
    bool moved() const { return m_moved; }
    /// The box the moved meshes left and entered since the last clear().
    const Bounds3f& region() const { return m_region; }
    /// The voxels hold the meshes where they are now.
    void clear() {
        m_moved = false;
        m_region = Bounds3f();
    }

  private:
    std::vector<glm::vec3> m_offsets;
    Bounds3f m_region;
    bool m_moved = false;
};

/// A path of translations at evenly spaced times, linear in between: point 0 at t = 0, the last
/// at t = 1. Offsets are from where the objects were loaded.
class ObjectPath {
  public:
    ObjectPath() = default;
    /// Takes at least one point; svogi::Error for none or for a non-finite coordinate.
    explicit ObjectPath(std::vector<glm::vec3> points);
    /// "X,Y,Z;X,Y,Z;...": metres; `what` names the argument in errors.
    static ObjectPath parse(std::string_view text, std::string_view what);

    /// The translation at t, clamped to [0, 1].
    glm::vec3 at(double t) const;
    /// The translation of frame `frame` of `frames` (frame 0 at t = 0, the last at t = 1).
    glm::vec3 atFrame(int frame, int frames) const;
    /// The box that `bounds` sweeps along the path (each segment's sweep lies in the box of its
    /// two ends).
    Bounds3f sweep(const Bounds3f& bounds) const;
    const std::vector<glm::vec3>& points() const { return m_points; }
    bool isEmpty() const { return m_points.empty(); }

  private:
    std::vector<glm::vec3> m_points;
};

/// The scene's bounds with the box its dynamic meshes sweep along `path` (a voxel grid placed
/// around it keeps them inside wherever they go: RenderOptions::gridBounds).
Bounds3f sceneBoundsAlong(const Scene& scene, const ObjectPath& path);

}  // namespace svogi
