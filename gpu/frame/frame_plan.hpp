#pragma once
// What a frame's voxel and light stages do, and why (docs/stage_plan.md): planned from what the
// image reads (FrameNeeds, gpu/frame/frame_needs.hpp), what the volume's radiance holds since
// the last frame (RadianceState) and what changed. No GL: the volume is asked only for its grid
// and for the words of its filter's scope, so the rules are tested with any FrameVolume.

#include "core/scene/scene.hpp"
#include "gpu/frame/frame_needs.hpp"
#include "gpu/frame/render_options.hpp"
#include "gpu/volume/frame_volume.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace svogi {

/// What the volume's radiance holds: the lights and the settings it was injected with, whether
/// it is opacity only, and the coarsest mip level filtered everywhere (-1: none).
struct RadianceState {
    bool lightsDirty = true;  ///< a light or the geometry changed since the injection
    std::vector<Light> injectedLights;
    nlohmann::json injectedSettings;
    bool injectedOpacityOnly = false;
    int filteredLevel = -1;
};

/// Why a frame reads no voxel ("mode phong reads no voxel", ...).
SkipReason noVoxelsReason(const ConeTraceOptions& cone);

/// Why the voxel stages do not run when nothing is to be voxelized.
SkipReason voxelsUnchangedReason(const FrameNeeds& needs, const ConeTraceOptions& cone);

/// What the voxel stages do this frame: nothing, a full voxelization, or the dynamic part.
Revoxelize planRevoxelize(const FrameNeeds& needs, bool geometryDirty, bool dynamicMoved,
                          DynamicUpdate update);

/// The light stages' plan for this frame (core/grid/light_reach.hpp for a moved light's box).
RelightPlan planRelight(const FrameNeeds& needs, bool revoxelize, const RadianceState& radiance,
                        const Scene& scene, const RenderOptions& options,
                        const FrameVolume& volume);

/// Why the shadow maps are not drawn this frame: no light, no light's shadows read (and what
/// reads the lights instead), or else "no light moved" (they are current).
SkipReason shadowMapsIdleReason(const FrameNeeds& needs, const Scene& scene,
                                const ConeTraceOptions& cone);

/// The options the cone trace runs with: `cone` tracing only the terms, the specular cone and
/// the emission that `needs` reads.
ConeTraceOptions traceOptions(const FrameNeeds& needs, const ConeTraceOptions& cone);

/// Records the trace's stages in `plan`, in the order they run: its terms and shadow sources,
/// the G-buffer, the trace and the indirect filter. `requested` is the options' cone, `trace`
/// traceOptions() of it; `filtered`: the indirect filter runs (IndirectFilterStage::needed).
void planTraceStages(const FrameNeeds& needs, const ConeTraceOptions& requested,
                     const ConeTraceOptions& trace, const Scene& scene, bool filtered,
                     StagePlan& plan);

/// What the radiance holds after a frame's light stages ran `relight`.
void noteRelight(RadianceState& radiance, const RelightPlan& relight, const Scene& scene,
                 const RenderOptions& options, const FrameVolume& volume);

}  // namespace svogi
