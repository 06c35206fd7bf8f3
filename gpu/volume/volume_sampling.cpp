#include "gpu/frame/volume_sampling.hpp"

#include "shaders/shared/octree_types.h"

#include <algorithm>

namespace svogi {

void setConeMarchUniforms(ShaderProgram& p, const VoxelGridMap& grid, int levels, float stepFactor,
                          bool emptySpaceSkipping, bool countSamples) {
    p.setUniform("uVolumeOrigin", glm::vec3(grid.origin()));
    p.setUniform("uVolumeExtent", static_cast<float>(grid.extent()));
    p.setUniform("uVolumeVoxelSize", static_cast<float>(grid.voxelSize()));
    p.setUniform("uVolumeMaxLevel", static_cast<float>(levels - 1));
    p.setUniform("uStepFactor", stepFactor);
    p.setUniform("uEmptySpaceSkipping", emptySpaceSkipping ? 1 : 0);
    p.setUniform("uCountSamples", countSamples ? 1 : 0);
}

void bindForSampling(ShaderProgram& p, const DenseVolume& volume) {
    volume.radiance.bindUnit(10);
    p.setUniform("uVolumeAnisotropic", volume.anisotropic() ? 1 : 0);
    if (volume.anisotropic())
        for (std::size_t d = 0; d < volume.directional.size(); ++d)
            volume.directional[d].bindUnit(15 + static_cast<GLuint>(d));
}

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
    volume.neighbours().nodeBricks().bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_NODE_BRICK_BINDING);
    bricks.brickPool().bindUnit(10);
    if (anisotropic)
        bricks.directionalPool().bindUnit(15);
    return true;
}

}  // namespace svogi
