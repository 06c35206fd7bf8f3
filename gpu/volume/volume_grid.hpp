#pragma once
// Where a volume's voxel grid lies: around the scene (and the box its dynamic objects sweep), for
// a scene that float positions can hold at the grid's voxel size and the shadow maps' texel size
// (core/scene/position_precision.hpp).

#include "core/grid/voxel_grid_map.hpp"
#include "core/scene/bounds.hpp"
#include "core/scene/scene.hpp"

namespace svogi {

/// The grid of `resolution`^3 voxels around the scene's bounds and `gridBounds` (empty: the
/// bounds alone), checked against float precision at that voxel size and at the size of a
/// shadow-map texel of `shadowResolution`^2 across the scene. A scene it cannot be placed around
/// is its file's problem, so the svogi::Error names the file.
VoxelGridMap gridAround(const Scene& scene, int resolution, const Bounds3f& gridBounds,
                        int shadowResolution);

}  // namespace svogi
