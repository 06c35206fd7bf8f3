#pragma once
// CPU reference of the dense radiance volume's mip filter (gpu/dense/mip_filter.hpp) and the
// half-float rounding that the GPU applies when it stores RGBA16F, so that tests can compare GPU
// levels with exact CPU values. No GL.
//
// The filter rule: a parent voxel is the mean of its 2x2x2 children, taken over PREMULTIPLIED
// RGBA (rgb = outgoing radiance * opacity, a = opacity). Written out, the parent's colour (rgb / a)
// is the opacity-weighted average of the children's colours and its alpha is their mean opacity
// (the fraction of the parent's volume the children cover). Averaging unpremultiplied colour
// instead would blend in the black of empty children and darken every surface that does not fill
// its parent; this weighting is also what front-to-back cone compositing, which treats a sample
// as (premultiplied colour, coverage), expects.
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

#include <glm/vec4.hpp>

#include <vector>

namespace svogi {

/// One level of a cubic volume, texel (i, j, k) at i + n*(j + n*k) (VoxelGridMap::linearIndex),
/// in premultiplied RGBA. Returns the (n/2)^3 level above: each texel the mean of its 8 children,
/// summed in the order z, y, x (x fastest) in float, as the GPU kernel does. Throws svogi::Error
/// unless n is a power of two >= 2 and level.size() == n^3.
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
