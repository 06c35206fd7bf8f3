#pragma once
// The dense volume behind the sampling interface of shaders/include/cone_tracing.glsl
// (shaders/include/dense_volume_sampling.glsl): its radiance mips and directional levels.

#include "gpu/platform/shader_program.hpp"
#include "gpu/voxelize/dense_volume.hpp"

namespace svogi {

/// The dense volume's radiance mips on unit 10 and, when it has them, its directional levels
/// on units 15-20 (+x, -x, +y, -y, +z, -z).
void bindForSampling(ShaderProgram& program, const DenseVolume& volume);

}  // namespace svogi
