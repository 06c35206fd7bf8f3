#pragma once
// The procedural Cornell box: the classic geometry of the Cornell University Program of
// Computer Graphics' measured data set (floor, ceiling, back wall, red left wall, green
// right wall, ceiling light, short and tall blocks; millimetres in the data, metres here),
// the classic camera, and the reflectances and light radiance of Mitsuba 3's cornell-box
// scene, so that a Mitsuba reference of the same scene matches it.

#include "core/scene/scene.hpp"

#include <filesystem>
#include <vector>

namespace svogi {

/// A mesh file placed inside the box: scaled uniformly so its height is `height`, then
/// moved so its bounding box's bottom centre sits at `floorPosition`.
struct CornellInsert {
    std::filesystem::path path;
    glm::vec3 floorPosition{0.278f, 0.0f, 0.2796f};  ///< metres, default: centre of floor
    float height = 0.25f;                            ///< metres
    float rotationY = 0.0f;                          ///< radians about +y, before placing
};

struct CornellBoxOptions {
    bool blocks = true;  ///< the short and the tall block of the classic scene
    std::vector<CornellInsert> inserts;
};

/// Builds the box. The ceiling light is modelled once, as a light: a spot at the centre of the
/// emissive quad (130 x 105 mm), 1 mm below the ceiling, facing down with inner angle 0, outer
/// angle 90 degrees and falloff exponent 1, so that its intensity radiance * area * cos(angle)
/// is the diffuse quad's, with radius sqrt(area / pi) for soft shadows. The quad stays as
/// geometry the camera sees emitting, marked Material::isLightSurface, so its voxels carry no
/// emission and the diffuse cones do not gather the same light again.
Scene makeCornellBox(const CornellBoxOptions& options = {});

/// The Cornell box in which every skip of the renderer's stage plan applies (docs/stage_plan.md,
/// tests/gpu/stage_plan_test.cpp, svogi bench --stage-plan): the tall block is glossy (white,
/// roughness 0.3), so that a specular cone runs, and a second light has a range, a spot of
/// outer angle 35 degrees and 0.2 m of reach at the left of the box (light 1, "ranged_spot"),
/// so that moving it re-injects only the box it reaches. The ceiling light reaches everywhere.
Scene makeStagePlanCornellBox();

}  // namespace svogi
