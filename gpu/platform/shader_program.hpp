#pragma once
// GLSL programs from files in shaders/ (or from strings, for tests), with `#include "file"`
// expanded here, since core GLSL has no include. Each original file gets its own GLSL source-
// string number through `#line <line> <number>`, and the table number -> path is kept, so that
// a compile error is thrown as svogi::Error(FileLoc{original file, original line}, ...) for
// both Mesa's log format ("0:12(5): error: ...") and NVIDIA's ("0(12) : error C0000: ...").
//
// Mesa 22 reports source-string 0 for many errors inside included code (its parser resets
// the source number of every grammar rule's location), so each file's lines are also offset
// into a range of its own: file N's line L is compiled as line base(N) + L, with base 0 for the
// main file and multiples of 1000 after it. A reported line is mapped through the range it
// falls in, whatever source number came with it.
//
// Includes: `#include "f"` is looked up relative to the including file, then in
// shaders/include/; `#include <f>` only in shaders/include/. Each file is expanded at most once
// per stage (later includes of it are skipped, as with #pragma once), and a file that includes
// itself through others is an error naming the chain. `#version` must be in the main file
// only; `#extension` lines from any file are moved to just after it, since strict compilers
// (Mesa) reject them after code (so an #extension inside #if applies unconditionally).

#include "gpu/platform/gl.hpp"
#include "gpu/platform/gl_objects.hpp"

#include <glm/fwd.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace svogi {

enum class ShaderStage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };

/// "vertex", "fragment", ...
std::string_view stageName(ShaderStage stage);
/// GL_VERTEX_SHADER, ...
GLenum glShaderType(ShaderStage stage);
/// The stage named by a file's extension: .vert .tesc .tese .geom .frag .comp, optionally
/// followed by .glsl (voxelize.geom.glsl); nullopt for anything else.
std::optional<ShaderStage> stageFromPath(const std::filesystem::path& path);

/// The folder shader files are read from: $SVOGI_SHADER_DIR when set; else, for an installed
/// libsvogi_gpu, the shaders installed with it (share/svogi/shaders beside its lib folder); else
/// the source tree's shaders/ folder compiled in as SVOGI_SHADER_DIR.
std::filesystem::path shaderDirectory();

/// One stage given as text.
struct ShaderSource {
    ShaderStage stage = ShaderStage::Compute;
    std::string text;
    /// What errors call it. Its relative includes are looked up in the shader directory.
    std::string name = "<memory>";
};

/// A `#define name value` inserted after #version and #extension in every stage.
struct ShaderDefine {
    std::string name;
    std::string value;
};

struct ProgramDesc {
    std::string label;
    /// Files, relative to the shader directory or absolute; the stage from the extension.
    std::vector<std::filesystem::path> files;
    /// Stages given as text (tests); may be combined with files.
    std::vector<ShaderSource> sources;
    std::vector<ShaderDefine> defines;
    /// Empty: shaderDirectory().
    std::filesystem::path shaderDir;
};

/// One original file in a stage's expanded text.
struct ShaderSourceFile {
    std::string path;  ///< Canonical path, or the name of an in-memory source.
    int lineBase = 0;  ///< Its line L is compiled as lineBase + L.
    int lineSpan = 0;  ///< Compiled lines lineBase+1 .. lineBase+lineSpan are its own.
};

/// One stage's text after include expansion.
struct PreprocessedShader {
    std::string text;
    /// Indexed by GLSL source-string number: 0 is the main file.
    std::vector<ShaderSourceFile> files;
};

/// Expands includes in `text`, named `name` for messages; relative includes are looked up
/// in `directory` first (empty: skipped), then in `includeDir`. Throws svogi::Error with the
/// FileLoc of the offending line for a missing include, a cycle or a misplaced #version.
PreprocessedShader preprocessShader(const std::string& text, const std::string& name,
                                    const std::filesystem::path& directory,
                                    const std::filesystem::path& includeDir,
                                    const std::vector<ShaderDefine>& defines = {});

/// One located line of a compiler log, mapped back to the original file.
struct ShaderDiagnostic {
    std::string path;  ///< Original file (or "<source N>" for an unknown number).
    int line = 0;
    int column = 0;  ///< 0 when the log gives none (NVIDIA).
    bool isError = false;
    std::string text;  ///< "error: ..." as the compiler wrote it.
};

/// Parses the located lines of an info log (Mesa, NVIDIA, and AMD's "ERROR: 0:12: ...").
std::vector<ShaderDiagnostic> parseShaderLog(std::string_view log,
                                             const std::vector<ShaderSourceFile>& files);

/// The log with every located line rewritten as "path:line[:column]: text".
std::string mapShaderLog(std::string_view log, const std::vector<ShaderSourceFile>& files);

