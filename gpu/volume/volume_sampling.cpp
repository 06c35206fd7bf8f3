#include "gpu/volume/volume_sampling.hpp"

#include "core/error.hpp"
#include "core/setting_names.hpp"

#include <glm/gtc/constants.hpp>

#include <cstddef>
#include <utility>

namespace svogi {

namespace {

float radians(float degrees) {
    return degrees * glm::pi<float>() / 180.0f;
}

// VolumeSamplingParams in std140: the vec3 with a float in its fourth word, then 12 scalars.
static_assert(offsetof(VolumeSamplingParams, extent) == 12);
static_assert(offsetof(VolumeSamplingParams, directionalBricks) == 52);
static_assert(sizeof(VolumeSamplingParams) == 64);
#define SVOGI_VOLUME_MEMBER(m) SVOGI_UNIFORM_MEMBER(VolumeSamplingParams, "uVolume", m)
constexpr UniformBlockMember kVolumeSamplingParamsMembers[] = {
    SVOGI_VOLUME_MEMBER(origin),
    SVOGI_VOLUME_MEMBER(extent),
    SVOGI_VOLUME_MEMBER(voxelSize),
    SVOGI_VOLUME_MEMBER(maxLevel),
    SVOGI_VOLUME_MEMBER(stepFactor),
    SVOGI_VOLUME_MEMBER(emptySpaceSkipping),
    SVOGI_VOLUME_MEMBER(countSamples),
    SVOGI_VOLUME_MEMBER(anisotropic),
    SVOGI_VOLUME_MEMBER(octreeLevelCount),
    SVOGI_VOLUME_MEMBER(brickPoolBricks),
    SVOGI_VOLUME_MEMBER(directionalStride),
    SVOGI_VOLUME_MEMBER(directionalBricks),
    SVOGI_VOLUME_MEMBER(compactBricks),
    SVOGI_VOLUME_MEMBER(pad1),
};
#undef SVOGI_VOLUME_MEMBER

// VoxelBounceParams in std140: 12 scalars of 4 bytes, packed.
static_assert(offsetof(VoxelBounceParams, resolution) == 24);
static_assert(sizeof(VoxelBounceParams) == 48);
#define SVOGI_BOUNCE_MEMBER(m) SVOGI_UNIFORM_MEMBER(VoxelBounceParams, "uBounce", m)
constexpr UniformBlockMember kVoxelBounceParamsMembers[] = {
    SVOGI_BOUNCE_MEMBER(coneCount),     SVOGI_BOUNCE_MEMBER(aperture),
    SVOGI_BOUNCE_MEMBER(tilt),          SVOGI_BOUNCE_MEMBER(coneOffset),
    SVOGI_BOUNCE_MEMBER(maxDistance),   SVOGI_BOUNCE_MEMBER(aoDistance),
    SVOGI_BOUNCE_MEMBER(resolution),    SVOGI_BOUNCE_MEMBER(leafCount),
    SVOGI_BOUNCE_MEMBER(firstLeafNode), SVOGI_BOUNCE_MEMBER(pad0),
    SVOGI_BOUNCE_MEMBER(pad1),          SVOGI_BOUNCE_MEMBER(pad2),
};
#undef SVOGI_BOUNCE_MEMBER

}  // namespace

VolumeSamplingParams coneMarchParams(const VoxelGridMap& grid, int levels, float stepFactor,
                                     bool emptySpaceSkipping, bool countSamples) {
    VolumeSamplingParams params{};
    params.origin = glm::vec3(grid.origin());
    params.extent = static_cast<float>(grid.extent());
    params.voxelSize = static_cast<float>(grid.voxelSize());
    params.maxLevel = static_cast<float>(levels - 1);
    params.stepFactor = stepFactor;
    params.emptySpaceSkipping = emptySpaceSkipping ? 1 : 0;
    params.countSamples = countSamples ? 1 : 0;
    return params;
}

VoxelBounceParams gatherConeParams(const ConeTraceOptions& cone, const VoxelGridMap& grid) {
    const auto h = static_cast<float>(grid.voxelSize());
    const auto extent = static_cast<float>(grid.extent());
    VoxelBounceParams params{};
    params.coneCount = cone.diffuseCones;
    params.aperture = radians(cone.diffuseApertureDeg);
    params.tilt = radians(cone.diffuseTiltDeg);
    params.coneOffset = cone.coneOffsetVoxels * h;
    params.maxDistance = cone.maxDistance * extent;
    params.aoDistance = cone.aoDistance * extent;
    return params;
}

VolumeSamplingBlock::VolumeSamplingBlock(std::string label)
    : UniformBlock(std::move(label), SVOGI_VOLUME_SAMPLING_PARAMS_BINDING, "VolumeSamplingBlock",
                   kVolumeSamplingParamsMembers) {}

VoxelBounceBlock::VoxelBounceBlock(std::string label)
    : UniformBlock(std::move(label), SVOGI_VOXEL_BOUNCE_PARAMS_BINDING, "VoxelBounceBlock",
                   kVoxelBounceParamsMembers) {}

void checkVoxelBounces(int bounces) {
    SVOGI_CHECK(bounces >= 1 && bounces <= kMaxVoxelBounces,
                "{}: the voxels take 1 to {} bounces of light",
                settingName("bounces", std::to_string(bounces)), kMaxVoxelBounces);
}

}  // namespace svogi
