#pragma once
// CPU reference of the dense voxelizer (gpu/voxelize/voxelize.hpp, shaders/voxelize.*.glsl): the
// same rule, in double precision, with the same fixed-point averaging, so that the GPU's voxel set
// can be compared with it voxel by voxel and its averages within the quantisation error.
//
// The rule, per triangle (both implementations):
//  1. Grid coordinates g = (p - origin) * (1 / h) of the vertices, computed as the GPU does:
//     in float, from float(origin) and float(1 / h) (gpuGridTransform), one correctly rounded
//     subtraction and one multiplication (the vertex shader marks them `precise`, so that no
//     fused multiply-add changes the rounding). A surface lying exactly on a voxel face then
//     goes to the same side on both; VoxelGridMap::toGrid in double may pick the other side of
//     such a tie (CpuVoxelizerOptions::floatGridCoordinates = false uses it instead).
//  2. Face normal n = (b - a) x (c - a); a triangle with n = 0 is dropped. The dominant axis is
//     argmax |n_i|, ties going to x before y before z.
//  3. Swizzle so that the dominant axis becomes depth: x-dominant (y, z | x), y-dominant
//     (z, x | y), z-dominant (x, y | z) (projected u, v | depth; cyclic, so handedness is kept).
//  4. Coverage as the rasterizer decides it: the projected vertices are snapped to 1/2^b of a
//     pixel (b = GL_SUBPIXEL_BITS, round to nearest), and pixel (i, j) of the N x N projection is
//     covered when its centre (i + 1/2, j + 1/2) lies inside the snapped triangle by exact
//     integer edge functions. A centre exactly on an edge counts only for a left edge or a top
//     edge (y up: an edge with the interior below it); GL leaves this tie rule to the
//     implementation, so tests place geometry without ties (stats.edgeTies says).
//  5. Depth at the pixel centre from the triangle's (unsnapped) plane; the voxel's depth index
//     is its floor. A fragment whose depth index is outside [0, N) is dropped.
//  6. Attributes at the pixel centre: barycentric interpolation (unsnapped projected triangle)
//     of the vertex attributes, then core/scene/material_point.hpp's rule (one function, shared
//     with the surface attribute reference): albedo = baseColorFactor * COLOR_0 * the base-colour
//     texture, emission = the material's voxelEmission() * the emissive texture, the normal
//     renormalised (the face normal, oriented by the winding, when the interpolated normal is
//     zero) and normal-mapped where the mesh has tangents. Textures are read at level 0 with
//     their reference's wrap modes, magnification filter, texCoord and KHR_texture_transform
//     (core/scene/texture_sampling.hpp; colour texels sRGB-decoded before filtering). Alpha
//     modes: MASK drops the fragment when alpha < cutoff and sets opacity 1; BLEND keeps
//     opacity = alpha; OPAQUE sets opacity 1.
//
// Each triangle covers a voxel at most once (one fragment per pixel, and a voxel is one pixel
// of the projection), so a voxel's fragment count is at most the number of triangles.
//
// Fixed-point sums per voxel (integer addition is associative: any order gives the same sums):
//  - albedo and opacity: round(clamp(v, 0, 1) * 255), i.e. units of 1/255; the mean is
//    sum / (255 count) and is at most 1/(2*255) from the mean of the unquantised values;
//  - normal: round((n + 1) * 511) per component, in [0, 1022]; 0 and +-1 are exact; the mean is
//    sum / (511 count) - 1, within 1/1022 per component of the unquantised mean, and is then
//    renormalised;
//  - emission: round(e / unit) with unit = voxelEmissionUnit(max emission), a power of two
//    with max / unit <= 2^31, summed in 64 bits (no overflow below 2^32 fragments); the
//    absolute error is at most unit/2 <= max * 2^-31 per fragment.
// Rounding is to nearest, ties to even (GLSL roundEven, std::nearbyint).
//
// Texture lookups match the GPU only when the GPU's texture array holds the textures at their
// own size (all textures the same size, no larger than GpuSceneOptions::maxTextureSize), and
// then within the GPU's filtering precision.

#include "core/grid/voxel_grid_map.hpp"
#include "core/scene/scene.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace svogi {

/// Albedo and opacity are summed in units of 1/kVoxelAlbedoScale.
inline constexpr std::uint32_t kVoxelAlbedoScale = 255;
/// Normals are summed as round((n + 1) * kVoxelNormalScale), in [0, 2 * kVoxelNormalScale].
inline constexpr std::uint32_t kVoxelNormalScale = 511;
/// The largest emission component maps to at most 2^kVoxelEmissionBits fixed-point units.
inline constexpr int kVoxelEmissionBits = 31;
/// The most fragments a voxel's 32-bit sums hold: floor((2^32 - 1) / (2 * kVoxelNormalScale)).
inline constexpr std::uint32_t kVoxelMaxFragments = 4202512;

/// The emission fixed-point unit for a scene whose largest emission component is
/// `maxEmission`: the power of two 2^(ceil(log2 maxEmission) - kVoxelEmissionBits); 0 when
/// maxEmission <= 0 (no emissive material: no emission sums at all).
double voxelEmissionUnit(float maxEmission);

