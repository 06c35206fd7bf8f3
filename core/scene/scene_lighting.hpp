#pragma once
// Light added from the command line, for scenes that bring none or not the one wanted
// (Sponza has no lights and no emissive material). Units as core/scene/scene.hpp: a sun's
// irradiance in lux used as W/m^2, a point light's intensity in candela used as W/sr.

#include "core/scene/scene.hpp"

#include <glm/glm.hpp>

namespace svogi {

/// A sun: a directional light coming from azimuth `azimuthDeg` (degrees from +z towards +x,
/// about the y axis) and `elevationDeg` above the horizontal xz plane, giving `irradiance` on a
/// surface facing it. Throws svogi::Error for a non-finite value, an elevation outside
/// [-90, 90] or a negative irradiance.
Light makeSun(float azimuthDeg, float elevationDeg, float irradiance);

/// A white point light at `position` with `intensity` (W/sr); a radius > 0 makes it a sphere
/// light (soft shadows). Throws svogi::Error for non-finite values or negative intensity or
/// radius.
Light makePointLight(const glm::vec3& position, float intensity, float radius = 0.0f);

/// The sun a scene without any light source gets unless the user says otherwise: high enough
/// to reach the floor of a courtyard (Sponza's atrium), turned off the axes so that walls
/// aligned with them cast shadows, and bright enough that a white floor facing it is near 1.
struct DefaultSun {
    static constexpr float kAzimuthDeg = 60.0f;
    static constexpr float kElevationDeg = 70.0f;
    static constexpr float kIrradiance = 3.0f;
};
Light makeDefaultSun();

/// Whether a material of the scene emits light (seen by the camera).
bool hasEmissiveMaterial(const Scene& scene);
/// Whether the scene's voxels carry emission: a material emits and is not a light's own surface
/// (Material::isLightSurface).
bool hasVoxelEmission(const Scene& scene);

/// Whether anything in the scene emits light: a light, or an emissive material. Without
/// either, every lit view of the scene is black.
bool hasLightSource(const Scene& scene);

}  // namespace svogi
