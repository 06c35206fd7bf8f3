// Shader programs: a compute kernel checked exactly against its CPU formula, include expansion
// (once per stage, extensions hoisted, cycles and missing files named), and compile errors
// mapped to the original file and line.
#include "gpu/platform/shader_program.hpp"
#include "core/error.hpp"
#include "gpu/platform/device_info.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "tests/gpu/gl_test_environment.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace svogi {
namespace {

namespace fs = std::filesystem;

std::uint32_t pcgHash(std::uint32_t v) {  // shaders/include/hash.glsl on the CPU.
    const std::uint32_t state = v * 747796405u + 2891336453u;
    const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

std::string testShader(const std::string& name) {
    return fs::canonical(shaderDirectory() / "test" / name).string();
}

/// The 1-based line of `file` that contains `marker`.
int lineOf(const std::string& file, const std::string& marker) {
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.find(marker) != std::string::npos) {
            return n;
        }
    }
    ADD_FAILURE() << marker << " not found in " << file;
    return -1;
}

/// The Error a program build throws (fails the test if none).
Error buildError(const ProgramDesc& desc) {
    try {
        ShaderProgram program(desc);
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "program '" << desc.label << "' built without an error";
    return Error("no error");
}

ProgramDesc fileProgram(const std::string& label, const std::string& file) {
    ProgramDesc desc;
    desc.label = label;
    desc.files = {fs::path("test") / file};
    return desc;
}

TEST(ShaderProgram, ComputeWritesGlobalInvocationIds) {
    ShaderProgram program = ShaderProgram::fromFiles("test ids", {"test/invocation_ids.comp"});
    EXPECT_EQ(program.workGroupSize(), glm::ivec3(4, 2, 2));
    const glm::uvec3 size(13, 6, 3);  // Not multiples of the work group size.
    const std::size_t count = std::size_t(size.x) * size.y * size.z;
    GlBuffer buffer(GlBufferDesc{"test ids", (count + 1) * 4});
    for (std::uint32_t seed : {0u, 0xC0FFEEu}) {
        buffer.fillUint32(0xFFFFFFFFu);
        program.setUniform("u_size", size);
        program.setUniform("u_seed", seed);
        buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
        program.dispatchInvocations(size);
        const std::vector<std::uint32_t> values = buffer.downloadValues<std::uint32_t>();
        std::size_t mismatches = 0;
        for (std::uint32_t z = 0; z < size.z; ++z) {
            for (std::uint32_t y = 0; y < size.y; ++y) {
                for (std::uint32_t x = 0; x < size.x; ++x) {
                    const std::uint32_t index = x + size.x * (y + size.y * z);
                    const std::uint32_t expected = pcgHash(index ^ seed) + x * 3 + y * 5 + z * 7;
                    if (values[index] != expected && ++mismatches <= 5) {
                        ADD_FAILURE() << "(" << x << ", " << y << ", " << z << ") seed " << seed
                                      << ": " << values[index] << " != " << expected;
                    }
                }
            }
        }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_EQ(values[count], 0xFFFFFFFFu) << "written past the domain";
    }
}

TEST(ShaderProgram, DefinesReachEveryStage) {
    const std::string source = R"(#version 450 core
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint result; };
void main() { result = SVOGI_TEST_VALUE * 2u; }
)";
    ShaderProgram program =
        ShaderProgram::fromSources("test defines", {{ShaderStage::Compute, source, "defines.comp"}},
                                   {{"SVOGI_TEST_VALUE", "21u"}});
    GlBuffer buffer(GlBufferDesc{"test defines", 4});
    buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    program.dispatch({1, 1, 1});
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(), std::vector<std::uint32_t>{42u});
}

