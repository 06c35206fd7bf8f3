// The GL-error detection that every GPU test relies on: a provoked error is counted, named,
// and cleared by a reset.
#include "gpu/platform/debug_output.hpp"
#include "gpu/platform/gl.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

namespace svogi {
namespace {

constexpr GLenum kInvalidTarget = 0xDEAD;  // Not a buffer binding target.

/// Keeps an expected error out of the test log (the assertions still print its text).
class QuietLog {
  public:
    QuietLog() : m_level(spdlog::get_level()) { spdlog::set_level(spdlog::level::off); }
    ~QuietLog() { spdlog::set_level(m_level); }
    QuietLog(const QuietLog&) = delete;
    QuietLog& operator=(const QuietLog&) = delete;

  private:
    spdlog::level::level_enum m_level;
};

TEST(DebugOutput, CountsAProvokedError) {
    const QuietLog quiet;
    ASSERT_EQ(debugErrorCount(), 0u);
    glBindBuffer(kInvalidTarget, 0);
    EXPECT_EQ(debugErrorCount(), 1u);
    EXPECT_NE(lastDebugError().find("error"), std::string::npos) << lastDebugError();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glBindBuffer(kInvalidTarget, 0);
    EXPECT_EQ(debugOutputStats().errors, 2u);
    test::forgetGlErrors();
    EXPECT_EQ(debugErrorCount(), 0u);
    EXPECT_TRUE(lastDebugError().empty());
}

TEST(DebugOutput, ValidCallsAreNotCounted) {
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glNamedBufferStorage(buffer, 64, nullptr, 0);
    glDeleteBuffers(1, &buffer);
    EXPECT_EQ(debugErrorCount(), 0u) << lastDebugError();
}

TEST(DebugOutput, ApplicationMessagesAreNotErrors) {
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1,
                         GL_DEBUG_SEVERITY_NOTIFICATION, -1, "svogi test marker");
    { ScopedDebugGroup group("svogi test group"); }
    const DebugOutputStats stats = debugOutputStats();
    EXPECT_GE(stats.messages, 1u);  // The marker came through the callback...
    EXPECT_EQ(stats.errors, 0u);    // ...and was not counted as an error.
}

TEST(DebugOutput, NamesGlErrors) {
    EXPECT_EQ(glErrorName(GL_INVALID_ENUM), "GL_INVALID_ENUM");
    EXPECT_EQ(glErrorName(GL_OUT_OF_MEMORY), "GL_OUT_OF_MEMORY");
}

}  // namespace
}  // namespace svogi
