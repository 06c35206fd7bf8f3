#include "gpu/frame/frame_plan.hpp"

#include "core/light_reach.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <optional>

namespace svogi {

std::string noVoxelsReason(const ConeTraceOptions& cone) {
    if (cone.mode == ConeTraceMode::Phong)
        return "mode phong reads no voxel";
    return fmt::format("mode {} with shadows {} reads no voxel", toString(cone.mode),
                       toString(cone.directShadows));
}

Revoxelize planRevoxelize(const FrameNeeds& needs, bool geometryDirty, bool dynamicMoved,
                          DynamicUpdate update) {
    if (!needs.voxels)
        return Revoxelize::None;
    if (geometryDirty || (dynamicMoved && update == DynamicUpdate::Full))
        return Revoxelize::Full;
    return dynamicMoved ? Revoxelize::Dynamic : Revoxelize::None;
}

RelightPlan planRelight(const FrameNeeds& needs, bool revoxelize, const RadianceState& radiance,
                        const Scene& scene, const RenderOptions& options,
                        const FrameVolume& volume) {
    const VoxelGridMap& grid = volume.grid();
    const int volumeLevels = std::bit_width(static_cast<unsigned>(grid.resolution()));
    RelightPlan r;
    r.voxelsRead = needs.voxels;
    // More bounces gather through every level, and spread a moved light everywhere.
    const bool bounces = options.bounces > 1;
    r.lastLevel = bounces ? std::max(volumeLevels - 1, 0) : needs.coarsestLevel;
    r.bounceReason = "one bounce: the voxels hold the direct light (--bounces 1)";
    if (!needs.voxels) {
        r.injectReason = r.filterReason = noVoxelsReason(options.cone);
        return r;
    }
    const bool injected = radiance.filteredLevel >= 0 && !revoxelize;
    const nlohmann::json settings = {options.inject.toJson(), options.shadow.toJson()};
    if (!needs.radiance) {
        // Opacity is all mode ao reads, and no light changes it.
        r.inject = !injected;
        r.opacityOnly = true;
        r.injectReason = "mode ao reads only opacity, which no light changes";
    } else if (injected && !radiance.injectedOpacityOnly && !radiance.lightsDirty) {
        r.injectReason = "no light moved";
    } else {
        r.inject = true;
        // A moved light re-injects only the box it reached and reaches, when that is bounded
        // (core/light_reach.hpp): the other voxels' radiance cannot differ.
        if (injected && !radiance.injectedOpacityOnly && options.skipUnneeded && !bounces &&
            settings == radiance.injectedSettings) {
            if (const std::optional<Bounds3f> reach =
                    changedLightRegion(radiance.injectedLights, scene.lights)) {
                r.region = voxelBoxOf(grid, *reach, 1);
                if (r.region.isEmpty()) {
                    r.inject = false;
                    r.injectReason = reach->isEmpty() ? "no light differs from the injected ones"
                                                      : "the lights that changed reach no voxel";
                } else {
                    const glm::ivec3 size = r.region.size();
                    const int n = grid.resolution();
                    r.injectDetail = fmt::format(
                        "{}x{}x{} voxels of {}^3 ({:.1f}%): the box the changed lights reach",
                        size.x, size.y, size.z, n,
                        100.0 * static_cast<double>(r.region.voxelCount()) /
                            static_cast<double>(VoxelBox::whole(n).voxelCount()));
                }
            }
        }
    }
    if (bounces) {
        r.bounce = r.inject && !r.opacityOnly;
        r.bounceReason = !needs.voxels   ? r.injectReason
                         : r.opacityOnly ? "mode ao reads only opacity"
                                         : "the radiance did not change";
    }
    if (r.inject && r.opacityOnly)
        r.injectDetail = "opacity only, without light: mode ao reads nothing else";
    if (r.inject) {
        r.filter = true;
    } else if (r.lastLevel > radiance.filteredLevel) {
        r.filter = true;  // a cone now reaches a level not filtered yet
    } else {
        r.filterReason = "the radiance did not change";
    }
    if (r.filter)
        r.filterDetail = volume.filterScope(r.lastLevel, !r.region.isEmpty());
    return r;
}

// What the radiance holds after this frame's light stages.
void noteRelight(RadianceState& radiance, const RelightPlan& relight, const Scene& scene,
                 const RenderOptions& options, const FrameVolume& volume) {
    if (relight.inject) {
        radiance.injectedOpacityOnly = relight.opacityOnly;
        if (!relight.opacityOnly) {
            radiance.injectedLights = scene.lights;
            radiance.injectedSettings = {options.inject.toJson(), options.shadow.toJson()};
            radiance.lightsDirty = false;
        }
    } else if (!relight.opacityOnly && !relight.injectReason.empty() && relight.voxelsRead) {
        // Nothing the changed lights reach: the radiance is current for them.
        radiance.injectedLights = scene.lights;
        radiance.lightsDirty = false;
    }
    if (relight.filter) {
        const int level = volume.levelFilteredBy(relight);
        radiance.filteredLevel =
            relight.inject && !relight.region.isEmpty() && radiance.filteredLevel >= 0
                ? std::min(radiance.filteredLevel, level)
                : level;
    }
}

}  // namespace svogi
