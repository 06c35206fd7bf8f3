#pragma once
// Scenes shared by the test binaries.

#include "core/grid/voxel_grid_map.hpp"
#include "core/scene/cornell_box.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace svogi::test {

/// The Cornell box with its ceiling quad's emission in the voxels too (Material::isLightSurface
/// off): the scene that counts the light twice, kept for the tests of the voxel emission path
/// (fixed-point sums, emission textures, leaf emission), which need an emissive surface.
inline Scene cornellBoxWithVoxelEmission(const CornellBoxOptions& options = {}) {
    Scene scene = makeCornellBox(options);
    for (Material& m : scene.materials)
        m.isLightSurface = false;
    return scene;
}

/// A scene of triangles given in grid coordinates of `grid` (three points each, one grey
/// mesh): for the voxelizer tests' hand-made cases.
inline Scene gridTriangleScene(const VoxelGridMap& grid, const std::vector<glm::dvec3>& points) {
    Scene scene;
    scene.name = "triangles";
    Material grey;
    grey.name = "grey";
    grey.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    scene.materials.push_back(grey);
    Mesh mesh;
    mesh.name = "triangles";
    for (std::size_t i = 0; i < points.size(); ++i) {
        mesh.positions.push_back(glm::vec3(grid.toWorld(points[i])));
        mesh.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
        mesh.indices.push_back(static_cast<std::uint32_t>(i));
    }
    scene.meshes.push_back(std::move(mesh));
    return scene;
}

}  // namespace svogi::test
