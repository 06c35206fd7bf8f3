#include "core/io/load_mtl.hpp"

#include "core/io/load_common.hpp"
#include "core/io/load_texture.hpp"
#include "core/io/text_reader.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

namespace svogi {

namespace {

// What an MTL statement said, kept until the material is complete: roughness and alpha
// depend on several statements in any order.
struct MtlState {
    uint32_t material = 0;
    std::optional<float> ns, pr, d, tr;
    bool hasAlphaMap = false;
};

void finishMaterial(const MtlState& state, Material& m) {
    if (state.pr) {
        m.roughness = std::clamp(*state.pr, 0.0f, 1.0f);
    } else if (state.ns) {
        // Blinn-Phong exponent to GGX roughness: alpha^2 = 2 / (Ns + 2), roughness = alpha.
        m.roughness = std::sqrt(2.0f / (std::max(*state.ns, 0.0f) + 2.0f));
    }
    float alpha = 1.0f;
    if (state.d) {
        alpha = *state.d;
    } else if (state.tr) {
        alpha = 1.0f - *state.tr;
    }
    m.baseColorFactor.a = std::clamp(alpha, 0.0f, 1.0f);
    if (m.baseColorFactor.a < 1.0f) {
        m.alphaMode = AlphaMode::Blend;
    } else if (state.hasAlphaMap) {
        // A cut-out map (leaves, chains): the base colour texture's alpha is the best stand-in.
        m.alphaMode = AlphaMode::Mask;
    }
}

// Kd/Ke: "r [g b]" (g and b default to r).
glm::vec3 parseColour(const TextReader& reader, const std::vector<std::string_view>& tokens) {
    if (tokens.size() < 2)
        reader.fail(fmt::format("'{}' needs a colour", printableText(tokens[0])));
    if (tokens[1] == "spectral" || tokens[1] == "xyz")
        reader.fail(fmt::format("'{} {}' colours are not supported", printableText(tokens[0]),
                                printableText(tokens[1])));
    const float r = reader.parseFloat(tokens[1]);
    if (tokens.size() < 4)
        return glm::vec3(r);
    return {r, reader.parseFloat(tokens[2]), reader.parseFloat(tokens[3])};
}

float parseScalar(const TextReader& reader, const std::vector<std::string_view>& tokens) {
    // "d -halo 0.5": the option changes how, not how much.
    const size_t i = tokens.size() > 2 && tokens[1] == "-halo" ? 2 : 1;
    if (tokens.size() <= i)
        reader.fail(fmt::format("'{}' needs a value", printableText(tokens[0])));
    return reader.parseFloat(tokens[i]);
}

// The file name of a map_* statement, after its options ("-s 1 1 1 -clamp on file.png").
std::string_view mapFileName(const TextReader& reader, std::string_view rest,
                             const std::vector<std::string_view>& tokens) {
    size_t i = 1;
    while (i + 1 < tokens.size() && tokens[i].size() > 1 && tokens[i][0] == '-') {
        const std::string_view opt = tokens[i++];
        if (opt == "-o" || opt == "-s" || opt == "-t") {
            // Up to three numbers follow.
            for (int k = 0; k < 3 && i + 1 < tokens.size(); ++k, ++i) {
                const char c = tokens[i][0];
                if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' ||
                      c == '.'))
                    break;
            }
        } else if (opt == "-mm") {
            i += 2;
        } else {
            ++i;  // -blendu, -blendv, -bm, -boost, -cc, -clamp, -imfchan, -texres, -type
        }
    }
    if (i >= tokens.size())
        reader.fail(fmt::format("'{}' needs a file name", printableText(tokens[0])));
    return trimBlanks(rest.substr(static_cast<size_t>(tokens[i].data() - rest.data())));
}

int loadMapTexture(const TextReader& reader, const std::filesystem::path& mtlPath,
                   std::string_view name, ObjMaterials& out) {
    std::string file(name);
    std::replace(file.begin(), file.end(), '\\', '/');  // written on Windows
    const std::filesystem::path texturePath = (mtlPath.parent_path() / file).lexically_normal();
    const auto it = out.textureByPath.find(texturePath.string());
    if (it != out.textureByPath.end())
        return it->second;
    // A name the fuzz harness found can be anything: a directory, a device, too long a path.
    if (const auto why = whyNotAnInputFile(texturePath))
        reader.fail(
            fmt::format("texture file '{}': {}", printableText(texturePath.string(), 300), *why));
    Texture texture = loadTextureFile(texturePath);
    texture.name = file;
    const int index = static_cast<int>(out.scene.textures.size());
    out.scene.textures.push_back(std::move(texture));
    out.textureByPath.emplace(texturePath.string(), index);
    return index;
}

}  // namespace

void loadMtl(const std::filesystem::path& path, ObjMaterials& out) {
    const std::string text = readInputFile(path);
    TextReader reader(path.string(), text);
    std::vector<MtlState> states;
    std::vector<std::string_view> tokens;
    std::string_view line;
    while (reader.nextLine(line)) {
        const std::string_view content = stripComment(line);
        splitTokens(content, tokens);
        if (tokens.empty())
            continue;
        const std::string_view key = tokens[0];
        const std::string_view rest = trimBlanks(content.substr(key.size()));
        if (key == "newmtl") {
            if (rest.empty())
                reader.fail("'newmtl' needs a name");
            MtlState state;
            state.material = static_cast<uint32_t>(out.scene.materials.size());
            out.scene.materials.push_back(makeDefaultMaterial(std::string(rest)));
            out.byName[std::string(rest)] = state.material;
            states.push_back(state);
            continue;
        }
        if (states.empty())
            continue;  // statements before the first newmtl describe nothing
        MtlState& state = states.back();
        Material& m = out.scene.materials[state.material];
        if (key == "Kd") {
            const glm::vec3 kd = parseColour(reader, tokens);
            m.baseColorFactor = glm::vec4(kd, m.baseColorFactor.a);
        } else if (key == "Ke") {
            // glTF keeps emissiveFactor in [0, 1] and the scale in emissiveStrength.
            const glm::vec3 ke = parseColour(reader, tokens);
            const float peak = std::max(ke.r, std::max(ke.g, ke.b));
            m.emissiveStrength = peak > 1.0f ? peak : 1.0f;
            m.emissiveFactor = ke / m.emissiveStrength;
        } else if (key == "d") {
            state.d = parseScalar(reader, tokens);
        } else if (key == "Tr") {
            state.tr = parseScalar(reader, tokens);
        } else if (key == "Ns") {
            state.ns = parseScalar(reader, tokens);
        } else if (key == "Pr") {
            state.pr = parseScalar(reader, tokens);
        } else if (key == "Pm") {
            m.metallic = std::clamp(parseScalar(reader, tokens), 0.0f, 1.0f);
        } else if (key == "map_Kd") {
            m.baseColorTexture.texture =
                loadMapTexture(reader, path, mapFileName(reader, rest, tokens), out);
        } else if (key == "map_d") {
            state.hasAlphaMap = true;
        }
        // Everything else (Ka, Ks, illum, bump, ...) has no place in the metallic-roughness
        // model and is ignored.
    }
    for (const MtlState& state : states)
        finishMaterial(state, out.scene.materials[state.material]);
}

}  // namespace svogi
