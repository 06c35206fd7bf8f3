// The viewer's orbit and fly camera against plain geometry: what each move must keep fixed.
#include "core/view_camera.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <cmath>

using namespace svogi;

namespace {

Camera start() {
    Camera c;
    c.position = {1.0f, 2.0f, 5.0f};
    c.target = {0.5f, 1.0f, 0.0f};
    c.yfov = 0.7f;
    return c;
}

float distance(const Camera& c) {
    return glm::length(c.position - c.target);
}

}  // namespace

TEST(ViewCamera, OrbitKeepsTheTargetAndTheDistance) {
    ViewCamera v(start());
    const float r = distance(v.camera());
    for (int i = 0; i < 36; ++i)
        v.orbit(10.0f, 0.0f);
    EXPECT_EQ(v.camera().target, start().target);
    EXPECT_NEAR(distance(v.camera()), r, 1e-4f);
    // A full turn about +y comes back to the start.
    EXPECT_NEAR(glm::length(v.camera().position - start().position), 0.0f, 1e-3f);
    EXPECT_FLOAT_EQ(v.camera().yfov, 0.7f);
}

TEST(ViewCamera, ElevationStopsShortOfThePole) {
    ViewCamera v(start());
    v.orbit(0.0f, 500.0f);
    const glm::vec3 d = glm::normalize(v.camera().position - v.camera().target);
    EXPECT_NEAR(d.y, std::sin(glm::radians(89.0f)), 1e-4f);
    v.orbit(0.0f, -1000.0f);
    EXPECT_NEAR(glm::normalize(v.camera().position - v.camera().target).y,
                -std::sin(glm::radians(89.0f)), 1e-4f);
}

TEST(ViewCamera, LookTurnsAboutTheEye) {
    ViewCamera v(start());
    const float r = distance(v.camera());
    v.look(30.0f, -10.0f);
    EXPECT_EQ(v.camera().position, start().position);
    EXPECT_NEAR(distance(v.camera()), r, 1e-4f);
    const glm::vec3 before = glm::normalize(start().target - start().position);
    const glm::vec3 after = glm::normalize(v.camera().target - v.camera().position);
    EXPECT_GT(glm::dot(before, after), std::cos(glm::radians(35.0f)));
    EXPECT_LT(glm::dot(before, after), std::cos(glm::radians(25.0f)));
}

TEST(ViewCamera, MoveShiftsEyeAndTargetTogether) {
    ViewCamera v(start());
    v.move(0.0f, 0.0f, 1.0f);
    const glm::vec3 forward = glm::normalize(start().target - start().position);
    EXPECT_NEAR(glm::length(v.camera().position - (start().position + forward)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(v.camera().target - (start().target + forward)), 0.0f, 1e-5f);
    v.move(0.3f, 0.4f, 0.0f);  // right and up are perpendicular unit axes
    EXPECT_NEAR(glm::length(v.camera().position - (start().position + forward)), 0.5f, 1e-5f);
    EXPECT_NEAR(glm::dot(v.camera().position - (start().position + forward), forward), 0.0f, 1e-5f);
}

TEST(ViewCamera, DollyScalesTheDistanceAndResetReturns) {
    ViewCamera v(start());
    const float r = distance(v.camera());
    v.dolly(0.5f);
    EXPECT_NEAR(distance(v.camera()), 0.5f * r, 1e-5f);
    EXPECT_THROW(v.dolly(0.0f), Error);
    v.orbit(12.0f, 3.0f);
    v.reset();
    EXPECT_EQ(v.camera().position, start().position);
    EXPECT_EQ(v.camera().target, start().target);
}
