#include "gpu/octree/octree_sampling.hpp"

#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

#include <algorithm>

namespace svogi {

bool bindForSampling(ShaderProgram& p, const OctreeVolume& volume) {
    const OctreeFilterStage& bricks = volume.bricks();
    const bool built = volume.levelCount() > 0 && bricks.bricksPerAxis() > 0;
    p.setUniform("uOctreeLevelCount", volume.levelCount());
    p.setUniform("uBrickPoolBricks", bricks.bricksPerAxis());
    const bool anisotropic = built && bricks.directionalBricksPerAxis() > 0;
    p.setUniform("uOctreeAnisotropic", anisotropic ? 1 : 0);
    p.setUniform("uOctreeDirectionalStride", bricks.directionalStride());
    p.setUniform("uDirectionalBricks", std::max(bricks.directionalBricksPerAxis(), 1u));
    if (!built)
        return false;
    volume.octree().nodePool().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_POOL_BINDING);
    volume.cells().nodeBricks().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_BRICK_BINDING);
    bricks.brickPool().bindUnit(SVOGI_VOLUME_RADIANCE_UNIT);
    if (anisotropic)
        bricks.directionalPool().bindUnit(SVOGI_VOLUME_DIRECTIONAL_UNIT);
    return true;
}

}  // namespace svogi
