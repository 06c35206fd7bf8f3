// The black-frame rule (core/compare/black_frame.hpp): black is below what an 8-bit sRGB image
// shows, and the warning tells "no surface in view" from "surfaces in view but unlit".
#include "core/compare/black_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace svogi;

namespace {

FrameView cornellView(glm::vec3 camera = {0.278f, 0.273f, -0.8f}) {
    FrameView view;
    view.cameraPosition = camera;
    view.sceneBounds.expand(glm::vec3(0.0f));
    view.sceneBounds.expand(glm::vec3(0.556f, 0.549f, 0.559f));
    return view;
}

}  // namespace

TEST(BlackFrame, TheThresholdIsHalfTheFirstStepOfAn8BitSrgbImage) {
    // An sRGB encoding of the threshold rounds to 0.5 of 255: below it every pixel writes 0.
    EXPECT_NEAR(linearToSrgb(blackFrameThreshold()) * 255.0f, 0.5f, 1e-3f);
    EXPECT_LT(std::lround(linearToSrgb(0.99f * blackFrameThreshold()) * 255.0f), 1);
}

TEST(BlackFrame, PeakIsTheBrightestChannelAndIgnoresAlpha) {
    Image image(3, 2, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    image.at(2, 1) = glm::vec4(0.0f, 0.25f, 0.0f, 1.0f);
    EXPECT_FLOAT_EQ(peakValue(image), 0.25f);
    EXPECT_FLOAT_EQ(peakValue(Image(2, 2, glm::vec4(0.0f, 0.0f, 0.0f, 7.0f))), 0.0f);
}

TEST(BlackFrame, ABrightFrameHasNoWarning) {
    const BlackFrameCheck check = checkBlackFrame(0.2f, std::nullopt, cornellView());
    EXPECT_FALSE(check.black);
    EXPECT_TRUE(check.warning.empty());
    EXPECT_FALSE(check.toJson().contains("warning"));
}

TEST(BlackFrame, NoSurfaceInViewNamesTheCameraAndTheScene) {
    const BlackFrameCheck check = checkBlackFrame(0.0f, 0.0, cornellView());
    EXPECT_TRUE(check.black);
    EXPECT_NE(check.warning.find("no surface in view"), std::string::npos) << check.warning;
    EXPECT_NE(check.warning.find("(0.278, 0.273, -0.8)"), std::string::npos) << check.warning;
    EXPECT_EQ(check.toJson()["surface_coverage"], 0.0);
}

TEST(BlackFrame, SurfacesInViewButUnlitSayHowMuchIsSeen) {
    const BlackFrameCheck check = checkBlackFrame(1e-6f, 0.5, cornellView());
    EXPECT_TRUE(check.black);
    EXPECT_NE(check.warning.find("50.0% of the view but none is lit"), std::string::npos)
        << check.warning;
    // The camera is outside the box: nothing about being inside a mesh.
    EXPECT_EQ(check.warning.find("inside"), std::string::npos) << check.warning;
    const BlackFrameCheck inside =
        checkBlackFrame(0.0f, 1.0, cornellView(glm::vec3(0.2f, 0.2f, 0.2f)));
    EXPECT_NE(inside.warning.find("inside the scene's bounds"), std::string::npos)
        << inside.warning;
}

TEST(BlackFrame, NoLightSourceIsTheCauseWhenSurfacesAreSeen) {
    FrameView view = cornellView();
    view.sceneHasLightSource = false;
    const BlackFrameCheck check = checkBlackFrame(0.0f, 0.8, view);
    EXPECT_NE(check.warning.find("no light source"), std::string::npos) << check.warning;
}
