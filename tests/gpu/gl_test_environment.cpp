// main() of svogi_gpu_tests: one headless context for the binary, and a listener that fails a
// test on any GL error reported while it ran, and on any uniform set by a name no stage
// declares or read but never set.
#include "tests/gpu/gl_test_environment.hpp"

#include "gpu/platform/debug_output.hpp"
#include "gpu/platform/gl.hpp"
#include "gpu/platform/shader_program.hpp"

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace svogi::test {

namespace {

std::unique_ptr<GpuContext>& contextSlot() {
    static std::unique_ptr<GpuContext> context;
    return context;
}

class GlEnvironment : public ::testing::Environment {
  public:
    void SetUp() override {
        // A uniform set under a name no stage declares, or read but never set, fails the test
        // as a GL error does (gpu/platform/shader_program.hpp).
        enableUniformChecks(true);
        try {
            contextSlot() = createHeadlessContext(ContextOptions{});
        } catch (const std::exception& e) {
            // A fatal failure here skips every test, with the reason printed once.
            FAIL() << "cannot create the headless OpenGL context: " << e.what();
        }
    }
    void TearDown() override { contextSlot().reset(); }
};

/// Fails the test that just ended when GL reported errors during it. OnTestEnd runs in
/// reverse order of registration, so this one runs before the result printer and the failure
/// is printed under the right test.
class GlErrorListener : public ::testing::EmptyTestEventListener {
  public:
    void OnTestStart(const ::testing::TestInfo& /*info*/) override {
        if (contextSlot()) {
            forgetGlErrors();
        }
        resetUniformProblemStats();
    }
    void OnTestEnd(const ::testing::TestInfo& /*info*/) override {
        if (!contextSlot()) {
            return;
        }
        const DebugOutputStats stats = debugOutputStats();
        std::string leftover;
        for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
            leftover += (leftover.empty() ? "" : ", ") + glErrorName(error);
        }
        if (stats.errors > 0) {
            ADD_FAILURE() << stats.errors
                          << " GL debug error(s) during this test; the last: " << stats.lastError;
        }
        if (!leftover.empty()) {
            ADD_FAILURE() << "glGetError() after the test: " << leftover;
        }
        if (const UniformProblemStats uniforms = uniformProblemStats(); uniforms.problems > 0) {
            ADD_FAILURE() << uniforms.problems
                          << " uniform problem(s) during this test; the last: " << uniforms.last;
        }
        resetUniformProblemStats();
        resetDebugOutputStats();
    }
};

}  // namespace

GpuContext& glContext() {
    if (!contextSlot()) {
        throw std::runtime_error("no GL context: the test environment failed to make one");
    }
    return *contextSlot();
}

void forgetGlErrors() {
    while (glGetError() != GL_NO_ERROR) {
    }
    resetDebugOutputStats();
}

}  // namespace svogi::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // GL errors are logged at error level; SVOGI_LOG_LEVEL=debug shows all GL messages.
    const char* level = std::getenv("SVOGI_LOG_LEVEL");
    spdlog::set_level(level ? spdlog::level::from_str(level) : spdlog::level::warn);
    ::testing::AddGlobalTestEnvironment(new svogi::test::GlEnvironment);
    ::testing::UnitTest::GetInstance()->listeners().Append(new svogi::test::GlErrorListener);
    return RUN_ALL_TESTS();
}