// The uniform checks the tests run under (gl_test_environment.cpp): a uniform read but never
// set, and a uniform set by a name no stage declares, are problems; a uniform with an
// initializer, an opaque one, and one declared but removed by the compiler are not.
TEST(ShaderProgram, UniformChecksFindUnsetAndUndeclaredUniformsOnly) {
    const std::string source = R"(#version 450 core
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { uint result; };
uniform uint uRead;
uniform uint uDefaulted = 2u;
uniform uint uUnused;  // removed by the compiler: inactive
void main() { result = uRead * uDefaulted; }
)";
    const auto make = [&] {
        return ShaderProgram::fromSources("test uniforms",
                                          {{ShaderStage::Compute, source, "uniforms.comp"}});
    };
    GlBuffer buffer(GlBufferDesc{"test uniforms", 4});
    buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    resetUniformProblemStats();
    ShaderProgram complete = make();
    complete.setUniform("uRead", 21u);
    complete.setUniform("uUnused", 1u);
    complete.dispatch({1, 1, 1});
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(), std::vector<std::uint32_t>{42u});
    EXPECT_EQ(uniformProblemStats().problems, 0) << uniformProblemStats().last;

    ShaderProgram unset = make();
    unset.dispatch({1, 1, 1});
    EXPECT_EQ(uniformProblemStats().problems, 1);
    EXPECT_NE(uniformProblemStats().last.find("never set: uRead"), std::string::npos)
        << uniformProblemStats().last;
    unset.dispatch({1, 1, 1});  // said once per program
    EXPECT_EQ(uniformProblemStats().problems, 1);

    ShaderProgram misnamed = make();
    misnamed.setUniform("uRead", 1u);
    misnamed.setUniform("uReed", 1u);
    EXPECT_EQ(uniformProblemStats().problems, 2);
    EXPECT_NE(uniformProblemStats().last.find("'uReed', which none of its stages declares"),
              std::string::npos)
        << uniformProblemStats().last;
    resetUniformProblemStats();  // the problems were this test's to find
}

