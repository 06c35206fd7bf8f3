#include "gpu/octree/octree_sampling.hpp"

#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <algorithm>

namespace svogi {

bool bindForSampling(const OctreeVolume& volume, VolumeSamplingParams& params) {
    const OctreeFilterStage& bricks = volume.bricks();
    const bool built = volume.levelCount() > 0 && bricks.bricksPerAxis() > 0;
    params.octreeLevelCount = volume.levelCount();
    params.brickPoolBricks = bricks.bricksPerAxis();
    const bool anisotropic = built && bricks.directionalBricksPerAxis() > 0;
    params.anisotropic = anisotropic ? 1 : 0;
    params.directionalStride = bricks.directionalStride();
    params.directionalBricks = std::max(bricks.directionalBricksPerAxis(), 1u);
    params.compactBricks = bricks.brickFormat() == BrickFormat::Compact ? 1 : 0;
    if (!built)
        return false;
    volume.octree().nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    volume.cells().nodeBricks().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_BRICK_BINDING);
    bricks.brickPool().bindSamplers(SVOGI_VOLUME_RADIANCE_UNIT, SVOGI_OCTREE_BRICK_OPACITY_UNIT);
    if (anisotropic)
        bricks.directionalPool().bindSamplers(SVOGI_VOLUME_DIRECTIONAL_UNIT,
                                              SVOGI_OCTREE_DIRECTIONAL_OPACITY_UNIT);
    return true;
}

}  // namespace svogi
