#pragma once
// CPU reference of the dense radiance volume's mip filter (gpu/dense/mip_filter.hpp) and the
// half-float rounding that the GPU applies when it stores RGBA16F, so that tests can compare GPU
// levels with exact CPU values. No GL.
//
// The isotropic rule: a parent is what a ray along one of the 6 axis directions sees crossing
// it, averaged over the 6 directions. Each of the 12 columns of 2 children (4 per axis) is
// composited both ways in PREMULTIPLIED RGBA (rgb = outgoing radiance * opacity, a = opacity;
// "over": f + (1 - f.a) b), and the 24 composites are averaged. Why not the mean of the 8
// children: the mean dilutes a one-voxel wall to opacity 2^-l at level l, so wide cones see
// every wall at about (voxel size / cone diameter) of its opacity, and the indirect light fell
// by half with each doubling of the resolution. Under this rule a one-voxel wall keeps the
// opacity 1 along its normal and its coverage across, so its isotropic opacity follows
// a(l + 1) = a(l) - a(l)^2 / 3 (1, 2/3, 0.52, 0.43, 0.37, 0.32, 0.29 at levels 0 to 6) instead
// of 2^-l, and a uniform medium of opacity a per voxel gets 1 - (1 - a)^2 per parent, the
// opacity of the parent's longer path. The colour (rgb / a) of a region of one colour is kept,
// so empty children, whose colour means nothing, do not darken a surface; and the sample stays
// (premultiplied colour, coverage), what front-to-back cone compositing (C += (1 - A) c,
// A += (1 - A) a) and the hardware trilinear filter (linear in premultiplied values) expect.
//
// The directional (anisotropic) rule, Crassin et al. 2011 section 5.2: a mean of 8 children
// dilutes a one-voxel-thick wall to 1/2 opacity per level (1/2^l at level l), so a wide cone sees
// a wall as nearly transparent although every ray crossing the wall is stopped. The value of a
// parent for direction +x is what a ray travelling along +x sees crossing it instead: for each of
// the 4 (y, z) columns of the 2x2x2 children, the two children are composited front to back, the
// one on the -x side first (premultiplied "over": c = c_front + (1 - a_front) c_back, alpha
// alike), and the 4 columns are averaged. A wall perpendicular to x then stays opaque for +x and
// -x, while a wall parallel to x keeps its coverage (1/2 of the columns); the colour seen is the
// front one's, so the two sides of a wall may differ. Likewise for the other 5 directions.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <vector>

namespace svogi {

/// The isotropic rule on one parent's 8 children in octant order (c = x | y << 1 | z << 2): for
/// the axes x, y, z and each axis's 4 columns (the lower of the two other axes fastest), the
/// column's lower child over its upper one, then the upper over the lower, summed in float in
/// that order, times 1/24: the order of the GPU kernels (shaders/include/isotropic_filter.glsl).
glm::vec4 isotropicParent(const std::array<glm::vec4, 8>& children);

/// One level of a cubic volume, texel (i, j, k) at i + n*(j + n*k) (VoxelGridMap::linearIndex),
/// in premultiplied RGBA. Returns the (n/2)^3 level above, each texel isotropicParent of its 8
/// children. Throws svogi::Error unless n is a power of two >= 2 and level.size() == n^3.
std::vector<glm::vec4> downsampleVolume(const std::vector<glm::vec4>& level, int n);

/// The 6 directions of the anisotropic levels, in the order of DenseVolume::directional. A
/// direction is the way a ray travels: kPosX is what a ray going along +x sees.
enum class VolumeDirection { kPosX, kNegX, kPosY, kNegY, kPosZ, kNegZ };

/// One level of a cubic volume (as downsampleVolume) to the (n/2)^3 level above for one
/// direction: per parent, each of the 4 columns of children along the direction's axis
/// composited front to back (the child a ray travelling along `direction` meets first in front),
/// then the mean of the 4 columns, summed in the order of the two other axes (lower axis
/// fastest) in float, as the GPU kernel does. Throws svogi::Error unless n is a power of two
/// >= 2 and level.size() == n^3.
std::vector<glm::vec4> downsampleDirectional(const std::vector<glm::vec4>& level, int n,
                                             VolumeDirection direction);

/// Which side of a surface voxel a ray sees (shaders/include/facing_radiance.glsl, the same rule):
/// the share of the voxel's radiance that a ray travelling along unit `direction` sees, for a
/// voxel of unit mean normal n: clamp(1 - 2 n . direction, 0, 1), so all of it from the front
/// and edge-on (an axis view along a surface stands for rays meeting it from either side), none
/// from behind at 30 degrees or more; 1 for a voxel without a normal (|n| < 1/2).
float facingWeight(const glm::vec3& n, const glm::vec3& direction);

/// The first directional level from the finest, isotropic one and its voxels' unit normals
/// (same layout): as downsampleDirectional, each child's radiance (rgb) first weighted by
/// facingWeight(normal, direction) (opacity kept). `normals` must hold n^3 values.
std::vector<glm::vec4> downsampleDirectionalFacing(const std::vector<glm::vec4>& level,
                                                   const std::vector<glm::vec3>& normals, int n,
                                                   VolumeDirection direction);

/// All levels from `level0` (n^3) down to 1^3: result[0] is level0 itself.
std::vector<std::vector<glm::vec4>> buildMipChain(const std::vector<glm::vec4>& level0, int n);

/// The IEEE 754 binary16 value nearest to x (ties to even), as a float: what storing x into a
/// GL_RGBA16F texel gives when the driver rounds to nearest. Overflow gives +-infinity; NaN stays
/// NaN; subnormal halves are kept.
float roundToHalf(float x);

/// Half the spacing of binary16 values around x (the largest error of round-to-nearest), at least
/// 2^-25 (half the smallest subnormal).
float halfRoundingError(float x);

}  // namespace svogi