// A uniform block against its C++ struct: the values land where the table says when the layouts
// agree, and each kind of drift (an offset, a member the table lacks, the size) is an error
// naming the program, the block and the member.
TEST(ShaderProgram, UniformBlockCheckAcceptsTheStructsLayoutAndNamesAMemberThatDrifts) {
    const std::string source = R"(#version 450 core
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { float result; };
struct Params { int count; float scale; vec4 offset; };
layout(std140, binding = 3) uniform ParamsBlock { Params uParams; };
void main() { result = float(uParams.count) * uParams.scale + uParams.offset.z; }
)";
    struct Params {
        std::int32_t count;
        float scale;
        float pad[2];  // std140: the vec4 starts on 16 bytes
        glm::vec4 offset;
    };
    const UniformBlockMember members[] = {{"uParams.count", offsetof(Params, count)},
                                          {"uParams.scale", offsetof(Params, scale)},
                                          {"uParams.offset", offsetof(Params, offset)}};
    ShaderProgram program =
        ShaderProgram::fromSources("test block", {{ShaderStage::Compute, source, "block.comp"}});
    EXPECT_NO_THROW(program.checkUniformBlock({"ParamsBlock", sizeof(Params), members}));

    const Params params{7, 0.5f, {0.0f, 0.0f}, glm::vec4(0.0f, 0.0f, 0.25f, 0.0f)};
    GlBuffer block(GlBufferDesc{"test block", sizeof(Params)});
    block.uploadValues(std::span<const Params>(&params, 1));
    block.bindBase(GL_UNIFORM_BUFFER, 3);
    GlBuffer out(GlBufferDesc{"test block out", 4});
    out.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    program.dispatch({1, 1, 1});
    EXPECT_EQ(out.downloadValues<float>(), std::vector<float>{7 * 0.5f + 0.25f});

    const auto errorOf = [&](const UniformBlockLayout& layout) {
        try {
            program.checkUniformBlock(layout);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const UniformBlockMember shifted[] = {members[0], members[1], {"uParams.offset", 8}};
    EXPECT_NE(errorOf({"ParamsBlock", sizeof(Params), shifted})
                  .find("'test block': uniform block 'ParamsBlock' has 'uParams.offset' at byte "
                        "16 in GLSL and 8 in C++"),
              std::string::npos)
        << errorOf({"ParamsBlock", sizeof(Params), shifted});
    const UniformBlockMember renamed[] = {members[0], members[1], {"uParams.offsets", 16}};
    EXPECT_NE(errorOf({"ParamsBlock", sizeof(Params), renamed})
                  .find("has member 'uParams.offset', which the C++ struct's table does not list"),
              std::string::npos);
    EXPECT_NE(errorOf({"ParamsBlock", sizeof(Params), std::span(members).first(2)})
                  .find("has 3 members in GLSL and 2 in C++"),
              std::string::npos);
    EXPECT_NE(errorOf({"ParamsBlock", 48, members}).find("is 32 bytes in GLSL and 48 in C++"),
              std::string::npos);
    EXPECT_NE(errorOf({"OtherBlock", sizeof(Params), members})
                  .find("program 'test block' has no active uniform block 'OtherBlock'"),
              std::string::npos);
}

TEST(ShaderProgram, ErrorInIncludedFileNamesThatFileAndLine) {
    const Error e = buildError(fileProgram("test include error", "include_error.comp"));
    ASSERT_TRUE(e.input().has_value()) << e.what();
    const std::string lib = testShader("include_error_lib.glsl");
    EXPECT_EQ(e.input()->path, lib) << e.what();
    EXPECT_EQ(e.input()->line, lineOf(lib, "DELIBERATE_ERROR")) << e.what();
    EXPECT_NE(std::string(e.what()).find("undeclaredVariable"), std::string::npos) << e.what();
}

TEST(ShaderProgram, ErrorInMainFileAfterIncludesNamesMainLine) {
    const Error e = buildError(fileProgram("test main error", "main_error_after_include.comp"));
    ASSERT_TRUE(e.input().has_value()) << e.what();
    const std::string main = testShader("main_error_after_include.comp");
    EXPECT_EQ(e.input()->path, main) << e.what();
    EXPECT_EQ(e.input()->line, lineOf(main, "DELIBERATE_ERROR")) << e.what();
}

TEST(ShaderProgram, InMemorySourceErrorNamesItsLine) {
    const std::string source =
        "#version 450 core\n"
        "layout(local_size_x = 1) in;\n"
        "void main() {\n"
        "    float x = missingName;\n"
        "}\n";
    ProgramDesc desc;
    desc.label = "test memory error";
    desc.sources = {{ShaderStage::Compute, source, "memory_error.comp"}};
    const Error e = buildError(desc);
    ASSERT_TRUE(e.input().has_value()) << e.what();
    EXPECT_EQ(e.input()->path, "memory_error.comp");
    EXPECT_EQ(e.input()->line, 4) << e.what();
}

TEST(ShaderProgram, IncludeCycleNamesTheFiles) {
    const Error e = buildError(fileProgram("test cycle", "include_cycle.comp"));
    const std::string what = e.what();
    EXPECT_NE(what.find("include cycle"), std::string::npos) << what;
    EXPECT_NE(what.find(testShader("cycle_a.glsl")), std::string::npos) << what;
    EXPECT_NE(what.find(testShader("cycle_b.glsl")), std::string::npos) << what;
    ASSERT_TRUE(e.input().has_value());
    EXPECT_EQ(e.input()->path, testShader("cycle_b.glsl"));  // Where the cycle closes.
    EXPECT_EQ(e.input()->line, lineOf(testShader("cycle_b.glsl"), "#include"));
}

TEST(ShaderProgram, MissingIncludeNamesTheFile) {
    const Error e = buildError(fileProgram("test missing", "missing_include.comp"));
    EXPECT_NE(std::string(e.what()).find("no_such_file.glsl"), std::string::npos) << e.what();
    ASSERT_TRUE(e.input().has_value());
    const std::string main = testShader("missing_include.comp");
    EXPECT_EQ(e.input()->path, main);
    EXPECT_EQ(e.input()->line, lineOf(main, "MISSING_INCLUDE"));
}

TEST(ShaderProgram, EachFileIsIncludedOncePerStage) {
    ShaderProgram program = ShaderProgram::fromFiles("test once", {"test/include_once.comp"});
    GlBuffer buffer(GlBufferDesc{"test once", 8});
    buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    program.dispatch({1, 1, 1});
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(),
              (std::vector<std::uint32_t>{pcgHash(12345u), pcgHash(777u) ^ 0x9e3779b9u}));
}

