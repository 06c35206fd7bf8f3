#include "gpu/frame/frame_plan.hpp"

#include "core/grid/light_reach.hpp"
#include "core/scene/scene_lighting.hpp"
#include "core/stage_names.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <optional>

namespace svogi {

SkipReason noVoxelsReason(const ConeTraceOptions& cone) {
    return {SkipCause::NoVoxelRead, cone};
}

SkipReason voxelsUnchangedReason(const FrameNeeds& needs, const ConeTraceOptions& cone) {
    return needs.voxels ? SkipReason(SkipCause::NothingMoved) : noVoxelsReason(cone);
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
    r.bounceReason = SkipCause::OneBounce;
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
        r.injectReason = SkipCause::OpacityNeedsNoLight;
    } else if (injected && !radiance.injectedOpacityOnly && !radiance.lightsDirty) {
        r.injectReason = SkipCause::NoLightMoved;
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
                    r.injectReason = reach->isEmpty() ? SkipCause::NoLightDiffers
                                                      : SkipCause::LightsReachNoVoxel;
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
                         : r.opacityOnly ? SkipReason(SkipCause::OpacityOnly)
                                         : SkipReason(SkipCause::RadianceUnchanged);
    }
    if (r.inject && r.opacityOnly)
        r.injectDetail = "opacity only, without light: mode ao reads nothing else";
    if (r.inject) {
        r.filter = true;
    } else if (r.lastLevel > radiance.filteredLevel) {
        r.filter = true;  // a cone now reaches a level not filtered yet
    } else {
        r.filterReason = SkipCause::RadianceUnchanged;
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

SkipReason shadowMapsIdleReason(const FrameNeeds& needs, const Scene& scene,
                                const ConeTraceOptions& cone) {
    if (scene.lights.empty())
        return SkipCause::NoLights;
    if (needs.shadowMaps)
        return SkipCause::NoLightMoved;
    SkipReason r(SkipCause::ShadowsNotRead, cone);
    r.directShown = needs.directLight;
    r.voxelsRead = needs.voxels;
    r.radianceRead = needs.radiance;
    return r;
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
    const SkipReason omitted(SkipCause::ModeOmits, trace);
    const bool directShown = needs.directLight;
    const bool shadowed = directShown && trace.mode != ConeTraceMode::Phong;
    plan.decide(stage::kDirectLight, directShown, omitted);
    const SkipReason source(trace.directShadows == DirectShadows::None
                                ? SkipCause::ShadowsOff
                                : SkipCause::ShadowsElsewhere,
                            trace);
    const SkipReason unshadowed = !directShown                         ? omitted
                                  : trace.mode == ConeTraceMode::Phong ? SkipCause::PhongUnshadowed
                                                                       : source;
    plan.decide(stage::kShadowMapLookups,
                shadowed && trace.directShadows == DirectShadows::ShadowMaps,
                shadowed && scene.lights.empty() ? SkipCause::NoLights : unshadowed);
    plan.decide(stage::kShadowCones, needs.shadowCones, unshadowed);
    plan.decide(stage::kDiffuseCones, needs.diffuseCones, omitted);
    plan.decide(stage::kSpecularCone, needs.specularCone,
                !needs.glossy ? (requested.specular ? SkipCause::NoGlossyMaterial
                                                    : SkipCause::DisabledByOption)
                              : omitted);
    plan.decide(
        stage::kEmission, needs.emission,
        hasEmissiveMaterial(scene) ? SkipCause::DisabledByOption : SkipCause::NoEmissiveMaterial);
    plan.decide(stage::kGBuffer, trace.mode != ConeTraceMode::Voxels, SkipCause::VoxelsRayMarch);
    plan.decide(stage::kConeTrace, true, {});
    plan.decide(stage::kIndirectFilter, filtered,
                !trace.terms.diffuse      ? SkipCause::NoDiffuseCones
                : !trace.interleavedCones ? SkipCause::InterleavedConesOff
                                          : SkipCause::NoDiffuseGather);
}

}  // namespace svogi
