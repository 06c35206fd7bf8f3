// core/io/mitsuba_export and core/io/mitsuba_textures: what the Mitsuba export writes for the glTF
// material features svogi renders (vertex colours, emissive, metallic-roughness and normal
// textures, the sampler and KHR_texture_transform, TEXCOORD_1), read back from the files: the
// XML's plugins and parameters, the PLY's attributes, the baked textures' texels against the
// factor x texel they must hold; and the notes for what the reference cannot carry.
#include "core/io/mitsuba_export.hpp"
#include "core/io/image.hpp"
#include "core/io/mitsuba_textures.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace svogi;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() /
                         ("svogi_mitsuba_export_test_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    return dir;
}

std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// A 2 x 2 texture of the given RGBA bytes, row 0 first.
Texture texture2x2(const std::vector<std::uint8_t>& rgba) {
    Texture t;
    t.name = "t";
    t.width = 2;
    t.height = 2;
    t.rgba8 = rgba;
    return t;
}

const std::vector<std::uint8_t> kTexels = {10, 200, 30,  255, 255, 128, 0,   255,
                                           0,  64,  250, 255, 90,  17,  180, 255};

// A unit quad in z = 0 facing +z, uv (0, 0) at its top-left corner (-1, 1), one material,
// under a sun.
Scene quadScene() {
    Scene scene;
    scene.name = "quad";
    Mesh mesh;
    mesh.name = "quad";
    mesh.positions = {{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
    mesh.normals.assign(4, glm::vec3(0, 0, 1));
    mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    mesh.indices = {0, 3, 2, 0, 2, 1};
    scene.meshes.push_back(mesh);
    Material m;
    m.name = "panel";
    scene.materials.push_back(m);
    Light sun;
    sun.name = "sun";
    sun.type = LightType::Directional;
    sun.direction = {0, 0, -1};
    scene.lights.push_back(sun);
    Camera camera;
    camera.position = {0, 0, 3};
    camera.target = {0, 0, 0};
    scene.cameras.push_back(camera);
    return scene;
}

MitsubaExportResult exportScene(const Scene& scene, const fs::path& dir) {
    MitsubaExportOptions options;
    options.width = options.height = 16;
    return writeMitsubaScene(scene, dir, options);
}

// The first element that starts with `start` (through its matching end tag, or "/>").
std::string element(const std::string& xml, const std::string& start) {
    const std::size_t at = xml.find(start);
    if (at == std::string::npos)
        return {};
    const std::size_t nameEnd = xml.find_first_of(" >", at + 1);
    const std::string tag = xml.substr(at + 1, nameEnd - at - 1);
    int depth = 0;
    for (std::size_t i = at; i < xml.size(); ++i) {
        if (xml.compare(i, tag.size() + 1, "<" + tag) == 0 &&
            (xml[i + tag.size() + 1] == ' ' || xml[i + tag.size() + 1] == '>')) {
            const std::size_t close = xml.find('>', i);
            if (xml[close - 1] != '/')
                ++depth;
            else if (depth == 0)
                return xml.substr(at, close + 1 - at);
        } else if (xml.compare(i, tag.size() + 3, "</" + tag + ">") == 0 && --depth == 0) {
            return xml.substr(at, i + tag.size() + 3 - at);
        }
    }
    return {};
}

// The value="..." of the parameter name="name" inside `xml`.
std::string parameter(const std::string& xml, const std::string& name) {
    const std::string key = "name=\"" + name + "\" value=\"";
    const std::size_t at = xml.find(key);
    if (at == std::string::npos)
        return {};
    const std::size_t from = at + key.size();
    return xml.substr(from, xml.find('"', from) - from);
}

std::string bitmapNamed(const std::string& xml, const std::string& parameterName) {
    return element(xml, "<texture type=\"bitmap\" name=\"" + parameterName + "\"");
}

// A binary PLY's vertex properties (all float) by name, one vector of values each.
std::map<std::string, std::vector<float>> plyVertices(const fs::path& path) {
    const std::string bytes = read(path);
    const std::size_t end = bytes.find("end_header\n");
    std::istringstream header(bytes.substr(0, end));
    std::vector<std::string> names;
    std::size_t count = 0;
    bool inVertex = false;
    for (std::string line; std::getline(header, line);) {
        std::istringstream words(line);
        std::string first, second, third;
        words >> first >> second >> third;
        if (first == "element") {
            inVertex = second == "vertex";
            if (inVertex)
                count = std::stoul(third);
        } else if (first == "property" && inVertex) {
            names.push_back(third);
        }
    }
    std::map<std::string, std::vector<float>> values;
    const char* p = bytes.data() + end + std::strlen("end_header\n");
    for (std::size_t v = 0; v < count; ++v)
        for (const std::string& name : names) {
            float f;
            std::memcpy(&f, p, sizeof f);
            p += sizeof f;
            values[name].push_back(f);
        }
    return values;
}

bool hasNoteWith(const MitsubaExportResult& r, const std::string& words) {
    for (const std::string& n : r.notes)
        if (n.find(words) != std::string::npos)
            return true;
    return false;
}

float srgbByte(std::uint8_t b) {
    return srgbToLinear(static_cast<float>(b) / 255.0f);
}

}  // namespace

TEST(MitsubaExportVertexColors, PlyCarriesColorTimesFactorAndTheBsdfReadsIt) {
    Scene scene = quadScene();
    scene.meshes[0].colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0.5f, 0.25f, 1, 1}};
    scene.materials[0].baseColorFactor = {0.5f, 0.8f, 0.25f, 1};
    const fs::path dir = freshDir("vertex_colors");
    const MitsubaExportResult r = exportScene(scene, dir);
    const auto ply = plyVertices(dir / "meshes" / "000.ply");
    ASSERT_EQ(ply.count("r"), 1u);
    for (std::size_t i = 0; i < 4; ++i) {
        const glm::vec3 expected =
            glm::vec3(scene.meshes[0].colors[i]) * glm::vec3(scene.materials[0].baseColorFactor);
        EXPECT_EQ(ply.at("r")[i], expected.r) << i;
        EXPECT_EQ(ply.at("g")[i], expected.g) << i;
        EXPECT_EQ(ply.at("b")[i], expected.b) << i;
    }
    const std::string xml = read(r.sceneFile);
    const std::string bsdf = element(xml, "<bsdf type=\"twosided\" id=\"material_0_vertex_color\"");
    ASSERT_FALSE(bsdf.empty()) << xml;
    const std::string attribute = element(bsdf, "<texture type=\"mesh_attribute\"");
    EXPECT_NE(attribute.find("name=\"reflectance\""), std::string::npos) << bsdf;
    EXPECT_EQ(parameter(attribute, "name"), "vertex_color");
    EXPECT_NE(xml.find("<ref id=\"material_0_vertex_color\"/>"), std::string::npos);
}

