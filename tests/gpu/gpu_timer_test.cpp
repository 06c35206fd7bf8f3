// GPU timer: a dispatch with real work measures > 0 ms on the GPU, queries are recycled, and
// the results come out as a table and as JSON.
#include "gpu/platform/gpu_timer.hpp"
#include "core/error.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>

namespace svogi {
namespace {

/// 2^20 invocations of 16 hash rounds each: milliseconds on llvmpipe, still measurable on a GPU.
struct BusyKernel {
    static constexpr std::uint32_t kInvocations = 1u << 20;
    ShaderProgram program = ShaderProgram::fromFiles("test busy loop", {"test/busy_loop.comp"});
    GlBuffer buffer{GlBufferDesc{"test busy loop", kInvocations * 4}};
    void run() {
        program.setUniform("u_iterations", 16u);
        buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
        program.dispatchInvocations({kInvocations, 1, 1});
    }
};

TEST(GpuTimer, MeasuresADispatchThatDoesWork) {
    BusyKernel kernel;
    GpuTimer timer;
    {
        auto stage = timer.scope("busy");
        kernel.run();
    }
    timer.collect(true);
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].stage, "busy");
    EXPECT_EQ(results[0].samples, 1u);
    EXPECT_GT(results[0].gpuMs, 0.0);
    EXPECT_GE(results[0].cpuMs, 0.0);
    EXPECT_EQ(timer.pendingQueries(), 0u);
    // The work was real: the last invocation's value is not the cleared zero.
    EXPECT_NE(kernel.buffer.downloadValues<std::uint32_t>(BusyKernel::kInvocations - 1, 1)[0], 0u);
}

TEST(GpuTimer, RecyclesQueriesAcrossFrames) {
    BusyKernel kernel;
    GpuTimer timer;
    constexpr int kFrames = 12;
    for (int frame = 0; frame < kFrames; ++frame) {
        timer.collect(false);  // Once a frame: never waits.
        timer.beginStage("a");
        kernel.run();
        timer.endStage();
        timer.beginStage("b");
        timer.endStage();
        glFinish();  // Results are then available, so the pool must be reused.
    }
    timer.collect(true);
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].stage, "a");
    EXPECT_EQ(results[1].stage, "b");
    EXPECT_EQ(results[0].samples, std::uint64_t(kFrames));
    EXPECT_EQ(results[1].cpuSamples, std::uint64_t(kFrames));
    EXPECT_LE(timer.queriesCreated(), 4u);
}

/// A full-screen triangle whose fragments each iterate a hash `u_iterations` times.
struct BusyDraw {
    static constexpr int kSize = 256;
    GlTexture color{GlTextureDesc{"test busy draw", GL_TEXTURE_2D, GL_RGBA8, kSize, kSize}};
    GlFramebuffer framebuffer{GlFramebufferDesc{"test busy draw"}};
    GlVertexArray vertexArray{GlVertexArrayDesc{"test busy draw"}};
    ShaderProgram program = ShaderProgram::fromSources(
        "test busy draw", {{ShaderStage::Vertex,
                            "#version 450 core\n"
                            "void main() {\n"
                            "    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);\n"
                            "    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n"
                            "}\n",
                            "busy_draw.vert"},
                           {ShaderStage::Fragment,
                            "#version 450 core\n"
                            "#include \"hash.glsl\"\n"
                            "uniform uint u_iterations;\n"
                            "out vec4 color;\n"
                            "void main() {\n"
                            "    uint v = uint(gl_FragCoord.x) * 977u + uint(gl_FragCoord.y);\n"
                            "    for (uint i = 0u; i < u_iterations; ++i) v = pcgHash(v);\n"
                            "    color = vec4(float(v & 255u) / 255.0);\n"
                            "}\n",
                            "busy_draw.frag"}});
    BusyDraw() {
        framebuffer.attachColor(0, color);
        framebuffer.checkComplete();
    }
    void run(unsigned iterations) {
        framebuffer.bind();
        vertexArray.bind();
        program.setUniform("u_iterations", iterations);
        program.use();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
};

TEST(GpuTimer, HeavierDrawTakesLongerOnTheGpu) {
    BusyDraw draw;
    GpuTimer timer;
    for (int frame = 0; frame < 3; ++frame) {
        timer.beginStage("light");
        draw.run(1);
        timer.endStage();
        timer.beginStage("heavy");
        draw.run(1024);  // 2^16 fragments x 1024 rounds.
        timer.endStage();
    }
    timer.collect(true);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 2u);
    ASSERT_GT(results[0].samples, 0u);
    ASSERT_GT(results[1].samples, 0u);
    EXPECT_GT(results[1].gpuMs, 0.0);
    EXPECT_GT(results[1].gpuMs, results[0].gpuMs) << timer.toTable();
}

// Bench mode (svogi bench): glFinish at both ends of a stage, so its CPU column is the wall
// time of the work and not the time to issue it; on llvmpipe a draw returns long before its
// fragments are shaded. The wall time then covers the GPU query's interval.
TEST(GpuTimer, FinishBracketsMakeTheCpuColumnCoverTheWork) {
    BusyDraw draw;
    GpuTimer timer;
    timer.setFinishBrackets(true);
    ASSERT_TRUE(timer.finishBrackets());
    for (int frame = 0; frame < 3; ++frame) {
        timer.beginStage("heavy");
        draw.run(1024);
        timer.endStage();
    }
    timer.collect(true);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const auto results = timer.results();
    ASSERT_EQ(results.size(), 1u);
    ASSERT_GT(results[0].samples, 0u);
    EXPECT_GT(results[0].gpuMs, 1.0) << timer.toTable();  // real work, or the test means nothing
    // Means over the same samples (the dropped first GPU sample aside): each wall interval
    // contains its query's interval.
    EXPECT_GE(results[0].cpuMsTotal / static_cast<double>(results[0].cpuSamples),
              0.95 * results[0].gpuMs)
        << timer.toTable();
}

TEST(GpuTimer, ReportsTableAndJson) {
    GpuTimer timer;
    timer.beginStage("voxelize");
    timer.endStage();
    timer.collect(true);
    const nlohmann::json json = timer.toJson();
    ASSERT_TRUE(json.is_array());
    ASSERT_EQ(json.size(), 1u);
    EXPECT_EQ(json[0]["stage"], "voxelize");
    EXPECT_TRUE(json[0]["gpu_ms"].is_number());
    EXPECT_TRUE(json[0]["cpu_ms"].is_number());
    EXPECT_EQ(json[0]["samples"], 1);
    const std::string table = timer.toTable();
    EXPECT_NE(table.find("GPU ms"), std::string::npos);
    EXPECT_NE(table.find("voxelize"), std::string::npos);
    timer.reset();
    EXPECT_TRUE(timer.results().empty());
}

TEST(GpuTimer, StagesDoNotNest) {
    GpuTimer timer;
    timer.beginStage("outer");
    EXPECT_THROW(timer.beginStage("inner"), Error);
    timer.endStage();
    EXPECT_THROW(timer.endStage(), Error);
    timer.collect(true);
}

}  // namespace
}  // namespace svogi
