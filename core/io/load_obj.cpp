// Wavefront OBJ: v, vn, vt, f (v, v/t, v//n, v/t/n, negative indices), o/g, usemtl, mtllib.
// One Mesh per (group, material) in order of first appearance; polygons are fan-triangulated.
// Texture coordinates are flipped to glTF's convention (v = 0 at the top of the image).

#include "core/error.hpp"
#include "core/io/load_common.hpp"
#include "core/io/load_mtl.hpp"
#include "core/io/scene_loader.hpp"
#include "core/io/text_reader.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <utility>

namespace svogi {

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// One corner of a face: indices into the file's v, vt, vn lists (kNone when absent).
struct Corner {
    uint32_t v = kNone;
    uint32_t t = kNone;
    uint32_t n = kNone;
    bool operator==(const Corner&) const = default;
};

struct CornerHash {
    size_t operator()(const Corner& c) const {
        uint64_t h = c.v * 0x9E3779B97F4A7C15ull;
        h ^= (uint64_t{c.t} + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
        h ^= (uint64_t{c.n} + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2));
        return static_cast<size_t>(h);
    }
};

// A mesh being built: corners seen so far map to its vertices.
struct MeshBuilder {
    Mesh mesh;
    std::unordered_map<Corner, uint32_t, CornerHash> vertices;
    bool missingNormal = false;
    bool anyUv = false;
};

class ObjLoader {
  public:
    ObjLoader(const std::filesystem::path& path, const std::string& text)
        : m_path(path), m_reader(path.string(), text), m_materials{m_scene, {}, {}} {}

    Scene load();

  private:
    void parseStatement(std::string_view content);
    void parseFace();
    uint32_t resolve(std::string_view token, size_t count, const char* what) const;
    Corner parseCorner(std::string_view token) const;
    void useMaterial(std::string_view name);
    void loadLibraries(std::string_view rest);
    uint32_t materialIndex();
    MeshBuilder& currentBuilder();

