#include "gpu/frame/frame_plan.hpp"

#include "core/grid/light_reach.hpp"
#include "core/scene/scene_lighting.hpp"
#include "core/setting_names.hpp"
#include "core/stage_names.hpp"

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
    r.bounceReason = fmt::format("one bounce: the voxels hold the direct light ({})",
                                 settingName("bounces", "1"));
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
        // (core/grid/light_reach.hpp): the other voxels' radiance cannot differ.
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

std::string shadowMapsIdleReason(const FrameNeeds& needs, const Scene& scene,
                                 const ConeTraceOptions& cone) {
    if (scene.lights.empty())
        return "the scene has no lights";
    if (needs.shadowMaps)
        return "no light moved";
    return fmt::format("no light's shadows are read: the direct light {}, and the voxels {}",
                       !needs.directLight ? "is not shown"
                       : cone.mode == ConeTraceMode::Phong
                           ? "is local Phong, unshadowed"
                           : fmt::format("has shadows {}", toString(cone.directShadows)),
                       !needs.voxels     ? "are not read"
                       : !needs.radiance ? "need only opacity"
                                         : "are lit without shadows");
}

ConeTraceOptions traceOptions(const FrameNeeds& needs, const ConeTraceOptions& cone) {
    ConeTraceOptions trace = cone;
    trace.specular = needs.glossy;
    trace.emission = needs.emission;
    trace.terms = {needs.directLight, needs.diffuseCones, needs.specularCone};
    return trace;
}

void planTraceStages(const FrameNeeds& needs, const ConeTraceOptions& requested,
                     const ConeTraceOptions& trace, const Scene& scene, bool filtered,
                     StagePlan& plan) {
    const std::string omitted = modeOmits(trace.mode);
    const bool directShown = needs.directLight;
    const bool shadowed = directShown && trace.mode != ConeTraceMode::Phong;
    plan.decide(stage::kDirectLight, directShown, omitted);
    const std::string source =
        trace.directShadows == DirectShadows::None
            ? fmt::format("shadows are off ({})", settingName("shadows", "none"))
            : fmt::format("the shadows come from {} ({})",
                          trace.directShadows == DirectShadows::Cones ? "cones" : "the shadow maps",
                          settingName("shadows", toString(trace.directShadows)));
    const std::string unshadowed = !directShown                         ? omitted
                                   : trace.mode == ConeTraceMode::Phong ? "mode phong is unshadowed"
                                                                        : source;
    plan.decide(stage::kShadowMapLookups,
                shadowed && trace.directShadows == DirectShadows::ShadowMaps,
                shadowed && scene.lights.empty() ? "the scene has no lights" : unshadowed);
    plan.decide(stage::kShadowCones, needs.shadowCones, unshadowed);
    plan.decide(stage::kDiffuseCones, needs.diffuseCones, omitted);
    plan.decide(stage::kSpecularCone, needs.specularCone,
                !needs.glossy
                    ? (requested.specular ? "no glossy material (all roughness 1, metallic 0)"
                                          : "disabled by option")
                    : omitted);
    plan.decide(stage::kEmission, needs.emission,
                hasEmissiveMaterial(scene) ? "disabled by option" : "no emissive material");
    plan.decide(stage::kGBuffer, trace.mode != ConeTraceMode::Voxels,
                "mode voxels ray-marches the volume from the camera");
    plan.decide(stage::kConeTrace, true, "");
    plan.decide(stage::kIndirectFilter, filtered,
                !trace.terms.diffuse      ? "no diffuse cones are traced"
                : !trace.interleavedCones ? fmt::format("interleaved cones are off ({})",
                                                        settingName("interleaved-cones", "off"))
                                          : "only modes gi, indirect and ao gather diffuse light");
}

}  // namespace svogi
