#include "core/reference/cpu_voxelizer.hpp"

#include "core/scene/material_point.hpp"
#include "core/scene/texture_sampling.hpp"

#include "core/error.hpp"
#include "core/io/image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace svogi {

namespace {

// Swizzles grid coordinates so that the dominant axis becomes the third (depth) component.
glm::dvec3 swizzle(const glm::dvec3& g, int axis) {
    switch (axis) {
        case 0:
            return {g.y, g.z, g.x};
        case 1:
            return {g.z, g.x, g.y};
        default:
            return g;
    }
}

// The voxel of projected pixel (i, j) at depth index d.
glm::ivec3 unswizzle(int i, int j, int d, int axis) {
    switch (axis) {
        case 0:
            return {d, i, j};
        case 1:
            return {j, d, i};
        default:
            return {i, j, d};
    }
}

int dominantAxis(const glm::dvec3& n) {
    const glm::dvec3 a = glm::abs(n);
    if (a.x >= a.y && a.x >= a.z)
        return 0;
    return a.y >= a.z ? 1 : 2;
}

double axisMargin(const glm::dvec3& n) {
    std::array<double, 3> a = {std::abs(n.x), std::abs(n.y), std::abs(n.z)};
    std::sort(a.begin(), a.end());
    return 1.0 - a[1] / a[2];
}

std::uint64_t quantise(double v, double scale) {
    return static_cast<std::uint64_t>(std::nearbyint(std::clamp(v, 0.0, 1.0) * scale));
}

// Edge function of the integer (or double) edge a -> b at p: > 0 on its left (y up).
// Snapped coordinates are integers below 2^21, so the products are exact in double.
double edgeFunction(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// For a counter-clockwise triangle (y up): a left edge runs downwards, a top edge (interior
// below it) runs in -x.
bool isTopLeft(const glm::dvec2& a, const glm::dvec2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    return dy < 0.0 || (dy == 0.0 && dx < 0.0);
}

}  // namespace

double voxelEmissionUnit(float maxEmission) {
    SVOGI_CHECK(!std::isnan(maxEmission) && !std::isinf(maxEmission),
                "voxelize: material emission {} is not finite", maxEmission);
    if (!(maxEmission > 0.0f))
        return 0.0;
    int exponent = 0;
    const double mantissa = std::frexp(static_cast<double>(maxEmission), &exponent);
    // maxEmission = mantissa * 2^exponent, mantissa in [0.5, 1): ceil(log2) is exponent, or
    // exponent - 1 for an exact power of two.
    const int ceilLog2 = mantissa == 0.5 ? exponent - 1 : exponent;
    // Kept a normal float on the GPU (its inverse too) for absurdly dim scenes.
    return std::ldexp(1.0, std::max(ceilLog2 - kVoxelEmissionBits, -120));
}

float maxMaterialEmission(const Scene& scene) {
    float maxEmission = 0.0f;
    for (const Material& m : scene.materials) {
        const glm::vec3 e = m.voxelEmission();
        maxEmission = std::max({maxEmission, e.x, e.y, e.z});
    }
    return maxEmission;
}

glm::dvec4 sampleBaseColorTexture(const Texture& texture, const glm::dvec2& uv) {
    return sampleTextureRef(texture, TextureRef{}, uv, TexelEncoding::Srgb);
}

FloatGridTransform floatGridTransform(const VoxelGridMap& grid) {
    return {glm::vec3(grid.origin()), static_cast<float>(1.0 / grid.voxelSize())};
}

glm::dvec3 floatGridCoordinates(const FloatGridTransform& transform, const glm::vec3& p) {
    // The exact difference and product of two floats fit in a double (for coordinates within
    // 2^29 of each other in scale), so one rounding to float gives the correctly rounded float
    // operation, whatever the compiler contracts.
    glm::dvec3 g;
    for (int c = 0; c < 3; ++c) {
        const auto difference = static_cast<float>(static_cast<double>(p[c]) -
                                                   static_cast<double>(transform.origin[c]));
        g[c] = static_cast<double>(static_cast<float>(
            static_cast<double>(difference) * static_cast<double>(transform.inverseVoxelSize)));
    }
    return g;
}

const CpuVoxel* CpuVoxelization::find(const glm::ivec3& voxel) const {
    if (!grid.contains(voxel))
        return nullptr;
    const std::uint64_t key = grid.linearIndex(voxel);
    const auto it = std::lower_bound(
        voxels.begin(), voxels.end(), key,
        [&](const CpuVoxel& v, std::uint64_t k) { return grid.linearIndex(v.voxel) < k; });
    return it != voxels.end() && it->voxel == voxel ? &*it : nullptr;
}

CpuVoxelizerStats forEachCpuFragment(const Scene& scene, const VoxelGridMap& grid,
                                     const CpuVoxelizerOptions& options,
                                     const std::function<void(const CpuFragment&)>& visit) {
    CpuVoxelizerStats stats;
    const double emissionUnit = voxelEmissionUnit(maxMaterialEmission(scene));
    const int n = grid.resolution();
    const bool snap = options.subpixelBits >= 0;
    SVOGI_CHECK(options.subpixelBits <= 16, "voxelize: {} sub-pixel bits is more than 16",
                options.subpixelBits);
    // Snapped coordinates are kept doubled, so that pixel centres are integers for any b >= 0.
    const double subpixels = snap ? std::ldexp(1.0, options.subpixelBits) : 1.0;
    const FloatGridTransform transform = floatGridTransform(grid);

    for (const Mesh& original : scene.meshes) {
        SVOGI_CHECK(original.material < scene.materials.size(),
                    "voxelize: mesh '{}' refers to material {} of {}", original.name,
                    original.material, scene.materials.size());
        const Material& material = scene.materials[original.material];
        Mesh withNormals;
        const Mesh* mesh = &original;
        if (original.normals.empty()) {  // as GpuScene does
            withNormals = original;
            computeVertexNormals(withNormals);
            mesh = &withNormals;
        }

        for (std::size_t t = 0; t < mesh->triangleCount(); ++t) {
            ++stats.triangles;
            std::array<std::uint32_t, 3> idx = {mesh->indices[3 * t], mesh->indices[3 * t + 1],
                                                mesh->indices[3 * t + 2]};
            std::array<glm::dvec3, 3> g;
            for (std::size_t k = 0; k < 3; ++k) {
                const glm::vec3& p = mesh->positions[idx[k]];
                g[k] = options.floatGridCoordinates ? floatGridCoordinates(transform, p)
                                                    : grid.toGrid(glm::dvec3(p));
            }
            const glm::dvec3 faceNormal = glm::cross(g[1] - g[0], g[2] - g[0]);
            if (faceNormal == glm::dvec3(0.0)) {
                ++stats.degenerate;
                continue;
            }
            const int axis = dominantAxis(faceNormal);
            stats.minAxisMargin = std::min(stats.minAxisMargin, axisMargin(faceNormal));
            std::array<glm::dvec3, 3> s;
            for (std::size_t k = 0; k < 3; ++k)
                s[k] = swizzle(g[k], axis);

            // Coverage: snapped (or exact) projected vertices, counter-clockwise.
            std::array<glm::dvec2, 3> q;
            for (std::size_t k = 0; k < 3; ++k) {
                if (snap) {
                    for (int c = 0; c < 2; ++c) {
                        const double x = s[k][c] * subpixels;
                        stats.minSnapMargin =
                            std::min(stats.minSnapMargin, std::abs(x - std::floor(x) - 0.5));
                        q[k][c] = 2.0 * std::nearbyint(x);
                    }
                } else {
                    q[k] = glm::dvec2(s[k]);
                }
            }
            std::array<std::size_t, 3> order = {0, 1, 2};
            const double area = edgeFunction(q[0], q[1], q[2]);
            if (area == 0.0) {
                ++stats.degenerate;
                continue;
            }
            if (area < 0.0)
                std::swap(order[1], order[2]);
            const glm::dvec2 qa = q[order[0]], qb = q[order[1]], qc = q[order[2]];

            // Depth plane and barycentrics from the unsnapped triangle.
            const glm::dvec3 ns = swizzle(faceNormal, axis);
            const double dzdx = -ns.x / ns.z, dzdy = -ns.y / ns.z;
            const glm::dvec2 p0(s[0]), p1(s[1]), p2(s[2]);
            const double area2 = edgeFunction(p0, p1, p2);

            const double lo[2] = {std::min({s[0].x, s[1].x, s[2].x}),
                                  std::min({s[0].y, s[1].y, s[2].y})};
            const double hi[2] = {std::max({s[0].x, s[1].x, s[2].x}),
                                  std::max({s[0].y, s[1].y, s[2].y})};
            const int i0 = std::max(0, static_cast<int>(std::floor(lo[0])) - 1);
            const int j0 = std::max(0, static_cast<int>(std::floor(lo[1])) - 1);
            const int i1 = std::min(n - 1, static_cast<int>(std::floor(hi[0])) + 1);
            const int j1 = std::min(n - 1, static_cast<int>(std::floor(hi[1])) + 1);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i) {
                    const glm::dvec2 centre =
                        snap ? glm::dvec2((2 * i + 1) * subpixels, (2 * j + 1) * subpixels)
                             : glm::dvec2(i + 0.5, j + 0.5);
                    const double e[3] = {edgeFunction(qa, qb, centre), edgeFunction(qb, qc, centre),
                                         edgeFunction(qc, qa, centre)};
                    if (e[0] < 0.0 || e[1] < 0.0 || e[2] < 0.0)
                        continue;
                    if (e[0] == 0.0 || e[1] == 0.0 || e[2] == 0.0) {
                        ++stats.edgeTies;
                        if ((e[0] == 0.0 && !isTopLeft(qa, qb)) ||
                            (e[1] == 0.0 && !isTopLeft(qb, qc)) ||
                            (e[2] == 0.0 && !isTopLeft(qc, qa)))
                            continue;
                    }

                    const glm::dvec2 c(i + 0.5, j + 0.5);
                    const double depth = s[0].z + dzdx * (c.x - s[0].x) + dzdy * (c.y - s[0].y);
                    stats.minDepthMargin =
                        std::min(stats.minDepthMargin, std::abs(depth - std::round(depth)));
                    const double d = std::floor(depth);
                    if (d < 0.0 || d >= static_cast<double>(n)) {
                        ++stats.outsideGrid;
                        continue;
                    }

                    const double w0 = edgeFunction(p1, p2, c) / area2;
                    const double w1 = edgeFunction(p2, p0, c) / area2;
                    const double w2 = 1.0 - w0 - w1;
                    const MaterialPoint point = materialPoint(scene, material, *mesh, idx,
                                                              glm::dvec3(w0, w1, w2), faceNormal);
                    const glm::dvec3& normal = point.normal;
                    glm::dvec4 albedo = point.baseColor;
                    const glm::dvec3& emission = point.emission;
                    if (material.alphaMode == AlphaMode::Mask) {
                        if (albedo.a < static_cast<double>(material.alphaCutoff)) {
                            ++stats.maskedOut;
                            continue;
                        }
                        albedo.a = 1.0;
                    } else if (material.alphaMode == AlphaMode::Opaque) {
                        albedo.a = 1.0;
                    }

                    CpuFragment fragment;
                    fragment.voxel = unswizzle(i, j, static_cast<int>(d), axis);
                    for (int k = 0; k < 4; ++k)
                        fragment.albedo[k] = quantise(albedo[k], 255.0);
                    for (int k = 0; k < 3; ++k)
                        fragment.normal[k] =
                            quantise((normal[k] + 1.0) * 0.5, 2.0 * kVoxelNormalScale);
                    if (emissionUnit > 0.0)
                        for (int k = 0; k < 3; ++k)
                            fragment.emission[k] = static_cast<std::uint64_t>(
                                std::nearbyint(emission[k] / emissionUnit));
                    ++stats.fragments;
                    visit(fragment);
                }
        }
    }
    return stats;
}

