// Storage reach (gpu/platform/storage_reach.hpp): a binding past GL_MAX_SHADER_STORAGE_BLOCK_SIZE
// is allowed exactly where the device addresses it whole. The independent check is a shader
// that reads words past the advertised limit which the host wrote there with
// glNamedBufferSubData (no shader involved): it sees them exactly when the probe says the
// device reaches that far, and otherwise binding the buffer is a clear error.
#include "gpu/platform/storage_reach.hpp"
#include "core/error.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

namespace svogi {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
constexpr std::uint32_t kTailWords = 256;

TEST(StorageReach, UpToTheAdvertisedLimitNeedsNoProbe) {
    test::glContext();
    const std::uint64_t limit = advertisedStorageBlockBytes();
    ASSERT_GE(limit, std::uint64_t{1} << 27);  // the GL 4.5 minimum is 2^27
    EXPECT_TRUE(storageBindingReaches(16));
    EXPECT_TRUE(storageBindingReaches(limit));
    EXPECT_NO_THROW(requireStorageReach(limit, "a buffer", "no advice"));
    // Past 2 GiB, no binding (llvmpipe's loads there crash), and no probe runs.
    EXPECT_FALSE(storageBindingReaches(kLargestStorageBinding + 4));
    EXPECT_EQ(storageBindingLimit(limit), limit);
    try {
        requireStorageReach(std::uint64_t{17} << 30, "the test buffer", "make it smaller");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the test buffer: 18253611008 bytes"), std::string::npos) << what;
        EXPECT_NE(what.find("GL_MAX_SHADER_STORAGE_BLOCK_SIZE"), std::string::npos) << what;
        EXPECT_NE(what.find("over the 2 GiB"), std::string::npos) << what;
        EXPECT_NE(what.find("make it smaller"), std::string::npos) << what;
    }
}

TEST(StorageReach, WordsPastTheLimitReadByAShaderAreTheHostsExactlyWhereTheProbeReaches) {
    test::glContext();
    const std::uint64_t limit = advertisedStorageBlockBytes();
    const std::uint64_t bytes = limit + kMiB;
    // Only the tail is written: the rest of the buffer is never touched.
    GlBuffer big(GlBufferDesc{"storage_reach_test.big", static_cast<std::size_t>(bytes)});
    const std::uint64_t firstTailWord = bytes / 4 - kTailWords;
    std::vector<std::uint32_t> tail(kTailWords);
    std::iota(tail.begin(), tail.end(), 0xA0000000u);
    big.uploadValues(std::span<const std::uint32_t>(tail), firstTailWord);
    GlBuffer out(GlBufferDesc{"storage_reach_test.out", kTailWords * 4});
    out.clearToZero();

    ShaderProgram copy = ShaderProgram::fromSources(
        "storage reach test", {ShaderSource{ShaderStage::Compute, R"(#version 450 core
layout(local_size_x = 64) in;
layout(std430, binding = 1) readonly buffer Big { uint big[]; };
layout(std430, binding = 2) writeonly buffer Out { uint outWords[]; };
uniform uint uFirst;
void main() { outWords[gl_GlobalInvocationID.x] = big[uFirst + gl_GlobalInvocationID.x]; }
)",
                                            "storage_reach_test.comp"}});
    copy.setUniform("uFirst", static_cast<unsigned>(firstTailWord));
    copy.use();
    out.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
    const bool reaches = storageBindingReaches(bytes);
    if (!reaches) {
        EXPECT_THROW(big.bindBase(GL_SHADER_STORAGE_BUFFER, 1), Error);
        GTEST_SKIP() << "this device does not address " << bytes << " bytes in one binding";
    }
    // The probe kept the program in use: the dispatch below is the copy's.
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    EXPECT_EQ(static_cast<GLuint>(current), copy.id());
    big.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    glDispatchCompute(kTailWords / 64, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    EXPECT_EQ(out.downloadValues<std::uint32_t>(), tail);
}

// llvmpipe, the test device, advertises 128 MiB and addresses whole buffers: the octree's
// buffers at 2048^3 rely on it (docs/octree.md).
TEST(StorageReach, LlvmpipeReachesPastItsAdvertisedLimit) {
    test::glContext();
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer == nullptr || std::string(renderer).find("llvmpipe") == std::string::npos)
        GTEST_SKIP() << "not llvmpipe";
    EXPECT_TRUE(probeStorageReach(advertisedStorageBlockBytes() + 2 * kMiB));
    EXPECT_TRUE(storageBindingReaches(advertisedStorageBlockBytes() + 2 * kMiB));
}

// The probe runs between a caller's use() and its dispatch: it leaves the program and the
// binding it uses as they were.
TEST(StorageReach, TheProbeLeavesTheProgramAndItsBindingAsTheyWere) {
    test::glContext();
    ShaderProgram program = ShaderProgram::fromSources(
        "storage reach state test", {ShaderSource{ShaderStage::Compute, R"(#version 450 core
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Words { uint words[]; };
void main() { words[0] = 7u; }
)",
                                                  "storage_reach_state_test.comp"}});
    GlBuffer words(GlBufferDesc{"storage_reach_test.words", 64});
    program.use();
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, words.id(), 16, 32);
    (void)probeStorageReach(advertisedStorageBlockBytes() + 3 * kMiB);
    GLint current = 0, bound = 0;
    GLint64 start = 0, size = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, 0, &bound);
    glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_START, 0, &start);
    glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_SIZE, 0, &size);
    EXPECT_EQ(static_cast<GLuint>(current), program.id());
    EXPECT_EQ(static_cast<GLuint>(bound), words.id());
    EXPECT_EQ(start, 16);
    EXPECT_EQ(size, 32);
}

}  // namespace
}  // namespace svogi
