#pragma once
// How coarse a mip level a cone can read (shaders/include/cone_tracing.glsl traceCone): its
// samples lie at distances t < maxDistance, with footprint max(h, 2 t tan(aperture / 2)), at
// a level no coarser than log2(footprint / h), and a fractional level blends it with the next
// coarser one. The mip filter need not build the levels above the coarsest one any cone of
// the frame reaches (docs/stage_plan.md): the image is the same bit for bit.

namespace svogi {

/// The coarsest mip level a cone of full aperture `apertureRadians`, stopping before
/// `maxDistance`, reads in a volume of finest voxel `voxelSize` (both in world units):
/// ceil(log2(2 maxDistance tan(aperture / 2) / voxelSize) + 1e-3), at least 0; the margin
/// covers the shader's float arithmetic. An aperture of 180 degrees or more, or a distance
/// that is not finite, reaches every level (a large number is returned).
int coarsestConeLevel(double apertureRadians, double maxDistance, double voxelSize);

/// The coarsest level a soft-shadow cone reads (traceVisibility): it stops where its
/// footprint would touch the light, t (1 + 2 tan(aperture / 2)) <= distance <= maxDistance,
/// so its footprint stays below maxDistance whatever its aperture:
/// ceil(log2(maxDistance / voxelSize) + 1e-3), at least 0.
int coarsestShadowConeLevel(double maxDistance, double voxelSize);

}  // namespace svogi
