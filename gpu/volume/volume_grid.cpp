#include "gpu/volume/volume_grid.hpp"

#include "core/error.hpp"
#include "core/scene/position_precision.hpp"

#include <glm/geometric.hpp>

namespace svogi {

VoxelGridMap gridAround(const Scene& scene, int resolution, const Bounds3f& gridBounds,
                        int shadowResolution) {
    try {
        // A dynamic object's sweep widens the grid (RenderOptions::gridBounds).
        Bounds3f bounds = scene.bounds();
        bounds.expand(gridBounds);
        const VoxelGridMap grid = VoxelGridMap::around(bounds, resolution);
        // A shadow-map texel across the scene: the directional map's box is the bounds' sphere.
        const double texel = 1.01 * static_cast<double>(glm::length(scene.bounds().extent())) /
                             static_cast<double>(shadowResolution);
        const bool voxelIsFiner = grid.voxelSize() <= texel;
        checkPositionPrecision(
            scene.bounds(),
            {voxelIsFiner ? grid.voxelSize() : texel,
             voxelIsFiner ? fmt::format("a voxel at {}^3", resolution)
                          : fmt::format("a shadow-map texel at {}^2", shadowResolution)});
        return grid;
    } catch (const Error& e) {
        if (scene.source.empty() || e.input() || !e.failedCheck().empty())
            throw;
        throw Error(FileLoc{scene.source.string()}, e.message());
    }
}

}  // namespace svogi
