// glTF material textures: emissive, normal (with its scale) and metallic-roughness textures
// as TextureRefs, texCoord 0 and 1 (2 ignored with a warning), every sampler wrap mode and
// filter by its GL enum (glTF 2.0, 5.26), KHR_texture_transform's values and texCoord
// override, and glTF's default material.

#include "core/io/gltf_materials.hpp"
#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"

#include <gtest/gtest.h>

namespace svogi {
namespace {

using namespace test;

// A triangle with material 0 = `material` over images of the 2x2 PNG: textures[i] uses
// samplers[i] when `samplers` has one for it.
GltfBuilder texturedTriangle(const json& material, size_t textures = 1,
                             const json& samplers = json::array()) {
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
        b.add(std::vector<float>{0, 0, 1, 0, 0, 1}, kFloat, 2, "VEC2");
    b.doc["materials"] = json::array({material});
    b.doc["images"] =
        json::array({{{"bufferView", b.addView(kPngBytes)}, {"mimeType", "image/png"}}});
    for (size_t i = 0; i < textures; ++i) {
        json t = {{"source", 0}};
        if (i < samplers.size())
            t["sampler"] = static_cast<int>(i);
        b.doc["textures"].push_back(t);
    }
    if (!samplers.empty())
        b.doc["samplers"] = samplers;
    return b;
}

Scene load(GltfBuilder& b, const std::string& name) {
    const TempDir dir;
    return loadGltf(b.writeDataUri(dir, name));
}

TEST(GltfMaterials, EmissiveNormalAndMetallicRoughnessTexturesAreRead) {
    GltfBuilder b = texturedTriangle(
        {{"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 1}}}}},
         {"emissiveTexture", {{"index", 2}}},
         {"emissiveFactor", {1, 1, 1}},
         {"normalTexture", {{"index", 1}, {"scale", 0.5}}}},
        3);
    const Scene s = load(b, "textures.gltf");
    const Material& m = s.materials[0];
    // Three glTF textures over one image: each decoded once, in the order first used.
    ASSERT_EQ(s.textures.size(), 3u);
    EXPECT_EQ(m.baseColorTexture.texture, 0);
    EXPECT_EQ(m.metallicRoughnessTexture.texture, 1);
    EXPECT_EQ(m.emissiveTexture.texture, 2);
    EXPECT_EQ(m.normalTexture.texture, 1);  // the same glTF texture as metallic-roughness
    EXPECT_FLOAT_EQ(m.normalScale, 0.5f);
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1.0f));
    EXPECT_EQ(s.textures[2].rgba8, s.textures[0].rgba8);
}

TEST(GltfMaterials, Texcoord1IsKeptAndTexcoord2IgnoredWithAWarning) {
    GltfBuilder b = texturedTriangle({{"name", "m"},
                                      {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}},
                                      {"normalTexture", {{"index", 0}, {"texCoord", 2}}}});
    CapturedLog log;
    const Scene s = load(b, "texcoords.gltf");
    EXPECT_EQ(s.materials[0].emissiveTexture.texCoord, 1);
    EXPECT_TRUE(s.materials[0].emissiveTexture.present());
    EXPECT_FALSE(s.materials[0].normalTexture.present());
    EXPECT_EQ(log.linesWith("material 'm' normal texture samples TEXCOORD_2"), 1u) << log.text();
    EXPECT_EQ(log.linesWith("TEXCOORD_1"), 1u) << log.text();  // only in that warning
}