void resolveCpuVoxelMeans(CpuVoxel& v, double emissionUnit) {
    const double count = static_cast<double>(v.count);
    v.albedo = glm::dvec4(v.albedoSum) / (count * kVoxelAlbedoScale);
    const glm::dvec3 mean = glm::dvec3(v.normalSum) / (count * kVoxelNormalScale) - 1.0;
    const double length = glm::length(mean);
    v.normal = length > 1e-6 ? mean / length : glm::dvec3(0.0);
    v.emission = glm::dvec3(v.emissionSum) * emissionUnit / count;
}

CpuVoxelization voxelizeOnCpu(const Scene& scene, const VoxelGridMap& grid,
                              const CpuVoxelizerOptions& options) {
    CpuVoxelization out{.grid = grid,
                        .emissionUnit = voxelEmissionUnit(maxMaterialEmission(scene)),
                        .voxels = {},
                        .stats = {}};
    std::unordered_map<std::uint64_t, CpuVoxel> voxels;
    out.stats = forEachCpuFragment(scene, grid, options, [&](const CpuFragment& fragment) {
        CpuVoxel& v = voxels[grid.linearIndex(fragment.voxel)];
        v.voxel = fragment.voxel;
        ++v.count;
        v.albedoSum += fragment.albedo;
        v.normalSum += fragment.normal;
        v.emissionSum += fragment.emission;
    });

    out.voxels.reserve(voxels.size());
    for (auto& [key, v] : voxels) {
        resolveCpuVoxelMeans(v, out.emissionUnit);
        out.voxels.push_back(v);
    }
    std::sort(out.voxels.begin(), out.voxels.end(), [&](const CpuVoxel& a, const CpuVoxel& b) {
        return grid.linearIndex(a.voxel) < grid.linearIndex(b.voxel);
    });
    return out;
}

}  // namespace svogi