TEST(MitsubaExportVertexColors, WithABaseColorTextureTheMeanColorIsBakedAndNoted) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    scene.materials[0].baseColorTexture.texture = 0;
    scene.meshes[0].colors.assign(4, glm::vec4(0.5f, 1.0f, 0.25f, 1.0f));
    const fs::path dir = freshDir("vertex_colors_texture");
    const MitsubaExportResult r = exportScene(scene, dir);
    EXPECT_TRUE(hasNoteWith(r, "mean COLOR_0")) << ::testing::PrintToString(r.notes);
    EXPECT_EQ(plyVertices(dir / "meshes" / "000.ply").count("r"), 0u);
    const Image baked = readImage(dir / "textures" / "material_0_mesh_0_base.png");
    ASSERT_EQ(baked.width(), 2);
    // An 8-bit sRGB bake: within one code of the texel x the mean colour.
    for (int c = 0; c < 3; ++c) {
        const float expected =
            srgbByte(kTexels[static_cast<std::size_t>(c)]) * glm::vec3(0.5f, 1.0f, 0.25f)[c];
        EXPECT_NEAR(linearToSrgb(baked.at(0, 0)[c]), linearToSrgb(expected), 0.5f / 255.0f) << c;
    }
}

TEST(MitsubaExportEmission, EmissiveTextureIsTheRadianceTimesFactorAndStrength) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    Material& m = scene.materials[0];
    m.emissiveFactor = {1.0f, 0.5f, 0.25f};
    m.emissiveStrength = 4.0f;
    m.emissiveTexture.texture = 0;
    m.emissiveTexture.magFilter = TextureFilter::Nearest;
    m.emissiveTexture.wrapS = m.emissiveTexture.wrapT = TextureWrap::ClampToEdge;
    const fs::path dir = freshDir("emission");
    const MitsubaExportResult r = exportScene(scene, dir);
    EXPECT_EQ(r.emitters, 2);  // the sun and the panel
    const std::string xml = read(r.sceneFile);
    const std::string emitter = element(xml, "<emitter type=\"area\"");
    const std::string radiance = bitmapNamed(emitter, "radiance");
    ASSERT_FALSE(radiance.empty()) << xml;
    EXPECT_EQ(parameter(radiance, "raw"), "true");
    EXPECT_EQ(parameter(radiance, "filter_type"), "nearest");
    EXPECT_EQ(parameter(radiance, "wrap_mode"), "clamp");
    const Image baked = readImage(dir / parameter(radiance, "filename"));
    ASSERT_EQ(baked.width(), 2);
    ASSERT_EQ(baked.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t at =
                    (static_cast<std::size_t>(y) * 2 + static_cast<std::size_t>(x)) * 4 +
                    static_cast<std::size_t>(c);
                EXPECT_EQ(baked.at(x, y)[c], srgbByte(kTexels[at]) * m.emission()[c])
                    << x << " " << y << " " << c;
            }
}

