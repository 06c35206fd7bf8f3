#include "gpu/frame/shadow_map_schedule.hpp"

#include "core/stage_names.hpp"
#include "gpu/frame/frame_plan.hpp"

#include <fmt/format.h>

#include <span>

namespace svogi {

void ShadowMapSchedule::run(const FrameNeeds& needs, const Scene& scene,
                            const ConeTraceOptions& cone, bool partial, const GpuScene& gpuScene,
                            StagePlan& plan, GpuTimer* timer) {
    if (!needs.shadowMaps || !m_stale) {
        plan.decide(stage::kShadowMaps, false, shadowMapsIdleReason(needs, scene, cone));
        return;
    }
    // Over unchanged geometry, only the lights that differ from those of the maps draw theirs.
    const bool onlyChanged = partial && !m_geometryChanged;
    m_maps.run(scene.lights, scene.bounds(), gpuScene, timer,
               onlyChanged ? std::span<const Light>(m_drawnLights) : std::span<const Light>());
    const int drawn = m_maps.renderedLightCount();
    const int total = static_cast<int>(scene.lights.size());
    plan.decide(stage::kShadowMaps, true, {},
                drawn < total
                    ? fmt::format("{} of {} lights' maps: the others did not change", drawn, total)
                    : std::string());
    m_drawnLights = scene.lights;
    m_stale = m_geometryChanged = false;
}

}  // namespace svogi