TEST(GltfMaterials, NoSamplerIsRepeatLinearWithMipmaps) {
    GltfBuilder b =
        texturedTriangle({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
    const TextureRef r = load(b, "nosampler.gltf").materials[0].baseColorTexture;
    EXPECT_EQ(r.wrapS, TextureWrap::Repeat);
    EXPECT_EQ(r.wrapT, TextureWrap::Repeat);
    EXPECT_EQ(r.magFilter, TextureFilter::Linear);
    EXPECT_EQ(r.minFilter, TextureFilter::Linear);
    EXPECT_TRUE(r.mipmaps);
    EXPECT_FALSE(r.hasTransform());
}

TEST(GltfMaterials, SamplerWrapModesAndFiltersFollowTheirGlEnums) {
    struct Case {
        json sampler;
        TextureWrap s, t;
        TextureFilter mag, min;
        bool mipmaps;
    };
    const std::vector<Case> cases = {
        {{{"wrapS", 33071}, {"wrapT", 33648}},
         TextureWrap::ClampToEdge,
         TextureWrap::MirroredRepeat,
         TextureFilter::Linear,
         TextureFilter::Linear,
         true},
        {{{"wrapS", 33648}, {"wrapT", 10497}, {"magFilter", 9728}, {"minFilter", 9728}},
         TextureWrap::MirroredRepeat,
         TextureWrap::Repeat,
         TextureFilter::Nearest,
         TextureFilter::Nearest,
         false},
        {{{"magFilter", 9729}, {"minFilter", 9729}},
         TextureWrap::Repeat,
         TextureWrap::Repeat,
         TextureFilter::Linear,
         TextureFilter::Linear,
         false},
        {{{"minFilter", 9984}},
         TextureWrap::Repeat,
         TextureWrap::Repeat,
         TextureFilter::Linear,
         TextureFilter::Nearest,
         true},
        {{{"minFilter", 9985}},
         TextureWrap::Repeat,
         TextureWrap::Repeat,
         TextureFilter::Linear,
         TextureFilter::Linear,
         true},
        {{{"minFilter", 9986}},
         TextureWrap::Repeat,
         TextureWrap::Repeat,
         TextureFilter::Linear,
         TextureFilter::Nearest,
         true},
        {{{"minFilter", 9987}},
         TextureWrap::Repeat,
         TextureWrap::Repeat,
         TextureFilter::Linear,
         TextureFilter::Linear,
         true},
    };
    json samplers = json::array();
    for (const Case& c : cases)
        samplers.push_back(c.sampler);
    // One material per case would need as many primitives; one texture per case, and the
    // material's four texture slots cycle through them in four loads.
    for (size_t first = 0; first < cases.size(); first += 4) {
        std::vector<int> index;
        for (size_t k = 0; k < 4; ++k)
            index.push_back(static_cast<int>(std::min(first + k, cases.size() - 1)));
        GltfBuilder b = texturedTriangle({{"pbrMetallicRoughness",
                                           {{"baseColorTexture", {{"index", index[0]}}},
                                            {"metallicRoughnessTexture", {{"index", index[1]}}}}},
                                          {"emissiveTexture", {{"index", index[2]}}},
                                          {"normalTexture", {{"index", index[3]}}}},
                                         cases.size(), samplers);
        const Material m = load(b, "samplers.gltf").materials[0];
        const TextureRef* refs[] = {&m.baseColorTexture, &m.metallicRoughnessTexture,
                                    &m.emissiveTexture, &m.normalTexture};
        for (size_t k = 0; k < 4; ++k) {
            const Case& c = cases[static_cast<size_t>(index[k])];
            const TextureRef& r = *refs[k];
            SCOPED_TRACE(c.sampler.dump());
            EXPECT_EQ(r.wrapS, c.s);
            EXPECT_EQ(r.wrapT, c.t);
            EXPECT_EQ(r.magFilter, c.mag);
            EXPECT_EQ(r.minFilter, c.min);
            EXPECT_EQ(r.mipmaps, c.mipmaps);
        }
    }
}

TEST(GltfMaterials, UnknownSamplerEnumsWarnAndUseTheDefaults) {
    GltfBuilder b =
        texturedTriangle({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}, 1,
                         json::array({{{"wrapS", 1234}, {"minFilter", 42}}}));
    CapturedLog log;
    const TextureRef r = load(b, "badsampler.gltf").materials[0].baseColorTexture;
    EXPECT_EQ(r.wrapS, TextureWrap::Repeat);
    EXPECT_TRUE(r.mipmaps);
    EXPECT_EQ(log.linesWith("unknown wrap mode 1234"), 1u) << log.text();
    EXPECT_EQ(log.linesWith("unknown minFilter 42"), 1u) << log.text();
}

TEST(GltfMaterials, TextureTransformValuesAndTexCoordOverride) {
    GltfBuilder b = texturedTriangle(
        {{"pbrMetallicRoughness",
          {{"baseColorTexture",
            {{"index", 0},
             {"extensions",
              {{"KHR_texture_transform",
                {{"offset", {0.5, -0.25}},
                 {"rotation", 1.5},
                 {"scale", {2, 3}},
                 {"texCoord", 1}}}}}}}}},
         {"emissiveTexture",
          {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.125, 0}}}}}}}}});
    b.doc["extensionsUsed"] = {"KHR_texture_transform"};
    CapturedLog log;
    const Material m = load(b, "transform.gltf").materials[0];
    EXPECT_EQ(m.baseColorTexture.offset, glm::vec2(0.5f, -0.25f));
    EXPECT_FLOAT_EQ(m.baseColorTexture.rotation, 1.5f);
    EXPECT_EQ(m.baseColorTexture.scale, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(m.baseColorTexture.texCoord, 1);  // the extension's texCoord wins
    EXPECT_EQ(m.emissiveTexture.offset, glm::vec2(0.125f, 0.0f));
    EXPECT_EQ(m.emissiveTexture.scale, glm::vec2(1.0f));  // absent: the default
    EXPECT_EQ(m.emissiveTexture.texCoord, 0);
    EXPECT_TRUE(m.emissiveTexture.hasTransform());
    EXPECT_EQ(log.linesWith("ignored"), 0u) << log.text();  // a supported extension
}

TEST(GltfMaterials, DefaultMaterialIsMetallicAndRough) {
    // glTF 2.0, 3.9.6: a primitive without a material uses every property's default.
    const Material m = gltfDefaultMaterial();
    EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
    EXPECT_EQ(m.metallic, 1.0f);
    EXPECT_EQ(m.roughness, 1.0f);
    EXPECT_EQ(m.emissiveFactor, glm::vec3(0.0f));
    EXPECT_FALSE(m.baseColorTexture.present());
    EXPECT_EQ(m.alphaMode, AlphaMode::Opaque);
    EXPECT_FALSE(m.doubleSided);
}

TEST(GltfMaterials, MaterialWithoutFactorsGetsTheSpecDefaults) {
    GltfBuilder b = texturedTriangle({{"name", "bare"}});
    const Material m = load(b, "bare.gltf").materials[0];
    EXPECT_EQ(m.metallic, 1.0f);
    EXPECT_EQ(m.roughness, 1.0f);
    EXPECT_EQ(m.normalScale, 1.0f);
    EXPECT_FALSE(m.normalTexture.present());
}

}  // namespace
}  // namespace svogi
