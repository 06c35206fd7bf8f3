// OFF (Geomview's Object File Format, as CGAL's data sets use it), ASCII: a header keyword
// ([ST][C][N]OFF), the counts "nv nf [ne]" (on the header line or the next), nv vertex lines
// "x y z [nx ny nz] [colour] [s t]" and nf face lines "n i0 ... i(n-1) [colour]". '#' starts
// a comment. Polygons are fan-triangulated.

#include "core/error.hpp"
#include "core/io/load_common.hpp"
#include "core/io/scene_loader.hpp"
#include "core/io/text_reader.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace svogi {

namespace {

struct OffHeader {
    bool normals = false;
    bool colours = false;
    bool uvs = false;
    int64_t vertexCount = 0;
    int64_t faceCount = 0;
};

// The next line with something on it besides a comment, split into tokens.
bool nextContentLine(TextReader& reader, std::vector<std::string_view>& tokens) {
    std::string_view line;
    while (reader.nextLine(line)) {
        splitTokens(stripComment(line), tokens);
        if (!tokens.empty())
            return true;
    }
    return false;
}

OffHeader parseHeader(TextReader& reader, std::vector<std::string_view>& tokens) {
    OffHeader h;
    if (!nextContentLine(reader, tokens))
        reader.fail("empty file, expected an 'OFF' header");
    std::string_view keyword = tokens[0];
    if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
        reader.fail(fmt::format("not an OFF file: the header is '{}', expected 'OFF'",
                                printableText(keyword)));
    keyword.remove_suffix(3);
    if (keyword.starts_with("ST")) {
        h.uvs = true;
        keyword.remove_prefix(2);
    }
    if (keyword.starts_with("C")) {
        h.colours = true;
        keyword.remove_prefix(1);
    }
    if (keyword.starts_with("N")) {
        h.normals = true;
        keyword.remove_prefix(1);
    }
    if (!keyword.empty())
        reader.fail(
            fmt::format("unsupported OFF variant '{}' (4D and nD vertices are not "
                        "supported)",
                        printableText(tokens[0])));
    size_t first = 1;  // where the counts start
    if (tokens.size() > 1 && tokens[1] == "BINARY")
        reader.fail("binary OFF is not supported");
    if (tokens.size() == 1) {
        if (!nextContentLine(reader, tokens))
            reader.fail("missing the counts line 'nv nf ne'");
        first = 0;
    }
    if (tokens.size() - first < 2)
        reader.fail("the counts line needs the vertex and face counts 'nv nf [ne]'");
    h.vertexCount = reader.parseInt(tokens[first]);
    h.faceCount = reader.parseInt(tokens[first + 1]);
    if (h.vertexCount < 0 || h.faceCount < 0)
        reader.fail(fmt::format("negative counts {} {}", h.vertexCount, h.faceCount));
    // The shortest vertex line is "0 0 0\n", the shortest face line "0\n": refuse counts
    // that the rest of the file cannot hold before allocating for them.
    const uint64_t left = reader.rest().size() + 1;
    if (static_cast<uint64_t>(h.vertexCount) > left / 6 ||
        static_cast<uint64_t>(h.faceCount) > left / 2 ||
        static_cast<uint64_t>(h.vertexCount) * 6 + static_cast<uint64_t>(h.faceCount) * 2 > left)
        reader.fail(
            fmt::format("the header claims {} vertices and {} faces, more than the "
                        "{} bytes left in the file hold (truncated or corrupt file)",
                        h.vertexCount, h.faceCount, left - 1));
    return h;
}

}  // namespace

Scene loadOff(const std::filesystem::path& path) {
    const std::string text = readInputFile(path);
    TextReader reader(path.string(), text);
    std::vector<std::string_view> tokens;
    const OffHeader h = parseHeader(reader, tokens);

    Mesh mesh;
    mesh.name = path.stem().string();
    const size_t nv = static_cast<size_t>(h.vertexCount);
    mesh.positions.resize(nv);
    if (h.normals)
        mesh.normals.resize(nv);
    if (h.uvs)
        mesh.uvs.resize(nv);
    const size_t needed = 3 + (h.normals ? 3 : 0) + (h.uvs ? 2 : 0);
    for (size_t v = 0; v < nv; ++v) {
        if (!nextContentLine(reader, tokens))
            reader.fail(fmt::format("unexpected end of file: {} of {} vertices read", v, nv));
        if (tokens.size() < needed)
            reader.fail(fmt::format("vertex {} has {} values, expected at least {}", v,
                                    tokens.size(), needed));
        const glm::vec3 p{reader.parseFloat(tokens[0]), reader.parseFloat(tokens[1]),
                          reader.parseFloat(tokens[2])};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            reader.fail(fmt::format("non-finite vertex position ({}, {}, {})", p.x, p.y, p.z));
        mesh.positions[v] = p;
        if (h.normals)
            mesh.normals[v] = {reader.parseFloat(tokens[3]), reader.parseFloat(tokens[4]),
                               reader.parseFloat(tokens[5])};
        if (h.uvs) {
            // Texture coordinates close the line, after any colour; flipped to glTF's v.
            const size_t s = tokens.size() - 2;
            mesh.uvs[v] = {reader.parseFloat(tokens[s]), 1.0f - reader.parseFloat(tokens[s + 1])};
        }
    }

    size_t skipped = 0;
    std::vector<uint32_t> polygon;
    for (int64_t f = 0; f < h.faceCount; ++f) {
        if (!nextContentLine(reader, tokens))
            reader.fail(fmt::format("unexpected end of file: {} of {} faces read", f, h.faceCount));
        const int64_t n = reader.parseInt(tokens[0]);
        if (n < 0 || static_cast<uint64_t>(n) > tokens.size() - 1)
            reader.fail(
                fmt::format("face {} claims {} vertices but lists {}", f, n, tokens.size() - 1));
        polygon.clear();
        for (size_t k = 1; k <= static_cast<size_t>(n); ++k) {
            const int64_t i = reader.parseInt(tokens[k]);
            if (i < 0 || static_cast<uint64_t>(i) >= nv)
                reader.fail(fmt::format("vertex index {} is out of range ({} vertices)", i, nv));
            polygon.push_back(static_cast<uint32_t>(i));
        }
        if (polygon.size() < 3) {
            ++skipped;
            continue;
        }
        for (size_t k = 1; k + 1 < polygon.size(); ++k) {
            mesh.indices.push_back(polygon[0]);
            mesh.indices.push_back(polygon[k]);
            mesh.indices.push_back(polygon[k + 1]);
        }
    }
    if (skipped > 0)
        spdlog::warn("{}: skipped {} faces with fewer than 3 vertices", path.string(), skipped);

    Scene scene;
    scene.name = path.stem().string();
    scene.source = path;
    scene.meshes.push_back(std::move(mesh));
    scene.materials.push_back(makeDefaultMaterial());
    finishScene(scene);
    return scene;
}

}  // namespace svogi
