#include "core/scene/scene_lighting.hpp"

#include "core/error.hpp"

#include <cmath>

namespace svogi {

namespace {
float radians(float degrees) {
    return degrees * 0.01745329252f;
}
}  // namespace

Light makeSun(float azimuthDeg, float elevationDeg, float irradiance) {
    SVOGI_CHECK(
        std::isfinite(azimuthDeg) && std::isfinite(elevationDeg) && std::isfinite(irradiance),
        "sun: azimuth {}, elevation {} and irradiance {} must be finite", azimuthDeg, elevationDeg,
        irradiance);
    SVOGI_CHECK(elevationDeg >= -90.0f && elevationDeg <= 90.0f,
                "sun: elevation {} degrees is outside [-90, 90]", elevationDeg);
    SVOGI_CHECK(irradiance >= 0.0f, "sun: irradiance {} is negative", irradiance);
    const float az = radians(azimuthDeg), el = radians(elevationDeg);
    // Towards the sun; the light travels the other way.
    const glm::vec3 towardsSun(std::sin(az) * std::cos(el), std::sin(el),
                               std::cos(az) * std::cos(el));
    Light sun;
    sun.name = "sun";
    sun.type = LightType::Directional;
    sun.intensity = irradiance;
    sun.direction = -glm::normalize(towardsSun);
    return sun;
}

Light makePointLight(const glm::vec3& position, float intensity, float radius) {
    SVOGI_CHECK(std::isfinite(position.x) && std::isfinite(position.y) &&
                    std::isfinite(position.z) && std::isfinite(intensity) && std::isfinite(radius),
                "point light: position ({}, {}, {}), intensity {} and radius {} must be finite",
                position.x, position.y, position.z, intensity, radius);
    SVOGI_CHECK(intensity >= 0.0f, "point light: intensity {} is negative", intensity);
    SVOGI_CHECK(radius >= 0.0f, "point light: radius {} is negative", radius);
    Light light;
    light.name = "point";
    light.type = LightType::Point;
    light.position = position;
    light.intensity = intensity;
    light.radius = radius;
    return light;
}

Light makeDefaultSun() {
    Light sun =
        makeSun(DefaultSun::kAzimuthDeg, DefaultSun::kElevationDeg, DefaultSun::kIrradiance);
    sun.name = "default sun";
    return sun;
}

bool hasEmissiveMaterial(const Scene& scene) {
    for (const Material& m : scene.materials)
        if (m.isEmissive())
            return true;
    return false;
}

bool hasVoxelEmission(const Scene& scene) {
    for (const Material& m : scene.materials)
        if (glm::any(glm::greaterThan(m.voxelEmission(), glm::vec3(0.0f))))
            return true;
    return false;
}

bool hasLightSource(const Scene& scene) {
    return !scene.lights.empty() || hasEmissiveMaterial(scene);
}

}  // namespace svogi