/// Problems with programs' uniforms since the last reset: a uniform set by a name that no stage
/// of its program declares (a renamed or mistyped uniform), and a program used while a uniform
/// it reads was never set (an active, non-opaque uniform without an initializer). Counted only
/// while enableUniformChecks is on; the tests turn it on and fail a test on any, as on a GL
/// debug error (tests/gpu/gl_test_environment.cpp).
struct UniformProblemStats {
    int problems = 0;
    std::string last;
};
/// Checks the uniforms of the programs made from now on (off by default: the program keeps its
/// declared and active uniforms, and each use() looks up which are still unset).
void enableUniformChecks(bool on);
UniformProblemStats uniformProblemStats();
void resetUniformProblemStats();

/// A member of a uniform block as the C++ struct lays it out: its name in the program
/// ("uCone.mode") and its offsetof.
struct UniformBlockMember {
    std::string_view name;
    std::size_t offset = 0;
};

/// A std140 uniform block's C++ side (a struct of shaders/shared/ and its members' offsets),
/// for ShaderProgram::checkUniformBlock.
struct UniformBlockLayout {
    std::string_view block;  ///< the block's name in GLSL ("ConeTraceBlock")
    std::size_t size = 0;    ///< sizeof the struct
    std::span<const UniformBlockMember> members;
};

class ShaderProgram {
  public:
    /// An empty handle (id() == 0).
    ShaderProgram() = default;
    /// Preprocesses, compiles and links; throws svogi::Error (see the top of this file).
    explicit ShaderProgram(const ProgramDesc& desc);

    /// A program from files in the shader directory, e.g. {"voxelize.vert", "voxelize.frag"}.
    static ShaderProgram fromFiles(std::string label, std::vector<std::filesystem::path> files,
                                   std::vector<ShaderDefine> defines = {});
    /// A program from text stages.
    static ShaderProgram fromSources(std::string label, std::vector<ShaderSource> sources,
                                     std::vector<ShaderDefine> defines = {});

    GLuint id() const { return m_name.get(); }
    explicit operator bool() const { return id() != 0; }
    const std::string& label() const { return m_label; }

    /// glUseProgram (with the uniform checks on, first the check that every uniform the program
    /// reads was set).
    void use() const;
    /// A uniform's location, cached; -1 when the program has none of that name (an unused
    /// uniform is removed by the compiler, so it is logged once at debug level, not thrown;
    /// with the uniform checks on, a name no stage declares is a problem).
    GLint uniformLocation(std::string_view name) const;

    /// Uniform setters (glProgramUniform*: the program need not be bound).
    void setUniform(std::string_view name, int value);
    void setUniform(std::string_view name, unsigned value);
    void setUniform(std::string_view name, float value);
    void setUniform(std::string_view name, const glm::vec2& value);
    void setUniform(std::string_view name, const glm::vec3& value);
    void setUniform(std::string_view name, const glm::vec4& value);
    void setUniform(std::string_view name, const glm::ivec2& value);
    void setUniform(std::string_view name, const glm::ivec3& value);
    void setUniform(std::string_view name, const glm::ivec4& value);
    void setUniform(std::string_view name, const glm::uvec2& value);
    void setUniform(std::string_view name, const glm::uvec3& value);
    void setUniform(std::string_view name, const glm::uvec4& value);
    void setUniform(std::string_view name, const glm::mat3& value);
    void setUniform(std::string_view name, const glm::mat4& value);
    /// A uint array uniform from element 0 (glProgramUniform1uiv).
    void setUniform(std::string_view name, std::span<const unsigned> values);

    /// Checks that the program lays out `layout.block` as the C++ struct does: its size, and
    /// every active member at the C++ offset, none missing from the table; throws svogi::Error
    /// naming the program, the block and the first member that differs. Call after linking:
    /// a struct and its GLSL twin that drift apart would read wrong values without an error.
    void checkUniformBlock(const UniformBlockLayout& layout) const;

    /// The local size of a compute program (GL_COMPUTE_WORK_GROUP_SIZE).
    glm::ivec3 workGroupSize() const;
    /// use() and glDispatchCompute(groups).
    void dispatch(const glm::uvec3& groups) const;
    /// Dispatches enough work groups to cover `invocations` (rounded up per axis); the shader
    /// must skip the invocations beyond its domain.
    void dispatchInvocations(const glm::uvec3& invocations) const;

  private:
    struct DeleteProgram {
        void operator()(GLuint id) const;
    };
    detail::UniqueName<DeleteProgram> m_name;
    std::string m_label;
    std::vector<std::string> m_stageNames;
    mutable std::unordered_map<std::string, GLint> m_uniformLocations;
    // The uniform checks (enableUniformChecks): the names the stages declare, the active ones
    // that must be set before use, those set so far, and whether all were.
    void collectUniforms(const std::vector<std::string>& sources);
    std::unordered_set<std::string> m_declaredUniforms;
    std::vector<std::string> m_requiredUniforms;
    mutable std::unordered_set<std::string> m_setUniforms;
    mutable bool m_uniformsComplete = true;
};

}  // namespace svogi