TEST(MitsubaExportMetallicRoughness, ChannelsTimesFactorsFeedThePrincipledBsdf) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    Material& m = scene.materials[0];
    m.roughness = 0.6f;
    m.metallic = 0.9f;
    m.metallicRoughnessTexture.texture = 0;
    const fs::path dir = freshDir("metallic_roughness");
    const MitsubaExportResult r = exportScene(scene, dir);
    const std::string xml = read(r.sceneFile);
    const std::string principled = element(xml, "<bsdf type=\"principled\"");
    ASSERT_FALSE(principled.empty()) << xml;
    for (const auto& [name, channel, factor] :
         {std::tuple{"roughness", 1, 0.6f}, std::tuple{"metallic", 2, 0.9f}}) {
        const std::string bitmap = bitmapNamed(principled, name);
        ASSERT_FALSE(bitmap.empty()) << name << ": " << principled;
        EXPECT_EQ(parameter(bitmap, "raw"), "true") << name;
        EXPECT_EQ(parameter(bitmap, "filter_type"), "bilinear") << name;
        const Image baked = readImage(dir / parameter(bitmap, "filename"));
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) {
                const std::uint8_t byte =
                    kTexels[(static_cast<std::size_t>(y) * 2 + static_cast<std::size_t>(x)) * 4 +
                            static_cast<std::size_t>(channel)];
                const float expected = static_cast<float>(byte) / 255.0f * factor;
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(baked.at(x, y)[c], expected) << name << " " << x << " " << y;
            }
    }
}

TEST(MitsubaExportNormalMap, NormalmapWrapsTheTwoSidedBsdfWithTheTextureAsIs) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    scene.materials[0].normalTexture.texture = 0;
    const fs::path dir = freshDir("normal_map");
    const MitsubaExportResult r = exportScene(scene, dir);
    const std::string xml = read(r.sceneFile);
    const std::string normalmap = element(xml, "<bsdf type=\"normalmap\" id=\"material_0\"");
    ASSERT_FALSE(normalmap.empty()) << xml;
    EXPECT_NE(normalmap.find("<bsdf type=\"twosided\"><bsdf type=\"diffuse\">"), std::string::npos);
    const std::string bitmap = bitmapNamed(normalmap, "normalmap");
    EXPECT_EQ(parameter(bitmap, "raw"), "true");
    const std::string png = parameter(bitmap, "filename");
    EXPECT_EQ(fs::path(png).extension(), ".png");
    // readImage decodes PNG as sRGB: encode back to get the bytes.
    const Image baked = readImage(dir / png);
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(std::lround(linearToSrgb(baked.at(1, 1)[c]) * 255.0f),
                  kTexels[12 + static_cast<std::size_t>(c)]);
    EXPECT_TRUE(hasNoteWith(r, "tangent frame")) << ::testing::PrintToString(r.notes);
    EXPECT_FALSE(hasNoteWith(r, "mirrored")) << ::testing::PrintToString(r.notes);
}

