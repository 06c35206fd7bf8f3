// The binary's headless context: OpenGL 4.5 core, a debug context, named by its renderer.
#include "gpu/platform/context.hpp"
#include "core/error.hpp"
#include "gpu/platform/gl.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace svogi {
namespace {

std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "";
}

TEST(GpuContext, IsOpenGl45Core) {
    GLint major = 0;
    GLint minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 45) << glString(GL_VERSION);
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
    EXPECT_EQ(profile & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT, 0);
    EXPECT_FALSE(glString(GL_RENDERER).empty());
    EXPECT_FALSE(glString(GL_VENDOR).empty());
}

TEST(GpuContext, IsDebugContextAsAskedFor) {
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    EXPECT_NE(flags & GL_CONTEXT_FLAG_DEBUG_BIT, 0);
    EXPECT_TRUE(glIsEnabled(GL_DEBUG_OUTPUT));
    EXPECT_TRUE(glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));
}

TEST(GpuContext, HeadlessEglBackendIsDescribed) {
    GpuContext& context = test::glContext();
    EXPECT_TRUE(context.isHeadless());
    EXPECT_FALSE(context.shouldClose());
    EXPECT_EQ(context.nativeWindow(), nullptr);
    const ContextBackend& backend = context.backend();
    EXPECT_EQ(backend.api, "EGL");
    EXPECT_TRUE(backend.platform == "surfaceless" || backend.platform == "device" ||
                backend.platform == "default")
        << backend.platform;
    EXPECT_FALSE(backend.vendor.empty());
}

TEST(GpuContext, RejectsAVersionTheDriverDoesNotHave) {
    // No driver offers OpenGL 9.9: the Error must say what was asked for.
    ContextOptions options;
    options.major = 9;
    options.minor = 9;
    // Only the platform the binary's context came from: others may print noise or be absent.
    const std::string platform = test::glContext().backend().platform;
    ::setenv("SVOGI_EGL_PLATFORM", platform.c_str(), 1);
    try {
        auto context = createHeadlessContext(options);
        FAIL() << "made an OpenGL 9.9 context";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("9.9"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(platform), std::string::npos) << e.what();
    }
    ::unsetenv("SVOGI_EGL_PLATFORM");
    // The failed attempt must leave the binary's context current and working.
    EXPECT_NE(glGetString(GL_VERSION), nullptr);
}

}  // namespace
}  // namespace svogi