/// The grid transform as the GPU's vertex shader receives it: g = (p - origin) * inverseVoxelSize
/// in float.
struct FloatGridTransform {
    glm::vec3 origin{0.0f};
    float inverseVoxelSize = 1.0f;
};
FloatGridTransform floatGridTransform(const VoxelGridMap& grid);
/// g for p as the GPU computes it in float (exactly, since float - and * are correctly rounded
/// on both), returned in double.
glm::dvec3 floatGridCoordinates(const FloatGridTransform& transform, const glm::vec3& p);

/// The largest emission component over all materials (as GpuScene::maxEmission()).
float maxMaterialEmission(const Scene& scene);

/// A texture read as a default base-colour reference (repeat, bilinear, sRGB) reads it at uv:
/// linear RGBA (core/scene/texture_sampling.hpp's sampleTextureRef).
glm::dvec4 sampleBaseColorTexture(const Texture& texture, const glm::dvec2& uv);

struct CpuVoxelizerOptions {
    /// Sub-pixel bits of the rasterizer's vertex snapping (GL_SUBPIXEL_BITS of the device the
    /// result is compared with); a negative value disables snapping (exact double coverage).
    int subpixelBits = 8;
    /// Grid coordinates as the GPU computes them (floatGridCoordinates); false: in double
    /// (VoxelGridMap::toGrid).
    bool floatGridCoordinates = true;
};

/// One occupied voxel: the fixed-point sums, exactly as the GPU accumulates them, and the
/// means they resolve to (in double, before any 8-bit or half conversion).
struct CpuVoxel {
    glm::ivec3 voxel{0};
    std::uint32_t count = 0;      ///< fragments that landed in the voxel
    glm::u64vec4 albedoSum{0};    ///< units of 1/255
    glm::u64vec3 normalSum{0};    ///< round((n + 1) * 511) summed
    glm::u64vec3 emissionSum{0};  ///< units of CpuVoxelization::emissionUnit
    glm::dvec4 albedo{0.0};       ///< mean albedo and opacity
    glm::dvec3 normal{0.0};       ///< mean normal, renormalised (0 when the sum cancels)
    glm::dvec3 emission{0.0};     ///< mean emission
};

/// Fills v.albedo, v.normal and v.emission from the sums and the count (count > 0): the means
/// of the rule above, as the GPU's resolve computes them.
void resolveCpuVoxelMeans(CpuVoxel& v, double emissionUnit);

/// How close the input came to the decisions the GPU might take differently in float
/// arithmetic; tests require comfortable margins, so that exact comparison is meaningful.
struct CpuVoxelizerStats {
    std::uint64_t triangles = 0;    ///< triangles in the scene
    std::uint64_t degenerate = 0;   ///< dropped: zero normal or zero snapped area
    std::uint64_t fragments = 0;    ///< fragments accumulated
    std::uint64_t outsideGrid = 0;  ///< fragments dropped for a depth outside the grid
    std::uint64_t maskedOut = 0;    ///< fragments dropped by an alpha mask
    std::uint64_t edgeTies = 0;     ///< covered pixel centres exactly on an edge
    /// Over projected vertex coordinates: distance of coord * 2^b to the nearest rounding tie
    /// (k + 1/2), in sub-pixel units (1 = one 1/2^b step); infinity without snapping.
    double minSnapMargin = std::numeric_limits<double>::infinity();
    /// Over fragments: distance of the depth coordinate to the nearest integer, in voxels.
    double minDepthMargin = std::numeric_limits<double>::infinity();
    /// Over triangles: 1 - (second largest |n_i|) / (largest |n_i|); 0 for an exact tie.
    double minAxisMargin = std::numeric_limits<double>::infinity();
};

struct CpuVoxelization {
    VoxelGridMap grid;
    double emissionUnit = 0.0;     ///< 0 when the scene has no emissive material
    std::vector<CpuVoxel> voxels;  ///< occupied voxels, ordered by linear index
    CpuVoxelizerStats stats;

    /// The voxel's entry, or nullptr when it is empty.
    const CpuVoxel* find(const glm::ivec3& voxel) const;
};

/// One fragment of the rule, quantised exactly as the sums take it (the voxel fragment list's
/// reference, core/reference/voxel_fragments.hpp, is built on it).
struct CpuFragment {
    glm::ivec3 voxel{0};
    glm::u64vec4 albedo{0};    ///< round(clamp(v, 0, 1) * 255)
    glm::u64vec3 normal{0};    ///< round((n + 1) * 511)
    glm::u64vec3 emission{0};  ///< round(e / emissionUnit); 0 without emission
};

/// Runs the rule above and calls `visit` once per fragment, in scene order (meshes, then
/// triangles, then pixels); `emissionUnit` is voxelEmissionUnit(maxMaterialEmission(scene)).
/// Returns the statistics.
CpuVoxelizerStats forEachCpuFragment(const Scene& scene, const VoxelGridMap& grid,
                                     const CpuVoxelizerOptions& options,
                                     const std::function<void(const CpuFragment&)>& visit);

/// Voxelizes every triangle of the scene into `grid` by the rule above.
CpuVoxelization voxelizeOnCpu(const Scene& scene, const VoxelGridMap& grid,
                              const CpuVoxelizerOptions& options = {});

}  // namespace svogi
