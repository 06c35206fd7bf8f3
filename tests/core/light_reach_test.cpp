// The box a light can reach (core/grid/light_reach.hpp) against sampled points: every point that
// the shaders' light model (shaders/include/light_eval.glsl) lights, d < range and, for a spot, an
// angle to the axis below the outer angle, lies in the box, and the box is no larger than those
// points reach.
#include "core/grid/light_reach.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include <random>

using namespace svogi;

namespace {

bool inside(const Bounds3f& b, const glm::vec3& p) {
    return glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max));
}

// light_eval.glsl's factors that make the irradiance exactly 0: the range window
// saturate(1 - (d/range)^4)^2 and the spot's saturate((cos - cos outer) / ...).
bool lit(const Light& light, const glm::vec3& p) {
    const glm::vec3 v = p - light.position;
    const float d2 = glm::dot(v, v);
    const float q = d2 / (light.range * light.range);
    if (1.0f - q * q <= 0.0f)
        return false;
    if (light.type == LightType::Spot) {
        const float cosAxis = glm::dot(light.direction, v / std::sqrt(d2));
        return cosAxis > std::cos(light.outerConeAngle);
    }
    return true;
}

void checkAgainstSamples(const Light& light) {
    const std::optional<Bounds3f> box = lightReachBox(light);
    ASSERT_TRUE(box.has_value());
    std::mt19937 rng(7);
    // Sound: every lit point of a cube around the reach lies in the box.
    // (Failures are counted and reported once: a gtest assertion per sample made this test
    // take 21 s in the sanitized debug build.)
    std::uniform_real_distribution<float> u(-1.2f, 1.2f);
    int outside = 0;
    glm::vec3 firstOutside(0.0f);
    const auto check = [&](const glm::vec3& p) {
        if (!inside(*box, p) && outside++ == 0)
            firstOutside = p;
    };
    for (int i = 0; i < 50000; ++i) {
        const glm::vec3 p = light.position + light.range * glm::vec3(u(rng), u(rng), u(rng));
        if (lit(light, p))
            check(p);
    }
    // Tight: lit points along the reach's boundary (directions drawn inside the cone, half of
    // them at the range) come within 2% of the range of every face of the box.
    std::uniform_real_distribution<float> r01(0.0f, 1.0f);
    const float cosOuter = light.type == LightType::Spot ? std::cos(light.outerConeAngle) : -1.0f;
    glm::vec3 axis = light.type == LightType::Spot ? light.direction : glm::vec3(0, 0, 1);
    const glm::vec3 t = glm::normalize(
        glm::cross(axis, std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    const glm::vec3 b = glm::cross(axis, t);
    Bounds3f reached;
    int litCount = 0;
    while (litCount < 8000) {
        const float cosTheta = 1.0f - r01(rng) * (1.0f - cosOuter);
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const float phi = 2.0f * glm::pi<float>() * r01(rng);
        const glm::vec3 d = cosTheta * axis + sinTheta * (std::cos(phi) * t + std::sin(phi) * b);
        const float r = light.range * (r01(rng) < 0.5f ? 0.9999f : r01(rng));
        const glm::vec3 p = light.position + r * d;
        if (!lit(light, p))
            continue;
        ++litCount;
        reached.expand(p);
        check(p);
    }
    EXPECT_EQ(outside, 0) << "lit points outside the box, the first at " << firstOutside.x << " "
                          << firstOutside.y << " " << firstOutside.z;
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(box->min[a], reached.min[a], 0.02f * light.range) << a;
        EXPECT_NEAR(box->max[a], reached.max[a], 0.02f * light.range) << a;
    }
}

}  // namespace

TEST(LightReach, ARangedPointLightReachesItsSphere) {
    Light l{.name = "p", .type = LightType::Point, .position = {1, 2, 3}, .range = 0.5f};
    checkAgainstSamples(l);
}

TEST(LightReach, ARangedSpotReachesItsCappedCone) {
    for (const glm::vec3 axis : {glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1, -2, 0.5f)),
                                 glm::normalize(glm::vec3(-1, 0.2f, 1))})
        for (const float outerDeg : {10.0f, 35.0f, 60.0f, 90.0f}) {
            SCOPED_TRACE(outerDeg);
            Light l{.name = "s",
                    .type = LightType::Spot,
                    .position = {0.2f, 0.3f, -0.4f},
                    .direction = axis,
                    .range = 0.7f,
                    .outerConeAngle = glm::radians(outerDeg)};
            checkAgainstSamples(l);
        }
}

TEST(LightReach, LightsWithoutARangeReachEverywhere) {
    EXPECT_FALSE(lightReachBox(Light{.name = "l", .type = LightType::Point}).has_value());
    EXPECT_FALSE(lightReachBox(Light{.name = "l", .type = LightType::Spot}).has_value());
    EXPECT_FALSE(lightReachBox(Light{.name = "l", .type = LightType::Directional, .range = 1.0f})
                     .has_value());
    EXPECT_FALSE(
        lightReachBox(Light{.name = "l", .type = LightType::Point, .range = INFINITY}).has_value());
}

TEST(LightReach, TheChangedRegionIsTheUnionOfTheChangedLightsBeforeAndAfter) {
    const Light fixed{.name = "everywhere", .type = LightType::Point};
    const Light ranged{.name = "r", .type = LightType::Point, .position = {0, 0, 0}, .range = 1};
    std::vector<Light> before = {fixed, ranged};
    std::vector<Light> after = before;
    const std::optional<Bounds3f> none = changedLightRegion(before, after);
    ASSERT_TRUE(none.has_value());
    EXPECT_TRUE(none->isEmpty());

    after[1].position = {3, 0, 0};
    const std::optional<Bounds3f> moved = changedLightRegion(before, after);
    ASSERT_TRUE(moved.has_value());
    EXPECT_NEAR(moved->min.x, -1.0f, 1e-5f);
    EXPECT_NEAR(moved->max.x, 4.0f, 1e-5f);
    EXPECT_NEAR(moved->max.y, 1.0f, 1e-5f);

    after = before;
    after[1].intensity = 2.0f;  // any field: the same box
    EXPECT_NEAR(changedLightRegion(before, after)->max.x, 1.0f, 1e-5f);

    after = before;
    after[0].intensity = 2.0f;  // the unbounded light
    EXPECT_FALSE(changedLightRegion(before, after).has_value());
    after = before;
    after.pop_back();  // a light removed
    EXPECT_FALSE(changedLightRegion(before, after).has_value());
}
