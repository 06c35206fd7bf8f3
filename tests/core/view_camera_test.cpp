// The viewer's orbit and fly camera against plain geometry: what each move must keep fixed, and,
// from the built-in Cornell box's camera (whose target is 1 mm ahead of its eye), that orbit and
// dolly about a pivot in the scene move the image as a turntable and a zoom do.
#include "core/viewer/view_camera.hpp"
#include "core/error.hpp"
#include "core/scene/cornell_box.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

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

// Where `p` lands in the image of `c` (normalized device coordinates: x right, y up).
glm::vec2 project(const Camera& c, const glm::vec3& p) {
    const glm::mat4 view = glm::lookAt(c.position, c.target, c.up);
    const glm::vec4 clip =
        glm::perspective(c.yfov, 1.0f, 0.01f, 100.0f) * view * glm::vec4(p, 1.0f);
    return glm::vec2(clip) / clip.w;
}

// `p` turned by `deg` about the vertical line through `centre` (right-handed about +y).
glm::vec3 turnedAboutY(const glm::vec3& p, const glm::vec3& centre, float deg) {
    const float a = glm::radians(deg);
    const glm::vec3 d = p - centre;
    return centre + glm::vec3(d.x * std::cos(a) + d.z * std::sin(a), d.y,
                              -d.x * std::sin(a) + d.z * std::cos(a));
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

TEST(ViewCamera, OrbitKeepsThePivotAndTheDistance) {
    ViewCamera v(start());
    const glm::vec3 pivot = start().target;
    const float r = glm::length(start().position - pivot);
    for (int i = 0; i < 36; ++i) {
        v.orbit(10.0f, 0.0f, pivot);
        // The pivot, on the view axis at the start, stays there.
        EXPECT_GT(glm::dot(v.forward(), glm::normalize(pivot - v.camera().position)), 1.0f - 1e-6f);
    }
    EXPECT_NEAR(glm::length(v.camera().position - pivot), r, 1e-4f);
    // A full turn about +y comes back to the start.
    EXPECT_NEAR(glm::length(v.camera().position - start().position), 0.0f, 1e-3f);
    EXPECT_FLOAT_EQ(v.camera().yfov, 0.7f);
}

TEST(ViewCamera, ElevationStopsShortOfThePole) {
    ViewCamera v(start());
    v.orbit(0.0f, 500.0f, start().target);
    const glm::vec3 d = glm::normalize(v.camera().position - start().target);
    EXPECT_NEAR(d.y, std::sin(glm::radians(89.0f)), 1e-4f);
    v.orbit(0.0f, -1000.0f, start().target);
    EXPECT_NEAR(glm::normalize(v.camera().position - start().target).y,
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
    EXPECT_NEAR(glm::length(v.forward() - forward), 0.0f, 1e-6f);
    v.move(0.3f, 0.4f, 0.0f);  // right and up are perpendicular unit axes
    EXPECT_NEAR(glm::length(v.camera().position - (start().position + forward)), 0.5f, 1e-5f);
    EXPECT_NEAR(glm::dot(v.camera().position - (start().position + forward), forward), 0.0f, 1e-5f);
}

TEST(ViewCamera, DollyScalesTheDistanceToThePivotAndResetReturns) {
    ViewCamera v(start());
    const glm::vec3 pivot = start().target;
    const float r = glm::length(start().position - pivot);
    v.dolly(0.5f, pivot);
    EXPECT_NEAR(glm::length(v.camera().position - pivot), 0.5f * r, 1e-5f);
    EXPECT_THROW(v.dolly(0.0f, pivot), Error);
    v.orbit(12.0f, 3.0f, pivot);
    v.reset();
    EXPECT_EQ(v.camera().position, start().position);
    EXPECT_NEAR(glm::length(v.forward() - glm::normalize(start().target - start().position)), 0.0f,
                1e-6f);
}

// Left drag to the right is orbit(-0.3 dx, 0): the camera turns about the pivot by -az, which in
// its image is the scene turning by +az about the pivot's vertical line. So a point near the
// pivot lands where the start camera sees that point turned by +az, the near side moving with
// the drag (right), the far side against it, and the pivot stays at its point of the image.
TEST(ViewCamera, OrbitFromTheCornellCameraTurnsTheSceneAboutItsCentre) {
    const Scene cornell = makeCornellBox();
    const Camera& startCamera = cornell.cameras.at(0);
    ASSERT_LT(glm::length(startCamera.target - startCamera.position), 2e-3f);  // the case
    ViewCamera v(startCamera);
    const glm::vec3 pivot = cornell.bounds().center();
    const glm::vec2 pivotBefore = project(v.camera(), pivot);
    const glm::vec3 nearSide = pivot + glm::vec3(0.0f, 0.0f, -0.05f);  // towards the camera
    const glm::vec3 farSide = pivot + glm::vec3(0.0f, 0.0f, 0.05f);
    const glm::vec2 nearBefore = project(v.camera(), nearSide);
    const glm::vec2 farBefore = project(v.camera(), farSide);

    v.orbit(-5.0f, 0.0f, pivot);  // a drag of about 17 pixels to the right
    const glm::vec2 pivotAfter = project(v.camera(), pivot);
    EXPECT_NEAR(pivotAfter.x, pivotBefore.x, 1e-5f);
    EXPECT_NEAR(pivotAfter.y, pivotBefore.y, 1e-5f);
    const glm::vec2 nearAfter = project(v.camera(), nearSide);
    const glm::vec2 farAfter = project(v.camera(), farSide);
    EXPECT_GT(nearAfter.x, nearBefore.x + 0.005f) << "the near side follows the drag";
    EXPECT_LT(farAfter.x, farBefore.x - 0.005f) << "the far side moves against it";
    for (const glm::vec3& p : {nearSide, farSide}) {
        const glm::vec2 expected = project(startCamera, turnedAboutY(p, pivot, 5.0f));
        EXPECT_NEAR(project(v.camera(), p).x, expected.x, 1e-4f);
        EXPECT_NEAR(project(v.camera(), p).y, expected.y, 1e-4f);
    }

    // A drag down (orbit(0, +el)) lifts the eye: the near side sinks in the image, the pivot
    // stays.
    ViewCamera lifted(startCamera);
    lifted.orbit(0.0f, 5.0f, pivot);
    EXPECT_NEAR(project(lifted.camera(), pivot).y, pivotBefore.y, 1e-5f);
    EXPECT_LT(project(lifted.camera(), nearSide).y, nearBefore.y - 0.005f);
    EXPECT_GT(lifted.camera().position.y, startCamera.position.y + 0.05f);
}

// The wheel's dolly from the Cornell camera: the eye goes to the factor times its distance from
// the pivot (not from the target 1 mm ahead, where it changed nothing).
TEST(ViewCamera, DollyFromTheCornellCameraScalesTheDistanceToThePivot) {
    const Scene cornell = makeCornellBox();
    const Camera& startCamera = cornell.cameras.at(0);
    ViewCamera v(startCamera);
    const Bounds3f bounds = cornell.bounds();
    // Without a surface under the cursor: the view ray's point nearest the box's centre; the
    // camera looks along +z from the middle of the open side.
    const glm::vec3 pivot = v.defaultPivot(bounds);
    EXPECT_NEAR(pivot.x, startCamera.position.x, 1e-5f);
    EXPECT_NEAR(pivot.y, startCamera.position.y, 1e-5f);
    EXPECT_NEAR(pivot.z, bounds.center().z, 1e-5f);
    const float before = glm::length(startCamera.position - pivot);
    EXPECT_GT(before, 1.0f);
    const glm::vec2 pivotOnScreen = project(v.camera(), pivot);
    v.dolly(std::pow(0.9f, 3.0f), pivot);  // three clicks of the wheel
    EXPECT_NEAR(glm::length(v.camera().position - pivot), 0.729f * before, 1e-5f);
    EXPECT_NEAR(glm::length(project(v.camera(), pivot) - pivotOnScreen), 0.0f, 1e-5f);
    // A pivot off the axis (a surface under the cursor) stays at its point of the image too.
    const glm::vec3 corner = bounds.min + glm::vec3(0.1f, 0.1f, 0.5f);
    const glm::vec2 cornerOnScreen = project(v.camera(), corner);
    const float toCorner = glm::length(v.camera().position - corner);
    v.dolly(0.5f, corner);
    EXPECT_NEAR(glm::length(v.camera().position - corner), 0.5f * toCorner, 1e-5f);
    EXPECT_NEAR(glm::length(project(v.camera(), corner) - cornerOnScreen), 0.0f, 1e-4f);
    // Never through the pivot: the near plane is the closest.
    for (int i = 0; i < 200; ++i)
        v.dolly(0.5f, corner);
    EXPECT_NEAR(glm::length(v.camera().position - corner), startCamera.znear, 1e-6f);
}

// A view straight down (a scene camera with +y up, or a glTF camera with its own up) has a
// finite orthonormal basis, as `svogi render --eye/--target` gives it (core/scene/camera_up.hpp),
// and orbiting off the pole turns the image continuously.
TEST(ViewCamera, AViewStraightDownHasAFiniteOrthonormalBasis) {
    Camera down;
    down.position = {0.0f, 2.0f, 0.0f};
    down.target = {0.0f, 0.0f, 0.0f};
    down.up = {0.0f, 1.0f, 0.0f};  // parallel to the view: unusable as it is
    Camera gltfDown = down;
    gltfDown.up = {-1.0f, 0.0f, 0.0f};
    for (const Camera& c : {down, gltfDown}) {
        ViewCamera v(c);
        const glm::vec3 pivot(0.0f);
        auto expectBasis = [&](const char* what) {
            const glm::vec3 f = v.forward();
            const glm::vec3 up = v.camera().up;
            ASSERT_TRUE(finite(f) && finite(up)) << what;
            const glm::vec3 right = glm::cross(f, up);
            ASSERT_GT(glm::length(right), 0.04f) << what;
            const glm::vec3 r = glm::normalize(right);
            const glm::vec3 u = glm::cross(r, f);
            EXPECT_NEAR(glm::length(u), 1.0f, 1e-5f) << what;
            EXPECT_NEAR(glm::dot(r, f), 0.0f, 1e-5f) << what;
            EXPECT_NEAR(glm::dot(u, f), 0.0f, 1e-5f) << what;
            const glm::mat4 view = glm::lookAt(v.camera().position, v.camera().target, up);
            for (int i = 0; i < 4; ++i)
                ASSERT_TRUE(finite(glm::vec3(view[i]))) << what;
        };
        expectBasis("start");
        if (c.up.x != 0.0f) {
            EXPECT_EQ(v.camera().up, c.up) << "the glTF camera's own up orients the image";
        }
        v.orbit(30.0f, 0.0f, pivot);
        expectBasis("turned about the vertical");
        EXPECT_NEAR(v.forward().y, -1.0f, 1e-6f);
        // Off the pole, a degree at a time: the image's right axis never jumps.
        glm::vec3 lastRight = glm::normalize(glm::cross(v.forward(), v.camera().up));
        for (int i = 0; i < 20; ++i) {
            v.orbit(0.0f, -1.0f, pivot);
            expectBasis("leaving the pole");
            const glm::vec3 right = glm::normalize(glm::cross(v.forward(), v.camera().up));
            EXPECT_GT(glm::dot(right, lastRight), 0.999f) << "step " << i;
            lastRight = right;
        }
        EXPECT_NEAR(v.forward().y, -std::cos(glm::radians(20.0f)), 1e-3f);
        v.move(0.1f, 0.1f, 0.1f);
        EXPECT_TRUE(finite(v.camera().position));
    }
}
