#pragma once
// When the renderer's shadow maps are drawn (docs/stage_plan.md): only when a light's shadows
// are read (FrameNeeds::shadowMaps) and a light or the geometry changed since they were drawn;
// over unchanged geometry only the maps of the lights that changed. The volumes' injection and
// the cone trace read the maps only while they are current.

#include "core/scene/scene.hpp"
#include "gpu/frame/frame_needs.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/volume/stage_plan.hpp"

#include <vector>

namespace svogi {

class ShadowMapSchedule {
  public:
    explicit ShadowMapSchedule(const ShadowMapOptions& options) : m_maps(options) {}

    /// A light moved or changed: the next run draws the maps of the lights that differ.
    void markLightsChanged() { m_stale = true; }
    /// The geometry changed: the next run draws every map.
    void markGeometryChanged() { m_stale = m_geometryChanged = true; }

    /// Draws the maps the frame needs, recording the decision in `plan`; `partial` (a plan
    /// that skips what is not needed) lets unchanged geometry keep the maps of unchanged lights.
    void run(const FrameNeeds& needs, const Scene& scene, const ConeTraceOptions& cone,
             bool partial, const GpuScene& gpuScene, StagePlan& plan, GpuTimer* timer);

    /// The maps were drawn for the scene's lights and geometry as they are now.
    bool current() const { return !m_stale; }
    /// The maps when they are current and hold a light, else null: what the injection and the
    /// shading read the lights from (otherwise the lights are unshadowed).
    const ShadowMapStage* currentMaps() const {
        return current() && !m_maps.lights().empty() ? &m_maps : nullptr;
    }
    const ShadowMapStage& maps() const { return m_maps; }

  private:
    ShadowMapStage m_maps;
    bool m_stale = true;
    bool m_geometryChanged = true;
    std::vector<Light> m_drawnLights;  // the lights the maps were drawn for
};

}  // namespace svogi
