#include "gpu/platform/shader_program.hpp"

#include "core/error.hpp"
#include "core/library_location.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace svogi {

namespace {

struct UniformChecks {
    bool enabled = false;
    UniformProblemStats stats;
};

UniformChecks& uniformChecks() {
    static UniformChecks checks;
    return checks;
}

void noteUniformProblem(const std::string& problem) {
    UniformChecks& checks = uniformChecks();
    ++checks.stats.problems;
    checks.stats.last = problem;
    spdlog::error("{}", problem);
}

}  // namespace

void enableUniformChecks(bool on) {
    uniformChecks().enabled = on;
}

UniformProblemStats uniformProblemStats() {
    return uniformChecks().stats;
}

void resetUniformProblemStats() {
    uniformChecks().stats = {};
}

namespace fs = std::filesystem;

std::string_view stageName(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex:
            return "vertex";
        case ShaderStage::TessControl:
            return "tessellation control";
        case ShaderStage::TessEvaluation:
            return "tessellation evaluation";
        case ShaderStage::Geometry:
            return "geometry";
        case ShaderStage::Fragment:
            return "fragment";
        case ShaderStage::Compute:
            return "compute";
    }
    return "unknown";
}

GLenum glShaderType(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex:
            return GL_VERTEX_SHADER;
        case ShaderStage::TessControl:
            return GL_TESS_CONTROL_SHADER;
        case ShaderStage::TessEvaluation:
            return GL_TESS_EVALUATION_SHADER;
        case ShaderStage::Geometry:
            return GL_GEOMETRY_SHADER;
        case ShaderStage::Fragment:
            return GL_FRAGMENT_SHADER;
        case ShaderStage::Compute:
            return GL_COMPUTE_SHADER;
    }
    return GL_NONE;
}

std::optional<ShaderStage> stageFromPath(const fs::path& path) {
    fs::path name = path.filename();
    if (name.extension() == ".glsl") {
        name = name.stem();
    }
    const std::string ext = name.extension().string();
    if (ext == ".vert")
        return ShaderStage::Vertex;
    if (ext == ".tesc")
        return ShaderStage::TessControl;
    if (ext == ".tese")
        return ShaderStage::TessEvaluation;
    if (ext == ".geom")
        return ShaderStage::Geometry;
    if (ext == ".frag")
        return ShaderStage::Fragment;
    if (ext == ".comp")
        return ShaderStage::Compute;
    return std::nullopt;
}

fs::path shaderDirectory() {
    if (const char* dir = std::getenv("SVOGI_SHADER_DIR"); dir != nullptr && *dir != '\0') {
        return dir;
    }
    // An installed libsvogi_gpu reads the shaders installed with it (the install puts them at
    // this path from the library's folder, docs/library.md), never the source tree it was built
    // from; in the build tree that folder does not exist.
    if (const fs::path lib = folderOfCodeAt(reinterpret_cast<const void*>(&shaderDirectory));
        !lib.empty()) {
        std::error_code ignored;
        const fs::path installed = (lib / SVOGI_SHADER_DIR_FROM_LIBRARY).lexically_normal();
        if (fs::is_directory(installed / "shared", ignored))
            return installed;
    }
    return SVOGI_SHADER_DIR;
}

// ---------------------------------------------------------------------------------------------
// Preprocessing

namespace {

std::string readTextFile(const fs::path& path, const FileLoc& requestedFrom) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error(requestedFrom, fmt::format("cannot read shader file {}", path.string()));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();  // Files saved on Windows.
        }
        lines.push_back(std::move(line));
    }
    return lines;
}

/// Whether the end of `line` is inside a /* */ comment, given the state at its start.
bool endsInBlockComment(const std::string& line, bool inComment) {
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (inComment) {
            if (line.compare(i, 2, "*/") == 0) {
                inComment = false;
                ++i;
            }
        } else if (line.compare(i, 2, "//") == 0) {
            return false;
        } else if (line.compare(i, 2, "/*") == 0) {
            inComment = true;
            ++i;
        }
    }
    return inComment;
}

