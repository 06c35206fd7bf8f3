#include "gpu/voxelize/dense_volume.hpp"

#include "core/error.hpp"

#include <array>
#include <bit>
#include <string>

namespace svogi {

namespace {

std::size_t cube(int n) {
    const auto s = static_cast<std::size_t>(n);
    return s * s * s;
}

// Texels of a full 3D mip chain: N^3 (1 + 1/8 + 1/64 + ...).
std::size_t mipChainTexels(int n) {
    std::size_t total = 0;
    for (int s = n; s >= 1; s /= 2)
        total += cube(s);
    return total;
}

GlTexture makeVolumeTexture(const std::string& label, GLenum format, int n, int levels) {
    GlTexture t(GlTextureDesc{.label = label,
                              .target = GL_TEXTURE_3D,
                              .format = format,
                              .width = n,
                              .height = n,
                              .depth = n,
                              .levels = levels,
                              .wrap = GL_CLAMP_TO_BORDER});
    for (int level = 0; level < t.levels(); ++level)
        t.clear(level, GL_RGBA, GL_FLOAT);
    return t;
}

// Directions in the order of DenseVolume::directional, for labels and reports.
constexpr std::array<const char*, 6> kDirectionNames = {"px", "nx", "py", "ny", "pz", "nz"};

}  // namespace

std::size_t denseVolumeBytes(int resolution, bool withEmission, bool anisotropic) {
    const std::size_t voxels = cube(resolution);
    return voxels * 4 /*albedo RGBA8*/ + voxels * 8 /*normal RGBA16F*/ +
           (withEmission ? voxels * 8 : 0) + mipChainTexels(resolution) * 8 /*radiance*/ +
           (anisotropic ? 6 * mipChainTexels(resolution / 2) * 8 : 0) /*directional RGBA16F*/;
}

DenseVolume DenseVolume::allocate(const VoxelGridMap& grid, bool withEmission,
                                  std::size_t memoryBudgetBytes, bool anisotropic) {
    const int n = grid.resolution();
    SVOGI_CHECK(n >= 2 && std::has_single_bit(static_cast<unsigned>(n)),
                "dense volume resolution {} is not a power of two", n);
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    SVOGI_CHECK(n <= max3d, "dense volume resolution {} exceeds this device's 3D texture limit {}",
                n, max3d);
    const std::size_t need = denseVolumeBytes(n, withEmission, anisotropic);
    SVOGI_CHECK(need <= memoryBudgetBytes,
                "a dense volume at {}^3 needs {:.1f} MiB, over the memory budget of {:.1f} MiB", n,
                static_cast<double>(need) / 1048576.0,
                static_cast<double>(memoryBudgetBytes) / 1048576.0);
    const int levels = std::countr_zero(static_cast<unsigned>(n)) + 1;
    DenseVolume v{.grid = grid,
                  .albedo = makeVolumeTexture("dense.albedo", GL_RGBA8, n, 1),
                  .normal = makeVolumeTexture("dense.normal", GL_RGBA16F, n, 1),
                  .emission = withEmission ? makeVolumeTexture("dense.emission", GL_RGBA16F, n, 1)
                                           : GlTexture(),
                  .radiance = makeVolumeTexture("dense.radiance", GL_RGBA16F, n, levels)};
    if (anisotropic)
        for (std::size_t d = 0; d < v.directional.size(); ++d)
            v.directional[d] =
                makeVolumeTexture(std::string("dense.directional.") + kDirectionNames[d],
                                  GL_RGBA16F, n / 2, levels - 1);
    return v;
}

std::size_t DenseVolume::bytes() const {
    std::size_t total = albedo.bytes() + normal.bytes() + emission.bytes() + radiance.bytes();
    for (const GlTexture& t : directional)
        total += t.bytes();
    return total;
}

nlohmann::json DenseVolume::memoryReport() const {
    std::size_t directionalBytes = 0;
    for (const GlTexture& t : directional)
        directionalBytes += t.bytes();
    return {{"albedo", albedo.bytes()},        {"normal", normal.bytes()},
            {"emission", emission.bytes()},    {"radiance", radiance.bytes()},
            {"directional", directionalBytes}, {"total", bytes()}};
}

std::vector<std::uint64_t> DenseVolume::occupiedVoxels() const {
    const std::vector<std::uint16_t> texels =
        normal.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    std::vector<std::uint64_t> set;
    for (std::size_t i = 0; i < texels.size() / 4; ++i)
        if (texels[4 * i + 3] != 0)
            set.push_back(i);
    return set;
}

}  // namespace svogi
