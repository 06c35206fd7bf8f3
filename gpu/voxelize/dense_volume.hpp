#pragma once
// The dense baseline's voxel volume: N^3 3D textures over the grid of a VoxelGridMap, texel
// (i, j, k) = voxel (i, j, k). The static attributes (albedo with opacity, normal, emission)
// come from the voxelizer and stay put while lights move; the radiance texture is rewritten by
// light injection and then mip-filtered (docs/architecture.md, pipeline steps 1, 4 and 5).
//
// | texture  | format  | levels | contents                                                  |
// |----------|---------|--------|-----------------------------------------------------------|
// | albedo   | RGBA8   | 1      | rgb: mean linear base colour; a: opacity (0 = empty)      |
// | normal   | RGBA16F | 1      | xyz: mean unit normal (renormalised); w: 1 where occupied |
// | emission | RGBA16F | 1      | rgb: mean emitted radiance (HDR, up to 65504); a: unused  |
// | radiance | RGBA16F | full   | rgb: outgoing radiance * opacity (premultiplied); a: opacity |
// | directional[6] | RGBA16F | log2 N | (N/2)^3 at level 0; as radiance, seen by a ray  |
// |          |         |        | travelling along +x, -x, +y, -y, +z, -z; texture level k  |
// |          |         |        | = volume level k + 1; only when anisotropic, else empty   |
//
// Radiance is stored premultiplied by opacity so that both the mip filter (a box filter of
// premultiplied values is the opacity-weighted average of colour) and the hardware trilinear
// filter never blend the colour of empty space into a surface.
//
// The directional textures are Crassin et al.'s anisotropic voxels (2011, section 5.2): the
// coarse levels seen from each of 6 directions (gpu/dense/mip_filter.hpp gives the rule), so that a
// thin wall stays opaque for the cones that cross it instead of being diluted by the isotropic
// mean. Cone tracing samples them (shaders/include/dense_volume_sampling.glsl) above level 0.
// They take 6/7 N^3 texels, 3/4 of the isotropic chain's 8/7 N^3, which is kept for the voxel
// view, as level 0 of the cones, and for the isotropic option.

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/gl_objects.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace svogi {

struct DenseVolume {
    VoxelGridMap grid;
    GlTexture albedo;
    GlTexture normal;
    GlTexture emission;  ///< empty handle when the scene has no emissive material
    GlTexture radiance;
    /// Directional coarse levels, order +x, -x, +y, -y, +z, -z (VolumeDirection); empty
    /// handles when the volume is isotropic.
    std::array<GlTexture, 6> directional = {};

    /// Allocates the textures for the grid (contents cleared to zero), the directional ones
    /// only when `anisotropic`. Throws svogi::Error when N is not a power of two, exceeds
    /// GL_MAX_3D_TEXTURE_SIZE, or the textures would exceed `memoryBudgetBytes`.
    static DenseVolume allocate(const VoxelGridMap& grid, bool withEmission,
                                std::size_t memoryBudgetBytes, bool anisotropic = false);
    /// Bytes of GPU memory of the textures that make the volume, all levels.
    std::size_t bytes() const;
    /// Each texture's bytes, for reports.
    nlohmann::json memoryReport() const;
    int resolution() const { return grid.resolution(); }
    /// Number of mip levels of the radiance texture, log2(N) + 1.
    int levels() const { return radiance.levels(); }
    /// Whether the directional textures exist.
    bool anisotropic() const { return static_cast<bool>(directional[0]); }
    /// Linear indices (VoxelGridMap::linearIndex), ascending, of the occupied voxels (normal.w
    /// != 0): a read-back of the normal texture, for tests and tools.
    std::vector<std::uint64_t> occupiedVoxels() const;
};

/// The bytes DenseVolume::allocate would take, for the memory check before any allocation.
std::size_t denseVolumeBytes(int resolution, bool withEmission, bool anisotropic = false);

}  // namespace svogi