TEST(MitsubaExportNormalMap, NormalScaleIsBakedSoMitsubasDecodeGivesGltfsVector) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    scene.materials[0].normalTexture.texture = 0;
    scene.materials[0].normalScale = 0.5f;
    const fs::path dir = freshDir("normal_scale");
    const MitsubaExportResult r = exportScene(scene, dir);
    const std::string bitmap = bitmapNamed(read(r.sceneFile), "normalmap");
    const Image baked = readImage(dir / parameter(bitmap, "filename"));
    for (int i = 0; i < 4; ++i) {
        const int x = i % 2, y = i / 2;
        for (int c = 0; c < 3; ++c) {
            const float n = 2.0f * (kTexels[static_cast<std::size_t>(i * 4 + c)] / 255.0f) - 1.0f;
            const float scaled = c < 2 ? n * 0.5f : n;
            EXPECT_NEAR(2.0f * baked.at(x, y)[c] - 1.0f, scaled, 1e-6f) << i << " " << c;
        }
    }
}

TEST(MitsubaExportNormalMap, MirroredTangentsAreNoted) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    scene.materials[0].normalTexture.texture = 0;
    scene.meshes[0].uvs = {{1, 0}, {0, 0}, {0, 1}, {1, 1}};  // mirrored in u
    const MitsubaExportResult r = exportScene(scene, freshDir("mirrored"));
    EXPECT_TRUE(hasNoteWith(r, "2 of 2 triangles with a mirrored uv layout"))
        << ::testing::PrintToString(r.notes);
    scene.meshes[0].tangents.assign(4, glm::vec4(-1, 0, 0, -1));
    scene.meshes[0].tangents[0].w = 1.0f;
    const MitsubaExportResult withTangents = exportScene(scene, freshDir("mirrored_tangents"));
    EXPECT_TRUE(hasNoteWith(withTangents, "3 of 4 vertices with tangent w = -1"))
        << ::testing::PrintToString(withTangents.notes);
}

TEST(MitsubaExportSampler, WrapAndFilterModesMapToTheBitmap) {
    for (const auto& [wrap, mode] : {std::pair{TextureWrap::Repeat, "repeat"},
                                     {TextureWrap::MirroredRepeat, "mirror"},
                                     {TextureWrap::ClampToEdge, "clamp"}}) {
        Scene scene = quadScene();
        scene.textures.push_back(texture2x2(kTexels));
        TextureRef& ref = scene.materials[0].baseColorTexture;
        ref.texture = 0;
        ref.wrapS = ref.wrapT = wrap;
        ref.magFilter = ref.minFilter = TextureFilter::Nearest;
        const MitsubaExportResult r = exportScene(scene, freshDir(std::string("wrap_") + mode));
        const std::string bitmap = bitmapNamed(read(r.sceneFile), "reflectance");
        EXPECT_EQ(parameter(bitmap, "wrap_mode"), mode);
        EXPECT_EQ(parameter(bitmap, "filter_type"), "nearest");
        EXPECT_EQ(parameter(bitmap, "raw"), "");  // sRGB colour, decoded by Mitsuba
        EXPECT_EQ(bitmap.find("to_uv"), std::string::npos) << "no transform, no to_uv";
        EXPECT_TRUE(r.notes.empty()) << ::testing::PrintToString(r.notes);
    }
}

