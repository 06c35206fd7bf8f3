#pragma once
// Scenes shared by the test binaries.

#include "core/cornell_box.hpp"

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

}  // namespace svogi::test
