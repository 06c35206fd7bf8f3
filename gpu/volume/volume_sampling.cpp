#include "gpu/volume/volume_sampling.hpp"

#include "core/error.hpp"
#include "core/setting_names.hpp"

#include <glm/gtc/constants.hpp>

namespace svogi {

namespace {

float radians(float degrees) {
    return degrees * glm::pi<float>() / 180.0f;
}

}  // namespace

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

void setGatherConeUniforms(ShaderProgram& p, const ConeTraceOptions& cone, const VoxelGridMap& grid,
                           int levels) {
    const auto h = static_cast<float>(grid.voxelSize());
    const auto extent = static_cast<float>(grid.extent());
    setConeMarchUniforms(p, grid, levels, cone.stepFactor, cone.emptySpaceSkipping, false);
    p.setUniform("uConeCount", cone.diffuseCones);
    p.setUniform("uAperture", radians(cone.diffuseApertureDeg));
    p.setUniform("uTilt", radians(cone.diffuseTiltDeg));
    p.setUniform("uConeOffset", cone.coneOffsetVoxels * h);
    p.setUniform("uMaxDistance", cone.maxDistance * extent);
    p.setUniform("uAoDistance", cone.aoDistance * extent);
}

void checkVoxelBounces(int bounces) {
    SVOGI_CHECK(bounces >= 1 && bounces <= kMaxVoxelBounces,
                "{}: the voxels take 1 to {} bounces of light",
                settingName("bounces", std::to_string(bounces)), kMaxVoxelBounces);
}

}  // namespace svogi