TEST(ShaderProgram, ExtensionInIncludeIsHoisted) {
    if (!queryDeviceInfo(test::glContext()).hasExtension("GL_ARB_gpu_shader_int64")) {
        GTEST_SKIP() << "no GL_ARB_gpu_shader_int64";
    }
    ShaderProgram program =
        ShaderProgram::fromFiles("test extension", {"test/extension_in_include.comp"});
    GlBuffer buffer(GlBufferDesc{"test extension", 8});
    buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    program.dispatch({1, 1, 1});
    const std::uint64_t p = std::uint64_t(0xfffffff1u) * 0x12345u;
    EXPECT_EQ(buffer.downloadValues<std::uint32_t>(),
              (std::vector<std::uint32_t>{std::uint32_t(p), std::uint32_t(p >> 32)}));
}

TEST(ShaderProgram, LinkErrorNamesTheStages) {
    const std::string vertex =
        "#version 450 core\n"
        "void main() { gl_Position = vec4(0.0); }\n";
    const std::string fragment =
        "#version 450 core\n"
        "out vec4 color;\n"
        "vec4 neverDefined();\n"
        "void main() { color = neverDefined(); }\n";
    ProgramDesc desc;
    desc.label = "test link";
    desc.sources = {{ShaderStage::Vertex, vertex, "link.vert"},
                    {ShaderStage::Fragment, fragment, "link.frag"}};
    const Error e = buildError(desc);
    const std::string what = e.what();
    EXPECT_NE(what.find("link"), std::string::npos) << what;
    EXPECT_NE(what.find("link.vert"), std::string::npos) << what;
    EXPECT_NE(what.find("link.frag"), std::string::npos) << what;
    EXPECT_NE(what.find("test link"), std::string::npos) << what;
}

TEST(ShaderProgram, RejectsVersionInIncludeAndTwoStagesOfAKind) {
    const fs::path dir = fs::temp_directory_path() / fmt::format("svogi_gpu_test_{}", ::getpid());
    fs::create_directories(dir);
    std::ofstream(dir / "bad.glsl") << "// comment\n#version 450 core\n";
    try {
        preprocessShader("#version 450 core\n#include \"bad.glsl\"\n", "main.comp", dir,
                         "/nonexistent");
        ADD_FAILURE() << "#version in an include was accepted";
    } catch (const Error& e) {
        ASSERT_TRUE(e.input().has_value());
        EXPECT_EQ(e.input()->path, fs::canonical(dir / "bad.glsl").string());
        EXPECT_EQ(e.input()->line, 2);
        EXPECT_NE(std::string(e.what()).find("#version"), std::string::npos);
    }
    fs::remove_all(dir);
    ProgramDesc desc;
    desc.label = "test duplicate";
    desc.sources = {{ShaderStage::Compute, "#version 450 core\n", "a.comp"},
                    {ShaderStage::Compute, "#version 450 core\n", "b.comp"}};
    EXPECT_THROW(ShaderProgram{desc}, Error);
}