TEST(MitsubaExportSampler, WhatOneBitmapCannotDoIsNoted) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    TextureRef& ref = scene.materials[0].baseColorTexture;
    ref.texture = 0;
    ref.wrapS = TextureWrap::MirroredRepeat;
    ref.wrapT = TextureWrap::ClampToEdge;
    ref.minFilter = TextureFilter::Nearest;
    const MitsubaExportResult r = exportScene(scene, freshDir("sampler_limits"));
    EXPECT_TRUE(hasNoteWith(r, "wrapS mirrored repeat and wrapT clamp-to-edge differ"))
        << ::testing::PrintToString(r.notes);
    EXPECT_TRUE(hasNoteWith(r, "minFilter nearest differs from magFilter bilinear"))
        << ::testing::PrintToString(r.notes);
    EXPECT_EQ(parameter(bitmapNamed(read(r.sceneFile), "reflectance"), "wrap_mode"), "mirror");
}

TEST(MitsubaExportSampler, ToUvIsTextureRefTransformUv) {
    TextureRef ref;
    ref.offset = {0.25f, -0.5f};
    ref.rotation = 0.7f;
    ref.scale = {2.0f, 0.5f};
    const glm::mat3 m = textureTransformMatrix(ref);
    for (const glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1),
                               glm::vec2(0.3f, 0.8f), glm::vec2(-2.5f, 7.0f)}) {
        const glm::vec3 mapped = m * glm::vec3(uv, 1.0f);
        const glm::vec2 expected = ref.transformUv(uv);
        EXPECT_NEAR(mapped.x, expected.x, 1e-5f) << uv.x << " " << uv.y;
        EXPECT_NEAR(mapped.y, expected.y, 1e-5f) << uv.x << " " << uv.y;
        EXPECT_EQ(mapped.z, 1.0f);
    }
    // In the XML: a row-major 4x4 whose rows 0, 1 and columns 0, 1, 3 are that map (what
    // Mitsuba's bitmap extracts from to_uv).
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    scene.materials[0].baseColorTexture = ref;
    scene.materials[0].baseColorTexture.texture = 0;
    const MitsubaExportResult r = exportScene(scene, freshDir("to_uv"));
    const std::string bitmap = bitmapNamed(read(r.sceneFile), "reflectance");
    std::istringstream values(element(bitmap, "<matrix").substr(std::strlen("<matrix value=\"")));
    float rows[16];
    for (float& v : rows)
        values >> v;
    const float expected[16] = {m[0][0], m[1][0], 0, m[2][0], m[0][1], m[1][1], 0, m[2][1],
                                0,       0,       1, 0,       0,       0,       0, 1};
    for (int i = 0; i < 16; ++i)
        EXPECT_NEAR(rows[i], expected[i], 1e-7f) << i;
}

TEST(MitsubaExportUvSets, TexCoord1IsTheMeshUvsWhenEveryTextureReadsIt) {
    Scene scene = quadScene();
    scene.textures.push_back(texture2x2(kTexels));
    scene.meshes[0].uvs1 = {{0.5f, 0.5f}, {2, 0.5f}, {2, 3}, {0.5f, 3}};
    Material& m = scene.materials[0];
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.texCoord = 1;
    m.emissiveTexture = m.baseColorTexture;
    m.emissiveFactor = glm::vec3(1.0f);
    const fs::path dir = freshDir("uvs1");
    const MitsubaExportResult r = exportScene(scene, dir);
    const auto ply = plyVertices(dir / "meshes" / "000.ply");
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(ply.at("u")[i], scene.meshes[0].uvs1[i].x) << i;
        EXPECT_EQ(ply.at("v")[i], scene.meshes[0].uvs1[i].y) << i;
    }
    EXPECT_TRUE(r.notes.size() == 1 && hasNoteWith(r, "front (normal) side"))
        << ::testing::PrintToString(r.notes);

    m.emissiveTexture.texCoord = 0;  // mixed: set 0 for all, and a note
    const fs::path mixed = freshDir("uvs_mixed");
    const MitsubaExportResult rm = exportScene(scene, mixed);
    EXPECT_EQ(plyVertices(mixed / "meshes" / "000.ply").at("u")[1], 1.0f);
    EXPECT_TRUE(hasNoteWith(rm, "reads TEXCOORD_1 (base colour texture) and TEXCOORD_0 (emissive)"))
        << ::testing::PrintToString(rm.notes);
}
