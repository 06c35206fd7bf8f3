#include "core/io/mitsuba_textures.hpp"

#include "core/io/image.hpp"
#include "core/output_files.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>

namespace svogi {

namespace fs = std::filesystem;

namespace {

std::uint8_t encodeSrgb(float linear) {
    return static_cast<std::uint8_t>(std::lround(linearToSrgb(linear) * 255.0f));
}

std::size_t texelCount(const Texture& t) {
    return static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height);
}

// The texel's channel as data, c / 255 (core/scene/texture_sampling.hpp's linear decode).
float linearChannel(const Texture& t, std::size_t texel, int channel) {
    return static_cast<float>(t.rgba8[texel * 4 + static_cast<std::size_t>(channel)]) / 255.0f;
}

// Mitsuba's <matrix> is row-major and 4x4; its bitmap takes the 2D affine part of rows and
// columns 0, 1 and 3 (Transform4f::extract), so u and v's translation goes in column 3.
std::string uvMatrixValue(const glm::mat3& m) {
    const float rows[4][4] = {{m[0][0], m[1][0], 0.0f, m[2][0]},
                              {m[0][1], m[1][1], 0.0f, m[2][1]},
                              {0.0f, 0.0f, 1.0f, 0.0f},
                              {0.0f, 0.0f, 0.0f, 1.0f}};
    std::string s;
    for (const auto& row : rows)
        for (float v : row)
            s += fmt::format("{}{:.9g}", s.empty() ? "" : " ", v);
    return s;
}

const char* wrapName(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge:
            return "clamp-to-edge";
        case TextureWrap::MirroredRepeat:
            return "mirrored repeat";
        case TextureWrap::Repeat:
            break;
    }
    return "repeat";
}

}  // namespace

glm::mat3 textureTransformMatrix(const TextureRef& ref) {
    // Read off TextureRef::transformUv (affine: its images of the origin and the two unit
    // vectors), so that the exported map cannot differ from the renderer's rule.
    const glm::vec2 origin = ref.transformUv({0.0f, 0.0f});
    return glm::mat3(glm::vec3(ref.transformUv({1.0f, 0.0f}) - origin, 0.0f),
                     glm::vec3(ref.transformUv({0.0f, 1.0f}) - origin, 0.0f),
                     glm::vec3(origin, 1.0f));
}

const char* mitsubaWrapMode(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge:
            return "clamp";
        case TextureWrap::MirroredRepeat:
            return "mirror";
        case TextureWrap::Repeat:
            break;
    }
    return "repeat";
}

const char* mitsubaFilterType(TextureFilter filter) {
    return filter == TextureFilter::Nearest ? "nearest" : "bilinear";
}

std::string mitsubaBitmapXml(const std::string& parameter, const std::string& file,
                             const TextureRef& ref, bool raw, bool nearest) {
    std::string body = fmt::format(R"(<string name="filename" value="{}"/>)", file);
    if (raw)
        body += R"(<boolean name="raw" value="true"/>)";
    body += fmt::format(R"(<string name="filter_type" value="{}"/>)",
                        nearest ? "nearest" : mitsubaFilterType(ref.magFilter));
    body += fmt::format(R"(<string name="wrap_mode" value="{}"/>)", mitsubaWrapMode(ref.wrapS));
    if (ref.hasTransform())
        body += fmt::format(R"(<transform name="to_uv"><matrix value="{}"/></transform>)",
                            uvMatrixValue(textureTransformMatrix(ref)));
    return fmt::format(R"(<texture type="bitmap" name="{}">{}</texture>)", parameter, body);
}

std::vector<std::string> mitsubaSamplerLimits(const TextureRef& ref, const std::string& use) {
    std::vector<std::string> limits;
    if (ref.wrapS != ref.wrapT)
        limits.push_back(fmt::format(
            "{}: wrapS {} and wrapT {} differ; Mitsuba's bitmap has one wrap mode, the reference "
            "wraps both axes as wrapS",
            use, wrapName(ref.wrapS), wrapName(ref.wrapT)));
    // The reference's pixel samples average a minified texture, as svogi's linear mip
    // filtering does; only nearest minification (with bilinear magnification) differs.
    if (ref.minFilter == TextureFilter::Nearest && ref.magFilter != TextureFilter::Nearest)
        limits.push_back(fmt::format(
            "{}: minFilter nearest differs from magFilter bilinear; Mitsuba's bitmap has one "
            "filter (the magFilter's) and no mip maps: the reference minifies by averaging",
            use));
    return limits;
}

MitsubaTextureWriter::MitsubaTextureWriter(const Scene& scene, const fs::path& folder,
                                           OutputFiles& files)
    : m_scene(scene), m_folder(folder), m_files(files) {}

const Texture& MitsubaTextureWriter::textureOf(const TextureRef& ref) const {
    return m_scene.textures[static_cast<std::size_t>(ref.texture)];
}

