// 1-D work over 2-D dispatches (gpu/platform/dispatch.hpp, shaders/include/dispatch_1d.glsl): the
// grid arithmetic, and a list of more than 65,535 work groups (llvmpipe's limit per dimension)
// whose every index is reached exactly once.
#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace svogi {
namespace {

TEST(Dispatch, GridCoversTheCountWithinTheLimits) {
    EXPECT_EQ(dispatchGrid1d(0, 64), glm::uvec3(0u));
    EXPECT_EQ(dispatchGrid1d(1, 64), glm::uvec3(1u, 1u, 1u));
    EXPECT_EQ(dispatchGrid1d(64 * 65535, 64), glm::uvec3(65535u, 1u, 1u));
    EXPECT_EQ(dispatchGrid1d(64 * 65535 + 1, 64), glm::uvec3(65535u, 2u, 1u));
    EXPECT_EQ(dispatchGrid1d(100, 8, 4, 65535), glm::uvec3(4u, 4u, 1u));  // 13 groups
    EXPECT_THROW(dispatchGrid1d(100, 8, 2, 2), Error);                    // 13 > 2 x 2
    EXPECT_THROW(dispatchGrid1d(std::uint64_t{1} << 33, 64), Error);      // beyond 32-bit
    EXPECT_THROW(dispatchGrid1d(10, 0), Error);
}

TEST(Dispatch, MoreThan65535GroupsReachEveryIndexOnce) {
    test::glContext();
    // Trivial work per invocation (llvmpipe runs about 10^8 a second): count, and the largest
    // and the xor of the indices, so that a skipped or repeated row shows.
    ShaderProgram program = ShaderProgram::fromSources(
        "dispatch test", {ShaderSource{ShaderStage::Compute, R"(#version 450 core
layout(local_size_x = 64) in;
#include "dispatch_1d.glsl"
layout(std430, binding = 0) buffer Result { uint count; uint maxIndex; uint xorIndex; };
uniform uint u_count;
void main() {
    const uint i = linearInvocationIndex();
    if (i >= u_count) {
        return;
    }
    atomicAdd(count, 1u);
    atomicMax(maxIndex, i);
    atomicXor(xorIndex, i);
}
)",
                                       "dispatch_test.comp"}});
    const std::uint32_t count = 65536u * 64u + 5u;
    const glm::uvec3 grid = deviceDispatchGrid1d(count, 64);
    ASSERT_GT(grid.y, 1u) << "the test must need a second row of groups";
    GlBuffer result(GlBufferDesc{"dispatch test result", 3 * sizeof(std::uint32_t), 0});
    result.clearToZero();
    result.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    program.setUniform("u_count", count);
    dispatch1d(program, count);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const std::vector<std::uint32_t> r = result.downloadValues<std::uint32_t>();
    std::uint32_t xorAll = 0;
    for (std::uint32_t i = 0; i < count; ++i)
        xorAll ^= i;
    EXPECT_EQ(r[0], count);
    EXPECT_EQ(r[1], count - 1);
    EXPECT_EQ(r[2], xorAll);
}

}  // namespace
}  // namespace svogi