const std::regex kVersion(R"(^\s*#\s*version\b.*)");
const std::regex kExtension(R"(^\s*#\s*extension\b.*)");
const std::regex kPragmaOnce(R"(^\s*#\s*pragma\s+once\b.*)");
const std::regex kIncludeAny(R"(^\s*#\s*include\b.*)");
const std::regex kInclude(R"re(^\s*#\s*include\s*(?:"([^"]+)"|<([^>]+)>)\s*(?://.*|/\*.*)?$)re");
const std::regex kCode(R"(^\s*[^\s#/].*)");  // Crude: a line that starts with a token.

std::string canonicalName(const fs::path& path) {
    std::error_code error;
    fs::path canonical = fs::weakly_canonical(path, error);
    return (error ? fs::absolute(path).lexically_normal() : canonical).string();
}

class Preprocessor {
  public:
    Preprocessor(fs::path includeDir) : m_includeDir(std::move(includeDir)) {}

    PreprocessedShader run(const std::string& text, const std::string& name,
                           const fs::path& directory, const std::vector<ShaderDefine>& defines) {
        m_stack.push_back(name);
        expand(text, name, directory);
        m_stack.pop_back();
        if (m_version.empty()) {
            throw Error(FileLoc{name, 1},
                        "no #version line: the main file of a stage must "
                        "start with one (e.g. #version 450 core)");
        }
        std::string out = m_version + "\n";
        for (const std::string& extension : m_extensions) {
            out += extension + "\n";
        }
        for (const ShaderDefine& define : defines) {
            out += fmt::format("#define {} {}\n", define.name, define.value);
        }
        out += m_body;
        return {std::move(out), std::move(m_files)};
    }

  private:
    /// The source-string number of a file, and its line range (a file is expanded once).
    int number(const std::string& name, std::size_t lineCount) {
        auto [it, inserted] = m_numbers.try_emplace(name, static_cast<int>(m_files.size()));
        if (inserted) {
            const int span = (static_cast<int>(lineCount) / kLineBlock + 1) * kLineBlock;
            m_files.push_back({name, m_nextBase, span});
            m_nextBase += span;
        }
        return it->second;
    }

    static constexpr int kLineBlock = 1000;

    fs::path resolve(const std::string& quoted, const std::string& angled, const fs::path& dir,
                     const FileLoc& at) {
        std::vector<fs::path> candidates;
        if (!quoted.empty() && !dir.empty()) {
            candidates.push_back(dir / quoted);
        }
        candidates.push_back(m_includeDir / (quoted.empty() ? angled : quoted));
        std::string looked;
        for (const fs::path& candidate : candidates) {
            std::error_code error;
            if (fs::is_regular_file(candidate, error)) {
                return candidate;
            }
            looked += fmt::format("{}{}", looked.empty() ? "" : ", ", candidate.string());
        }
        throw Error(at, fmt::format("include file \"{}\" not found (looked for {})",
                                    quoted.empty() ? angled : quoted, looked));
    }

    void expand(const std::string& text, const std::string& name, const fs::path& dir) {
        const std::vector<std::string> lines = splitLines(text);
        const int sourceNumber = number(name, lines.size());
        const int base = m_files[std::size_t(sourceNumber)].lineBase;
        m_body += fmt::format("#line {} {}\n", base + 1, sourceNumber);
        bool inComment = false;
        int lineNumber = 0;
        for (const std::string& line : lines) {
            ++lineNumber;
            const bool directive = !inComment;
            inComment = endsInBlockComment(line, inComment);
            const FileLoc here{name, lineNumber};
            if (directive && std::regex_match(line, kVersion)) {
                if (sourceNumber != 0 || !m_version.empty() || m_sawCode) {
                    throw Error(here,
                                "#version belongs once, at the top of a stage's main file "
                                "(not in an included file)");
                }
                m_version = line;
                m_body += "\n";
            } else if (directive && std::regex_match(line, kExtension)) {
                // Hoisted above all code; the line stays, blank, so numbering holds.
                if (std::find(m_extensions.begin(), m_extensions.end(), line) ==
                    m_extensions.end()) {
                    m_extensions.push_back(line);
                }
                m_body += "\n";
            } else if (directive && std::regex_match(line, kPragmaOnce)) {
                m_body += "\n";  // Every file is included once anyway.
            } else if (directive && std::regex_match(line, kIncludeAny)) {
                std::smatch match;
                if (!std::regex_match(line, match, kInclude)) {
                    throw Error(here, fmt::format("malformed include: '{}' (expected #include "
                                                  "\"file\" or #include <file>)",
                                                  line));
                }
                const fs::path path = resolve(match[1], match[2], dir, here);
                const std::string child = canonicalName(path);
                if (std::find(m_stack.begin(), m_stack.end(), child) != m_stack.end()) {
                    std::string chain;
                    for (const std::string& file : m_stack) {
                        chain += file + " -> ";
                    }
                    throw Error(here, fmt::format("include cycle: {}{}", chain, child));
                }
                if (m_done.contains(child)) {
                    m_body += "\n";
                    continue;
                }
                m_stack.push_back(child);
                expand(readTextFile(path, here), child, path.parent_path());
                m_stack.pop_back();
                m_done.insert(child);
                m_body += fmt::format("#line {} {}\n", base + lineNumber + 1, sourceNumber);
            } else {
                if (directive && std::regex_match(line, kCode)) {
                    m_sawCode = true;
                }
                m_body += line;
                m_body += "\n";
            }
        }
    }

    fs::path m_includeDir;
    std::string m_version;
    std::vector<std::string> m_extensions;
    std::string m_body;
    std::vector<ShaderSourceFile> m_files;
    std::map<std::string, int> m_numbers;
    int m_nextBase = 0;
    std::vector<std::string> m_stack;
    std::set<std::string> m_done;
    bool m_sawCode = false;
};

}  // namespace

PreprocessedShader preprocessShader(const std::string& text, const std::string& name,
                                    const fs::path& directory, const fs::path& includeDir,
                                    const std::vector<ShaderDefine>& defines) {
    return Preprocessor(includeDir).run(text, name, directory, defines);
}

// ---------------------------------------------------------------------------------------------
// Info logs

namespace {

// Mesa:   0:12(5): error: `x' undeclared
const std::regex kMesaLine(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$)");
// NVIDIA: 0(12) : error C0000: syntax error
const std::regex kNvidiaLine(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
// AMD, Intel on Windows: ERROR: 0:12: 'x' : undeclared identifier
const std::regex kAmdLine(R"(^\s*(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$)");

bool textIsError(const std::string& text) {
    // "error: ...", "preprocessor error: ...", "error C0000: ...", "fatal error C9999: ..."
    static const std::regex error(R"(^(preprocessor\s+|fatal\s+)?error\b.*)", std::regex::icase);
    return std::regex_match(text, error);
}

/// Maps a compiled (source number, line) to the original file and line (see the header).
void locate(int number, int line, const std::vector<ShaderSourceFile>& files, ShaderDiagnostic& d) {
    auto owns = [line](const ShaderSourceFile& f) {
        return line > f.lineBase && line <= f.lineBase + f.lineSpan;
    };
    const bool known = number >= 0 && std::size_t(number) < files.size();
    const ShaderSourceFile* file = nullptr;
    if (known && owns(files[std::size_t(number)])) {
        file = &files[std::size_t(number)];
    } else {
        const auto it = std::find_if(files.begin(), files.end(), owns);
        file = it != files.end() ? &*it : nullptr;
    }
    if (file != nullptr) {
        d.path = file->path;
        d.line = line - file->lineBase;
    } else {
        d.path = known ? files[std::size_t(number)].path : fmt::format("<source {}>", number);
        d.line = line;
    }
}

std::optional<ShaderDiagnostic> parseLogLine(const std::string& line,
                                             const std::vector<ShaderSourceFile>& files) {
    std::smatch m;
    ShaderDiagnostic d;
    int number = 0;
    if (std::regex_match(line, m, kMesaLine)) {
        number = std::stoi(m[1]);
        d.line = std::stoi(m[2]);
        d.column = std::stoi(m[3]);
        d.text = m[4];
        d.isError = textIsError(d.text);
    } else if (std::regex_match(line, m, kNvidiaLine)) {
        number = std::stoi(m[1]);
        d.line = std::stoi(m[2]);
        d.text = m[3];
        d.isError = textIsError(d.text);
    } else if (std::regex_match(line, m, kAmdLine)) {
        number = std::stoi(m[2]);
        d.line = std::stoi(m[3]);
        d.isError = m[1] == "ERROR";
        d.text = fmt::format("{}: {}", d.isError ? "error" : "warning", m[4].str());
    } else {
        return std::nullopt;
    }
    locate(number, d.line, files, d);
    return d;
}

}  // namespace

std::vector<ShaderDiagnostic> parseShaderLog(std::string_view log,
                                             const std::vector<ShaderSourceFile>& files) {
    std::vector<ShaderDiagnostic> out;
    for (const std::string& line : splitLines(std::string(log))) {
        if (auto d = parseLogLine(line, files)) {
            out.push_back(std::move(*d));
        }
    }
    return out;
}

std::string mapShaderLog(std::string_view log, const std::vector<ShaderSourceFile>& files) {
    std::string out;
    for (const std::string& line : splitLines(std::string(log))) {
        if (line.empty()) {
            continue;
        }
        if (auto d = parseLogLine(line, files)) {
            out += d->column > 0
                       ? fmt::format("{}:{}:{}: {}\n", d->path, d->line, d->column, d->text)
                       : fmt::format("{}:{}: {}\n", d->path, d->line, d->text);
        } else {
            out += line + "\n";
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Programs

namespace {

std::string shaderInfoLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

std::string programInfoLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

struct StageInput {
    ShaderStage stage;
    std::string text;
    std::string name;
    fs::path directory;  // For relative includes.
};

/// Compiles one stage; throws with the log mapped to the original files.
GLuint compileStage(const StageInput& input, const PreprocessedShader& source,
                    const std::string& label) {
    const GLuint shader = glCreateShader(glShaderType(input.stage));
    setObjectLabel(GL_SHADER, shader, fmt::format("{} ({})", label, stageName(input.stage)));
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    const std::string log = shaderInfoLog(shader);
    if (ok == GL_TRUE) {
        if (log.find_first_not_of(" \n\r\t") != std::string::npos) {
            spdlog::debug("program '{}', {} shader: {}", label, stageName(input.stage),
                          mapShaderLog(log, source.files));
        }
        return shader;
    }
    glDeleteShader(shader);
    const std::vector<ShaderDiagnostic> diagnostics = parseShaderLog(log, source.files);
    const auto first = std::find_if(diagnostics.begin(), diagnostics.end(),
                                    [](const ShaderDiagnostic& d) { return d.isError; });
    const std::string context =
        fmt::format("{} shader of program '{}' failed to compile; log:\n{}", stageName(input.stage),
                    label, mapShaderLog(log, source.files));
    if (first == diagnostics.end()) {
        throw Error(FileLoc{input.name, 0}, context);
    }
    throw Error(FileLoc{first->path, first->line}, fmt::format("{}\n{}", first->text, context));
}

}  // namespace

void ShaderProgram::DeleteProgram::operator()(GLuint id) const {
    glDeleteProgram(id);
}

ShaderProgram::ShaderProgram(const ProgramDesc& desc) : m_label(desc.label) {
    const fs::path shaderDir = desc.shaderDir.empty() ? shaderDirectory() : desc.shaderDir;
    const fs::path includeDir = shaderDir / "include";
    std::vector<StageInput> inputs;
    for (const fs::path& file : desc.files) {
        const fs::path path = file.is_absolute() ? file : shaderDir / file;
        const std::string name = canonicalName(path);
        const auto stage = stageFromPath(path);
        if (!stage) {
            throw Error(FileLoc{name, 0}, fmt::format("program '{}': cannot tell the shader stage "
                                                      "from the name (expected .vert, .tesc, "
                                                      ".tese, .geom, .frag or .comp, then "
                                                      "optionally .glsl)",
                                                      desc.label));
        }
        inputs.push_back({*stage, readTextFile(path, FileLoc{name, 0}), name, path.parent_path()});
    }
    for (const ShaderSource& source : desc.sources) {
        inputs.push_back({source.stage, source.text, source.name, shaderDir});
    }
    SVOGI_CHECK(!inputs.empty(), "program '{}' has no shader stages", desc.label);
    std::set<ShaderStage> stages;
    for (const StageInput& input : inputs) {
        SVOGI_CHECK(stages.insert(input.stage).second, "program '{}' has two {} shaders",
                    desc.label, stageName(input.stage));
        m_stageNames.push_back(input.name);
    }
    SVOGI_CHECK(!stages.contains(ShaderStage::Compute) || stages.size() == 1,
                "program '{}' mixes a compute shader with graphics stages", desc.label);

    GLuint program = glCreateProgram();
    m_name = detail::UniqueName<DeleteProgram>(program);
    setObjectLabel(GL_PROGRAM, program, desc.label);
    std::vector<GLuint> shaders;
    auto deleteShaders = [&] {
        for (GLuint shader : shaders) {
            glDetachShader(program, shader);
            glDeleteShader(shader);
        }
        shaders.clear();
    };
    std::vector<std::string> texts;  // for the uniform checks
    try {
        for (const StageInput& input : inputs) {
            const PreprocessedShader source =
                preprocessShader(input.text, input.name, input.directory, includeDir, desc.defines);
            shaders.push_back(compileStage(input, source, desc.label));
            if (uniformChecks().enabled)
                texts.push_back(source.text);
            glAttachShader(program, shaders.back());
        }
    } catch (...) {
        deleteShaders();
        throw;
    }
    glLinkProgram(program);
    deleteShaders();  // The linked program keeps what it needs.
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    const std::string log = programInfoLog(program);
    if (ok != GL_TRUE) {
        std::string files;
        for (const std::string& name : m_stageNames) {
            files += fmt::format("{}{}", files.empty() ? "" : ", ", name);
        }
        throw Error(fmt::format("program '{}' failed to link (stages: {}); log:\n{}", desc.label,
                                files, log));
    }
    if (log.find_first_not_of(" \n\r\t") != std::string::npos) {
        spdlog::debug("program '{}' link log: {}", desc.label, log);
    }
    if (uniformChecks().enabled)
        collectUniforms(texts);
}

void ShaderProgram::collectUniforms(const std::vector<std::string>& sources) {
    // What the stages declare: `uniform [precision] TYPE NAME[...] [= ...];` outside line
    // comments, in every branch of the preprocessor (a uniform of an inactive branch is
    // declared, just not active). A scan, not std::regex: programs are compiled by the thousand
    // under the tests, in the sanitizer build too.
    std::unordered_set<std::string> optional;  // opaque types and uniforms with an initializer
    for (const std::string& text : sources) {
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line)) {
            line = line.substr(0, line.find("//"));
            for (std::size_t at = line.find("uniform"); at != std::string::npos;
                 at = line.find("uniform", at + 7)) {
                const bool wordStart =
                    at == 0 || !(std::isalnum(static_cast<unsigned char>(line[at - 1])) ||
                                 line[at - 1] == '_');
                std::istringstream words(line.substr(at + 7));
                std::string type;
                std::string name;
                // Precision and memory qualifiers come before the type.
                static const std::set<std::string> kQualifiers = {
                    "lowp",      "mediump",  "highp",    "readonly",
                    "writeonly", "coherent", "volatile", "restrict"};
                while (words >> type && kQualifiers.contains(type)) {
                }
                words >> name;
                name = name.substr(0, name.find_first_of("[=;, "));
                const auto isIdentifier = [](const std::string& w) {
                    return !w.empty() &&
                           (std::isalpha(static_cast<unsigned char>(w[0])) || w[0] == '_') &&
                           std::all_of(w.begin(), w.end(), [](char c) {
                               return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                           });
                };
                if (!wordStart || !isIdentifier(type) || !isIdentifier(name))
                    continue;  // a block (`uniform Name {`), or a word that ends in "uniform"
                m_declaredUniforms.insert(name);
                const bool opaque = type.find("sampler") != std::string::npos ||
                                    type.find("image") != std::string::npos ||
                                    type == "atomic_uint";
                const std::size_t end = line.find(';', at);
                const bool initialized =
                    line.substr(at, end == std::string::npos ? std::string::npos : end - at)
                        .find('=') != std::string::npos;
                if (opaque || initialized)
                    optional.insert(name);
            }
        }
    }
    // What the program reads: its active uniforms outside blocks.
    GLint count = 0;
    glGetProgramInterfaceiv(id(), GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLenum properties[] = {GL_BLOCK_INDEX, GL_NAME_LENGTH};
        GLint values[2] = {0, 0};
        glGetProgramResourceiv(id(), GL_UNIFORM, static_cast<GLuint>(i), 2, properties, 2, nullptr,
                               values);
        if (values[0] != -1 || values[1] <= 1)
            continue;
        std::string name(static_cast<std::size_t>(values[1]), '\0');
        GLsizei written = 0;  // without the terminating NUL
        glGetProgramResourceName(id(), GL_UNIFORM, static_cast<GLuint>(i), values[1], &written,
                                 name.data());
        name.resize(static_cast<std::size_t>(std::max(written, 0)));
        if (const std::size_t bracket = name.find('['); bracket != std::string::npos)
            name.resize(bracket);
        // Struct members ("a.b") and built-ins are not declared under their own names.
        if (name.starts_with("gl_") || !m_declaredUniforms.contains(name) ||
            optional.contains(name))
            continue;
        m_requiredUniforms.push_back(name);
    }
    m_uniformsComplete = m_requiredUniforms.empty();
}

ShaderProgram ShaderProgram::fromFiles(std::string label, std::vector<fs::path> files,
                                       std::vector<ShaderDefine> defines) {
    ProgramDesc desc;
    desc.label = std::move(label);
    desc.files = std::move(files);
    desc.defines = std::move(defines);
    return ShaderProgram(desc);
}

ShaderProgram ShaderProgram::fromSources(std::string label, std::vector<ShaderSource> sources,
                                         std::vector<ShaderDefine> defines) {
    ProgramDesc desc;
    desc.label = std::move(label);
    desc.sources = std::move(sources);
    desc.defines = std::move(defines);
    return ShaderProgram(desc);
}

void ShaderProgram::use() const {
    if (!m_uniformsComplete && uniformChecks().enabled) {
        std::string unset;
        for (const std::string& name : m_requiredUniforms)
            if (!m_setUniforms.contains(name))
                unset += (unset.empty() ? "" : ", ") + name;
        if (!unset.empty())
            noteUniformProblem(
                fmt::format("program '{}' runs with uniforms never set: {}", m_label, unset));
        m_uniformsComplete = true;  // said once per program
    }
    glUseProgram(id());
}

GLint ShaderProgram::uniformLocation(std::string_view name) const {
    const std::string key(name);
    if (auto it = m_uniformLocations.find(key); it != m_uniformLocations.end()) {
        return it->second;  // set before: recorded then
    }
    const GLint location = glGetUniformLocation(id(), key.c_str());
    if (location < 0) {
        spdlog::debug("program '{}' has no active uniform '{}'", m_label, key);
        if (uniformChecks().enabled && !m_declaredUniforms.contains(key))
            noteUniformProblem(fmt::format(
                "program '{}' sets uniform '{}', which none of its stages declares", m_label, key));
    }
    if (uniformChecks().enabled)
        m_setUniforms.insert(key);
    m_uniformLocations.emplace(key, location);
    return location;
}

void ShaderProgram::setUniform(std::string_view name, int value) {
    glProgramUniform1i(id(), uniformLocation(name), value);
}
void ShaderProgram::setUniform(std::string_view name, unsigned value) {
    glProgramUniform1ui(id(), uniformLocation(name), value);
}
void ShaderProgram::setUniform(std::string_view name, std::span<const unsigned> values) {
    glProgramUniform1uiv(id(), uniformLocation(name), static_cast<GLsizei>(values.size()),
                         values.data());
}
void ShaderProgram::setUniform(std::string_view name, float value) {
    glProgramUniform1f(id(), uniformLocation(name), value);
}
void ShaderProgram::setUniform(std::string_view name, const glm::vec2& value) {
    glProgramUniform2fv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::vec3& value) {
    glProgramUniform3fv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::vec4& value) {
    glProgramUniform4fv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::ivec2& value) {
    glProgramUniform2iv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::ivec3& value) {
    glProgramUniform3iv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::ivec4& value) {
    glProgramUniform4iv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::uvec2& value) {
    glProgramUniform2uiv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::uvec3& value) {
    glProgramUniform3uiv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::uvec4& value) {
    glProgramUniform4uiv(id(), uniformLocation(name), 1, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::mat3& value) {
    glProgramUniformMatrix3fv(id(), uniformLocation(name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::setUniform(std::string_view name, const glm::mat4& value) {
    glProgramUniformMatrix4fv(id(), uniformLocation(name), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::checkUniformBlock(const UniformBlockLayout& layout) const {
    const std::string block(layout.block);
    const GLuint index = glGetProgramResourceIndex(id(), GL_UNIFORM_BLOCK, block.c_str());
    SVOGI_CHECK(index != GL_INVALID_INDEX, "program '{}' has no active uniform block '{}'", m_label,
                block);
    const GLenum blockProperties[] = {GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES};
    GLint blockValues[2] = {0, 0};
    glGetProgramResourceiv(id(), GL_UNIFORM_BLOCK, index, 2, blockProperties, 2, nullptr,
                           blockValues);
    SVOGI_CHECK(static_cast<std::size_t>(blockValues[0]) == layout.size,
                "program '{}': uniform block '{}' is {} bytes in GLSL and {} in C++", m_label,
                block, blockValues[0], layout.size);
    // Every member of a std140 block is active, so the two lists are the same length.
    SVOGI_CHECK(static_cast<std::size_t>(blockValues[1]) == layout.members.size(),
                "program '{}': uniform block '{}' has {} members in GLSL and {} in C++", m_label,
                block, blockValues[1], layout.members.size());
    std::vector<GLint> variables(static_cast<std::size_t>(blockValues[1]));
    const GLenum activeVariables = GL_ACTIVE_VARIABLES;
    glGetProgramResourceiv(id(), GL_UNIFORM_BLOCK, index, 1, &activeVariables, blockValues[1],
                           nullptr, variables.data());
    for (const GLint variable : variables) {
        const GLenum properties[] = {GL_OFFSET, GL_NAME_LENGTH};
        GLint values[2] = {0, 0};
        glGetProgramResourceiv(id(), GL_UNIFORM, static_cast<GLuint>(variable), 2, properties, 2,
                               nullptr, values);
        std::string name(static_cast<std::size_t>(std::max(values[1], 1)), '\0');
        GLsizei written = 0;  // without the terminating NUL
        glGetProgramResourceName(id(), GL_UNIFORM, static_cast<GLuint>(variable), values[1],
                                 &written, name.data());
        name.resize(static_cast<std::size_t>(std::max(written, 0)));
        const auto member =
            std::find_if(layout.members.begin(), layout.members.end(),
                         [&](const UniformBlockMember& m) { return m.name == name; });
        SVOGI_CHECK(member != layout.members.end(),
                    "program '{}': uniform block '{}' has member '{}', which the C++ struct's "
                    "table does not list",
                    m_label, block, name);
        SVOGI_CHECK(static_cast<std::size_t>(values[0]) == member->offset,
                    "program '{}': uniform block '{}' has '{}' at byte {} in GLSL and {} in C++",
                    m_label, block, name, values[0], member->offset);
    }
}

glm::ivec3 ShaderProgram::workGroupSize() const {
    GLint size[3] = {0, 0, 0};
    glGetProgramiv(id(), GL_COMPUTE_WORK_GROUP_SIZE, size);
    return {size[0], size[1], size[2]};
}

void ShaderProgram::dispatch(const glm::uvec3& groups) const {
    use();
    glDispatchCompute(groups.x, groups.y, groups.z);
}

void ShaderProgram::dispatchInvocations(const glm::uvec3& invocations) const {
    const glm::uvec3 local(workGroupSize());
    SVOGI_CHECK(local.x > 0 && local.y > 0 && local.z > 0, "program '{}' is not a compute program",
                m_label);
    dispatch((invocations + local - 1u) / local);
}

}  // namespace svogi
