// Device info: the limits OpenGL 4.5 guarantees, the strings, and the JSON form.
#include "gpu/platform/device_info.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace svogi {
namespace {

TEST(DeviceInfo, MeetsOpenGl45Minimums) {
    const DeviceInfo info = queryDeviceInfo(test::glContext());
    EXPECT_FALSE(info.renderer.empty());
    EXPECT_GE(info.major * 10 + info.minor, 45);
    EXPECT_EQ(info.profile, "core");
    EXPECT_TRUE(info.debugContext);
    // Minimums from the OpenGL 4.5 core specification, table 23.
    EXPECT_GE(info.max3DTextureSize, 2048);
    EXPECT_GE(info.maxTextureSize, 16384);
    for (int i = 0; i < 3; ++i) {
        EXPECT_GE(info.maxComputeWorkGroupCount[std::size_t(i)], 65535);
    }
    EXPECT_GE(info.maxComputeWorkGroupSize[0], 1024);
    EXPECT_GE(info.maxComputeWorkGroupSize[2], 64);
    EXPECT_GE(info.maxComputeWorkGroupInvocations, 1024);
    EXPECT_GE(info.maxShaderStorageBlockSize, std::int64_t(1) << 27);
    EXPECT_GE(info.maxSamples, 4);
    EXPECT_GT(info.extensionCount, 0);
    EXPECT_EQ(info.allExtensions.size(), std::size_t(info.extensionCount));
    EXPECT_TRUE(info.extensions.at("GL_KHR_debug"));
    EXPECT_EQ(info.extensions.size(), trackedExtensions().size());
}

TEST(DeviceInfo, JsonAndTextCarryTheDevice) {
    const DeviceInfo info = queryDeviceInfo(test::glContext());
    const nlohmann::json json = toJson(info);
    EXPECT_EQ(json["renderer"], info.renderer);
    EXPECT_EQ(json["profile"], "core");
    EXPECT_EQ(json["limits"]["max_3d_texture_size"], info.max3DTextureSize);
    EXPECT_EQ(json["limits"]["max_compute_work_group_count"].size(), 3u);
    EXPECT_EQ(json["window_system"]["api"], "EGL");
    EXPECT_EQ(json["window_system"]["platform"], info.backend.platform);
    EXPECT_TRUE(json["extensions"]["GL_KHR_debug"].get<bool>());
    const std::string text = toText(info);
    EXPECT_NE(text.find(info.renderer), std::string::npos);
    EXPECT_NE(text.find("GL_NV_conservative_raster"), std::string::npos);
}

}  // namespace
}  // namespace svogi
