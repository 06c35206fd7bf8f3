#include "gpu/scene/camera_block.hpp"

#include <cstddef>
#include <utility>

namespace svogi {

namespace {

// CameraParams in std140: two mat4 of 64 bytes, then the vec4.
static_assert(offsetof(CameraParams, inverseViewProjection) == 64);
static_assert(offsetof(CameraParams, position) == 128);
static_assert(sizeof(CameraParams) == 144);
#define SVOGI_CAMERA_MEMBER(m) SVOGI_UNIFORM_MEMBER(CameraParams, "uCamera", m)
constexpr UniformBlockMember kCameraParamsMembers[] = {
    SVOGI_CAMERA_MEMBER(viewProjection),
    SVOGI_CAMERA_MEMBER(inverseViewProjection),
    SVOGI_CAMERA_MEMBER(position),
};
#undef SVOGI_CAMERA_MEMBER

}  // namespace

CameraBlock::CameraBlock(std::string label)
    : UniformBlock(std::move(label), SVOGI_CAMERA_PARAMS_BINDING, "CameraBlock",
                   kCameraParamsMembers) {}

void CameraBlock::set(const CameraMatrices& camera) {
    CameraParams params{};
    params.viewProjection = camera.viewProjection;
    params.inverseViewProjection = camera.inverseViewProjection;
    params.position = glm::vec4(camera.position, 0.0f);
    UniformBlock::set(params);
}

}  // namespace svogi