void MitsubaTextureWriter::writePng(const std::string& name, int width, int height, int channels,
                                    const std::vector<std::uint8_t>& bytes) {
    const fs::path path = m_folder / name;
    m_files.write(path, encodePng8(path, width, height, channels, bytes));
    m_written.insert(name);
}

void MitsubaTextureWriter::writeExr(const std::string& name, int width, int height,
                                    const std::vector<float>& rgba) {
    const fs::path path = m_folder / name;
    Image image(width, height);
    std::copy(rgba.begin(), rgba.end(), image.data());
    m_files.write(path, encodeImage(path, image));
    m_written.insert(name);
}

std::string MitsubaTextureWriter::baseColor(int material, const glm::vec3& tint,
                                            const std::string& key) {
    const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
    const Texture& t = textureOf(m.baseColorTexture);
    const glm::vec3 f = glm::vec3(m.baseColorFactor) * tint;
    const bool white = f == glm::vec3(1.0f);
    const bool tinted = tint != glm::vec3(1.0f);
    const std::string name =
        white    ? fmt::format("textures/texture_{}.png", m.baseColorTexture.texture)
        : tinted ? fmt::format("textures/material_{}_{}_base.png", material, key)
                 : fmt::format("textures/material_{}_base.png", material);
    if (written(name))
        return name;
    const std::size_t n = texelCount(t);
    std::vector<std::uint8_t> rgb(n * 3);
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const std::uint8_t byte = t.rgba8[i * 4 + static_cast<std::size_t>(c)];
            rgb[i * 3 + static_cast<std::size_t>(c)] =
                white ? byte : encodeSrgb(srgbToLinear(byte / 255.0f) * f[c]);
        }
    writePng(name, t.width, t.height, 3, rgb);
    return name;
}

std::string MitsubaTextureWriter::alphaMask(int material) {
    const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
    const Texture& t = textureOf(m.baseColorTexture);
    const std::string name = fmt::format("textures/material_{}_mask.png", material);
    if (written(name))
        return name;
    const std::size_t n = texelCount(t);
    std::vector<std::uint8_t> grey(n);
    for (std::size_t i = 0; i < n; ++i)
        grey[i] = linearChannel(t, i, 3) * m.baseColorFactor.a >= m.alphaCutoff ? 255 : 0;
    writePng(name, t.width, t.height, 1, grey);
    return name;
}

std::string MitsubaTextureWriter::emission(int material) {
    const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
    const Texture& t = textureOf(m.emissiveTexture);
    const std::string name = fmt::format("textures/material_{}_emission.exr", material);
    if (written(name))
        return name;
    const glm::vec3 e = m.emission();
    const std::size_t n = texelCount(t);
    std::vector<float> rgba(n * 4, 1.0f);
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            rgba[i * 4 + static_cast<std::size_t>(c)] = srgbToLinear(linearChannel(t, i, c)) * e[c];
    writeExr(name, t.width, t.height, rgba);
    return name;
}

std::string MitsubaTextureWriter::roughnessOrMetallic(int material, bool metallic) {
    const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
    const Texture& t = textureOf(m.metallicRoughnessTexture);
    const std::string name =
        fmt::format("textures/material_{}_{}.exr", material, metallic ? "metallic" : "roughness");
    if (written(name))
        return name;
    const float factor = metallic ? m.metallic : m.roughness;
    const int channel = metallic ? 2 : 1;  // glTF: G roughness, B metallic
    const std::size_t n = texelCount(t);
    std::vector<float> rgba(n * 4, 1.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const float v = linearChannel(t, i, channel) * factor;
        for (int c = 0; c < 3; ++c)
            rgba[i * 4 + static_cast<std::size_t>(c)] = v;
    }
    writeExr(name, t.width, t.height, rgba);
    return name;
}

std::string MitsubaTextureWriter::normalMap(int material) {
    const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
    const Texture& t = textureOf(m.normalTexture);
    const std::size_t n = texelCount(t);
    if (m.normalScale == 1.0f) {
        const std::string name =
            fmt::format("textures/texture_{}_normal.png", m.normalTexture.texture);
        if (written(name))
            return name;
        std::vector<std::uint8_t> rgb(n * 3);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < 3; ++c)
                rgb[i * 3 + c] = t.rgba8[i * 4 + c];
        writePng(name, t.width, t.height, 3, rgb);
        return name;
    }
    const std::string name = fmt::format("textures/material_{}_normal.exr", material);
    if (written(name))
        return name;
    const glm::vec3 scale(m.normalScale, m.normalScale, 1.0f);
    std::vector<float> rgba(n * 4, 1.0f);
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            rgba[i * 4 + static_cast<std::size_t>(c)] =
                ((2.0f * linearChannel(t, i, c) - 1.0f) * scale[c] + 1.0f) * 0.5f;
    writeExr(name, t.width, t.height, rgba);
    return name;
}

}  // namespace svogi
