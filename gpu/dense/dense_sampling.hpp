#pragma once
// The dense volume behind the sampling interface of shaders/include/cone_tracing.glsl
// (shaders/include/dense_volume_sampling.glsl): its radiance mips and directional levels.

#include "gpu/voxelize/dense_volume.hpp"

#include "shaders/shared/volume_sampling_params.h"

namespace svogi {

/// The dense volume's radiance mips on unit 10 and, when it has them, its directional levels
/// on units 15-20 (+x, -x, +y, -y, +z, -z); `params.anisotropic` says which.
void bindForSampling(const DenseVolume& volume, VolumeSamplingParams& params);

}  // namespace svogi
