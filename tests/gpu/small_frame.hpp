#pragma once
// Test helpers: the small frame the GPU tests render whole (a 16^3 volume, 32x32 pixels, shadow
// maps of 128^2, 3 diffuse cones), quick on llvmpipe and still enough to tell images apart; and
// the sized frame of the light and cone-model tests.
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

/// The frame the light and cone-model tests render: `resolution`^3 voxels, `pixels` x `pixels`,
/// shadow maps of 256^2, mode `mode`.
inline RenderOptions frameOptions(VolumeKind volume, int resolution, int pixels,
                                  ConeTraceMode mode) {
    RenderOptions o;
    o.volume = volume;
    o.resolution = resolution;
    o.width = o.height = pixels;
    o.shadow.resolution = 256;
    o.cone.mode = mode;
    return o;
}

}  // namespace svogi::test
