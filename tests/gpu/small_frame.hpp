#pragma once
// Test helper: the small frame the GPU tests render whole (a 16^3 volume, 32x32 pixels, shadow
// maps of 128^2, 3 diffuse cones), quick on llvmpipe and still enough to tell images apart.
#include "gpu/frame/render_pipeline.hpp"

namespace svogi::test {

inline RenderOptions smallFrameOptions(VolumeKind volume) {
    RenderOptions o;
    o.volume = volume;
    o.resolution = 16;
    o.width = o.height = 32;
    o.shadow.resolution = 128;
    o.cone.diffuseCones = 3;
    return o;
}

}  // namespace svogi::test