TEST(ShaderPreprocessor, NumbersEachFileAndKeepsVersionFirst) {
    const PreprocessedShader out = preprocessShader(
        "// header comment\n#version 450 core\n#include \"hash.glsl\"\n"
        "void main() {}\n",
        "main.comp", {}, shaderDirectory() / "include", {{"A", "1"}});
    ASSERT_EQ(out.files.size(), 2u);
    EXPECT_EQ(out.files[0].path, "main.comp");
    EXPECT_EQ(out.files[0].lineBase, 0);
    EXPECT_EQ(out.files[1].path, fs::canonical(shaderDirectory() / "include/hash.glsl").string());
    EXPECT_EQ(out.files[1].lineBase, 1000);
    EXPECT_EQ(out.text.rfind("#version 450 core\n", 0), 0u) << out.text;
    EXPECT_NE(out.text.find("#define A 1\n"), std::string::npos);
    EXPECT_NE(out.text.find("#line 1 0\n"), std::string::npos);
    EXPECT_NE(out.text.find("#line 1001 1\n"), std::string::npos);
    EXPECT_NE(out.text.find("#line 4 0\nvoid main() {}"), std::string::npos) << out.text;
}

TEST(ShaderPreprocessor, IgnoresIncludesInBlockComments) {
    const PreprocessedShader out =
        preprocessShader("#version 450 core\n/*\n#include \"nothing.glsl\"\n*/\nvoid main() {}\n",
                         "main.comp", {}, "/nonexistent");
    EXPECT_EQ(out.files.size(), 1u);
}

TEST(ShaderLog, ParsesMesaNvidiaAndAmdFormats) {
    const std::vector<ShaderSourceFile> names = {{"main.comp", 0, 1000}, {"lib.glsl", 1000, 1000}};
    const auto mesa = parseShaderLog(
        "1:1007(3): error: `x' undeclared\n"
        "0:2(1): warning: unused\n"
        "0:1009(5): error: Mesa lost the source number\n",
        names);
    ASSERT_EQ(mesa.size(), 3u);
    EXPECT_EQ(mesa[0].path, "lib.glsl");
    EXPECT_EQ(mesa[0].line, 7);
    EXPECT_EQ(mesa[0].column, 3);
    EXPECT_TRUE(mesa[0].isError);
    EXPECT_EQ(mesa[1].path, "main.comp");
    EXPECT_EQ(mesa[1].line, 2);
    EXPECT_FALSE(mesa[1].isError);
    EXPECT_EQ(mesa[2].path, "lib.glsl");  // By the line's range, despite source number 0.
    EXPECT_EQ(mesa[2].line, 9);

    const auto nvidia = parseShaderLog(
        "0(12) : error C0000: syntax error, unexpected '}'\n"
        "1(1003) : warning C7050: \"v\" might be used before "
        "being initialized\n",
        names);
    ASSERT_EQ(nvidia.size(), 2u);
    EXPECT_EQ(nvidia[0].path, "main.comp");
    EXPECT_EQ(nvidia[0].line, 12);
    EXPECT_TRUE(nvidia[0].isError);
    EXPECT_EQ(nvidia[1].path, "lib.glsl");
    EXPECT_EQ(nvidia[1].line, 3);
    EXPECT_FALSE(nvidia[1].isError);

    const auto amd = parseShaderLog("ERROR: 1:1005: 'y' : undeclared identifier\n", names);
    ASSERT_EQ(amd.size(), 1u);
    EXPECT_EQ(amd[0].path, "lib.glsl");
    EXPECT_EQ(amd[0].line, 5);
    EXPECT_TRUE(amd[0].isError);

    EXPECT_EQ(parseShaderLog("7:5000(1): error: x\n", names)[0].path, "<source 7>");
    EXPECT_EQ(mapShaderLog("1:1007(3): error: boom\n", names), "lib.glsl:7:3: error: boom\n");
}

TEST(ShaderStageNames, FromFileExtensions) {
    EXPECT_EQ(stageFromPath("voxelize.vert.glsl"), ShaderStage::Vertex);
    EXPECT_EQ(stageFromPath("a/b/voxelize.geom"), ShaderStage::Geometry);
    EXPECT_EQ(stageFromPath("trace.frag"), ShaderStage::Fragment);
    EXPECT_EQ(stageFromPath("build.comp.glsl"), ShaderStage::Compute);
    EXPECT_EQ(stageFromPath("common.glsl"), std::nullopt);
}

}  // namespace
}  // namespace svogi