    std::filesystem::path m_path;
    TextReader m_reader;
    Scene m_scene;
    ObjMaterials m_materials;
    std::vector<glm::vec3> m_positions;
    std::vector<glm::vec3> m_normals;
    std::vector<glm::vec2> m_uvs;
    std::vector<MeshBuilder> m_builders;
    std::map<std::pair<std::string, uint32_t>, size_t> m_builderIndex;
    std::string m_group;
    uint32_t m_material = kNone;  // kNone: no usemtl yet
    size_t m_current = kNone;     // index into m_builders, kNone when group or material changed
    std::vector<std::string_view> m_tokens;
    std::vector<uint32_t> m_polygon;
};

Scene ObjLoader::load() {
    std::string_view line;
    while (m_reader.nextLine(line)) {
        const std::string_view content = stripComment(line);
        if (!content.empty())
            parseStatement(content);
    }
    m_scene.name = m_path.stem().string();
    m_scene.source = m_path;
    for (MeshBuilder& b : m_builders) {
        if (b.missingNormal)
            b.mesh.normals.clear();  // finishScene computes them all
        if (!b.anyUv)
            b.mesh.uvs.clear();
        m_scene.meshes.push_back(std::move(b.mesh));
    }
    if (m_scene.materials.empty())
        m_scene.materials.push_back(makeDefaultMaterial());
    finishScene(m_scene);
    return std::move(m_scene);
}

void ObjLoader::parseStatement(std::string_view content) {
    splitTokens(content, m_tokens);
    const std::string_view key = m_tokens[0];
    const std::string_view rest = trimBlanks(content.substr(key.size()));
    const auto number = [&](size_t i) { return m_reader.parseFloat(m_tokens[i]); };
    if (key == "v") {
        if (m_tokens.size() < 4)
            m_reader.fail("'v' needs 3 coordinates");
        const glm::vec3 p{number(1), number(2), number(3)};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            m_reader.fail(fmt::format("non-finite vertex position ({}, {}, {})", p.x, p.y, p.z));
        m_positions.push_back(p);
    } else if (key == "vn") {
        if (m_tokens.size() < 4)
            m_reader.fail("'vn' needs 3 coordinates");
        m_normals.push_back(glm::vec3{number(1), number(2), number(3)});
    } else if (key == "vt") {
        if (m_tokens.size() < 2)
            m_reader.fail("'vt' needs a coordinate");
        const float v = m_tokens.size() > 2 ? number(2) : 0.0f;
        m_uvs.push_back(glm::vec2{number(1), 1.0f - v});
    } else if (key == "f") {
        parseFace();
    } else if (key == "o" || key == "g") {
        m_group = std::string(rest);
        m_current = kNone;
    } else if (key == "usemtl") {
        useMaterial(rest);
    } else if (key == "mtllib") {
        loadLibraries(rest);
    }
    // Everything else (s, l, p, curves, ...) has no triangles to give.
}

uint32_t ObjLoader::resolve(std::string_view token, size_t count, const char* what) const {
    const int64_t i = m_reader.parseInt(token);
    if (i == 0)
        m_reader.fail(fmt::format("{} 0 is invalid (OBJ indices start at 1)", what));
    // Negative indices count back from the last element defined so far.
    const int64_t n = static_cast<int64_t>(count);
    const int64_t index = i > 0 ? i - 1 : n + i;
    if (index < 0 || index >= n)
        m_reader.fail(fmt::format("{} {} is out of range ({} defined)", what, i, count));
    return static_cast<uint32_t>(index);
}

Corner ObjLoader::parseCorner(std::string_view token) const {
    Corner c;
    const size_t s1 = token.find('/');
    const std::string_view vPart = token.substr(0, s1);
    if (vPart.empty())
        m_reader.fail(fmt::format("malformed face vertex '{}'", printableText(token)));
    c.v = resolve(vPart, m_positions.size(), "vertex index");
    if (s1 == std::string_view::npos)
        return c;
    const size_t s2 = token.find('/', s1 + 1);
    const std::string_view tPart =
        token.substr(s1 + 1, s2 == token.npos ? token.npos : s2 - s1 - 1);
    if (!tPart.empty())
        c.t = resolve(tPart, m_uvs.size(), "texture coordinate index");
    if (s2 == std::string_view::npos)
        return c;
    const std::string_view nPart = token.substr(s2 + 1);
    if (nPart.find('/') != std::string_view::npos)
        m_reader.fail(fmt::format("malformed face vertex '{}'", printableText(token)));
    if (!nPart.empty())
        c.n = resolve(nPart, m_normals.size(), "normal index");
    return c;
}

void ObjLoader::parseFace() {
    if (m_tokens.size() < 4)
        m_reader.fail(fmt::format("face has {} vertices, at least 3 needed", m_tokens.size() - 1));
    MeshBuilder& b = currentBuilder();
    m_polygon.clear();
    for (size_t i = 1; i < m_tokens.size(); ++i) {
        const Corner c = parseCorner(m_tokens[i]);
        const auto [it, added] =
            b.vertices.try_emplace(c, static_cast<uint32_t>(b.mesh.positions.size()));
        if (added) {
            b.mesh.positions.push_back(m_positions[c.v]);
            b.mesh.normals.push_back(c.n == kNone ? glm::vec3(0.0f) : m_normals[c.n]);
            b.mesh.uvs.push_back(c.t == kNone ? glm::vec2(0.0f) : m_uvs[c.t]);
            b.missingNormal = b.missingNormal || c.n == kNone;
            b.anyUv = b.anyUv || c.t != kNone;
        }
        m_polygon.push_back(it->second);
    }
    for (size_t i = 1; i + 1 < m_polygon.size(); ++i) {
        b.mesh.indices.push_back(m_polygon[0]);
        b.mesh.indices.push_back(m_polygon[i]);
        b.mesh.indices.push_back(m_polygon[i + 1]);
    }
}

uint32_t ObjLoader::materialIndex() {
    if (m_material == kNone) {
        // Faces before any usemtl.
        const auto it = m_materials.byName.find("default");
        if (it != m_materials.byName.end()) {
            m_material = it->second;
        } else {
            m_material = static_cast<uint32_t>(m_scene.materials.size());
            m_scene.materials.push_back(makeDefaultMaterial());
            m_materials.byName.emplace("default", m_material);
        }
    }
    return m_material;
}

MeshBuilder& ObjLoader::currentBuilder() {
    if (m_current == kNone) {
        const auto key = std::make_pair(m_group, materialIndex());
        const auto [it, added] = m_builderIndex.try_emplace(key, m_builders.size());
        if (added) {
            m_builders.emplace_back();
            Mesh& mesh = m_builders.back().mesh;
            mesh.name = m_group.empty() ? m_path.stem().string() : m_group;
            mesh.material = key.second;
        }
        m_current = it->second;
    }
    return m_builders[m_current];
}

void ObjLoader::useMaterial(std::string_view name) {
    if (name.empty())
        m_reader.fail("'usemtl' needs a material name");
    const std::string key(name);
    const auto it = m_materials.byName.find(key);
    if (it != m_materials.byName.end()) {
        m_material = it->second;
    } else {
        spdlog::warn("{}: material '{}' is not defined; using a white one",
                     m_reader.loc().toString(), printableText(key));
        m_material = static_cast<uint32_t>(m_scene.materials.size());
        m_scene.materials.push_back(makeDefaultMaterial(key));
        m_materials.byName.emplace(key, m_material);
    }
    m_current = kNone;
}

void ObjLoader::loadLibraries(std::string_view rest) {
    if (rest.empty())
        m_reader.fail("'mtllib' needs a file name");
    // One name with blanks in it, or several names.
    std::vector<std::string_view> names{rest};
    if (whyNotAnInputFile(m_path.parent_path() / std::string(rest)))
        splitTokens(rest, names);
    for (const std::string_view name : names) {
        const std::filesystem::path mtl = m_path.parent_path() / std::string(name);
        const std::optional<std::string> why = whyNotAnInputFile(mtl);
        if (why == "file not found") {
            spdlog::warn("{}: material library '{}' not found; using default materials",
                         m_reader.loc().toString(), printableText(mtl.string(), 300));
            continue;
        }
        // Said here, with this file's line: "mtllib /" or a name too long (found by the fuzz
        // harness) would otherwise be an error about the library alone, or no svogi::Error.
        if (why)
            m_reader.fail(
                fmt::format("material library '{}' {}", printableText(mtl.string(), 300), *why));
        loadMtl(mtl, m_materials);
    }
}

}  // namespace

Scene loadObj(const std::filesystem::path& path) {
    const std::string text = readInputFile(path);
    return ObjLoader(path, text).load();
}

}  // namespace svogi
