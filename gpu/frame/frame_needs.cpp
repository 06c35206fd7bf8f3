#include "gpu/frame/frame_needs.hpp"

#include "core/grid/cone_reach.hpp"
#include "core/scene/material_point.hpp"
#include "core/scene/scene_lighting.hpp"

#include <algorithm>
#include <numbers>

namespace svogi {

namespace {

double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

bool anyGlossy(const Scene& scene) {
    return std::any_of(scene.materials.begin(), scene.materials.end(),
                       [&](const Material& m) { return mayBeGlossy(scene, m); });
}

// The coarsest level any cone of the frame reads: the diffuse cones, the specular cone (its
// aperture is max(minimum, pi/2 roughness^2), at most that of roughness 1), the shadow cones,
// and the voxel view's level.
int coarsestLevelRead(const FrameNeeds& needs, const ConeTraceOptions& cone, double voxelSize,
                      double extent) {
    const double reach = static_cast<double>(cone.maxDistance) * extent;
    int level = 0;
    if (cone.mode == ConeTraceMode::Voxels)
        level = cone.voxelLevel;
    if (needs.diffuseCones)
        level =
            std::max(level, coarsestConeLevel(radians(cone.diffuseApertureDeg), reach, voxelSize));
    if (needs.specularCone) {
        const double aperture =
            std::max(radians(cone.minSpecularApertureDeg), std::numbers::pi / 2);
        level = std::max(level, coarsestConeLevel(aperture, reach, voxelSize));
    }
    if (needs.shadowCones)
        level = std::max(level, coarsestShadowConeLevel(reach, voxelSize));
    return level;
}

}  // namespace

FrameNeeds frameNeeds(const Scene& scene, const ConeTraceOptions& cone,
                      const InjectLightOptions& inject, bool skipUnneeded, int levels,
                      double voxelSize, double extent) {
    FrameNeeds needs;
    const ConeTraceMode mode = cone.mode;
    const bool hasLights = !scene.lights.empty();
    needs.glossy = cone.specular && anyGlossy(scene);
    needs.emission = cone.emission && hasEmissiveMaterial(scene);
    needs.coarsestLevel = std::max(levels - 1, 0);
    if (!skipUnneeded) {
        needs.shadowMaps = hasLights;
        needs.specularCone = needs.glossy;
        needs.shadowCones = cone.directShadows == DirectShadows::Cones;
        return needs;
    }
    const bool shows = mode == ConeTraceMode::Gi;
    needs.directLight = shows || mode == ConeTraceMode::Direct || mode == ConeTraceMode::Phong;
    needs.diffuseCones = shows || mode == ConeTraceMode::Indirect || mode == ConeTraceMode::Ao;
    needs.specularCone = needs.glossy && (shows || mode == ConeTraceMode::Specular);
    const bool shadowed = needs.directLight && mode != ConeTraceMode::Phong;
    needs.shadowCones = shadowed && cone.directShadows == DirectShadows::Cones;
    const bool mapLookups = shadowed && cone.directShadows == DirectShadows::ShadowMaps;
    needs.voxels = mode == ConeTraceMode::Voxels || needs.diffuseCones || needs.specularCone ||
                   needs.shadowCones;
    // Opacity alone decides AO; the voxel view and every radiance term need the light.
    needs.radiance = needs.voxels && mode != ConeTraceMode::Ao;
    needs.shadowMaps = hasLights && (mapLookups || (needs.radiance && inject.shadows));
    if (needs.voxels)
        needs.coarsestLevel =
            std::min(needs.coarsestLevel, coarsestLevelRead(needs, cone, voxelSize, extent));
    return needs;
}

}  // namespace svogi
