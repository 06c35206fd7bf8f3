#pragma once
// The camera's uniform block (shaders/shared/camera_params.h, read through
// shaders/include/camera.glsl): one per stage that sees the scene through the camera.

#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/camera_matrices.hpp"

#include "shaders/shared/camera_params.h"

#include <string>

namespace svogi {

class CameraBlock : public UniformBlock<CameraParams> {
  public:
    explicit CameraBlock(std::string label);

    /// Writes `camera`'s matrices and eye and binds the block.
    void set(const CameraMatrices& camera);
};

}  // namespace svogi
