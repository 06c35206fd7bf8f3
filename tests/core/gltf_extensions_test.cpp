// glTF extensions (glTF 2.0, 3.12): a required extension svogi does not support refuses the
// file naming it; optional ones svogi ignores get one warning listing them; KTX2 images in
// data: URIs get svogi's own message and none of tinygltf's.

#include "core/io/gltf_extensions.hpp"
#include "core/io/scene_loader.hpp"
#include "gltf_test_builder.hpp"

#include <gtest/gtest.h>

namespace svogi {
namespace {

using namespace test;

GltfBuilder withExtensions(const std::vector<std::string>& used,
                           const std::vector<std::string>& required) {
    GltfBuilder b = triangleScene({0, 0, 0, 1, 0, 0, 0, 1, 0}, {});
    if (!used.empty())
        b.doc["extensionsUsed"] = used;
    if (!required.empty())
        b.doc["extensionsRequired"] = required;
    return b;
}

TEST(GltfExtensions, UnknownRequiredExtensionIsRefusedNamingIt) {
    GltfBuilder b = withExtensions({"EXT_made_up"}, {"EXT_made_up"});
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "required.gltf");
    expectError([&] { loadGltf(path); },
                {path.string(), "requires the glTF extension EXT_made_up", "does not support"});
}

TEST(GltfExtensions, DracoAndBasisuAreRefusedNamingBoth) {
    for (const bool binary : {false, true}) {
        GltfBuilder b = withExtensions({"KHR_draco_mesh_compression", "KHR_texture_basisu"},
                                       {"KHR_draco_mesh_compression", "KHR_texture_basisu"});
        const TempDir dir;
        const fs::path path =
            binary ? dir.write("compressed.glb", b.glb()) : b.writeDataUri(dir, "compressed.gltf");
        expectError([&] { loadGltf(path); },
                    {path.string(), "extensions KHR_draco_mesh_compression, KHR_texture_basisu"});
    }
}

TEST(GltfExtensions, OptionalDracoWithoutUncompressedDataIsRefusedSayingSo) {
    GltfBuilder b = withExtensions({"KHR_draco_mesh_compression"}, {});
    json& prim = b.doc["meshes"][0]["primitives"][0];
    prim["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", 0},
                                                        {"attributes", {{"POSITION", 0}}}};
    b.doc["accessors"][0].erase("bufferView");  // the data is only in the compressed view
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "draco-optional.gltf");
    CapturedLog log;
    expectError([&] { loadGltf(path); },
                {path.string(), "KHR_draco_mesh_compression", "no uncompressed POSITION data"});
}

TEST(GltfExtensions, SupportedRequiredExtensionsLoad) {
    GltfBuilder b = withExtensions({"KHR_texture_transform", "KHR_mesh_quantization"},
                                   {"KHR_texture_transform", "KHR_mesh_quantization"});
    const TempDir dir;
    CapturedLog log;
    EXPECT_EQ(loadGltf(b.writeDataUri(dir, "supported.gltf")).triangleCount(), 1u);
    EXPECT_EQ(log.linesWith("ignored"), 0u) << log.text();
    for (const char* name : {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                             "KHR_mesh_quantization", "KHR_texture_transform"})
        EXPECT_TRUE(isSupportedGltfExtension(name)) << name;
    EXPECT_FALSE(isSupportedGltfExtension("KHR_materials_clearcoat"));
}

TEST(GltfExtensions, IgnoredOptionalExtensionsGetOneWarningListingThem) {
    GltfBuilder b = withExtensions(
        {"KHR_materials_clearcoat", "KHR_lights_punctual", "KHR_materials_sheen"}, {});
    const TempDir dir;
    CapturedLog log;
    loadGltf(b.writeDataUri(dir, "optional.gltf"));
    EXPECT_EQ(log.linesWith("ignored"), 1u) << log.text();
    EXPECT_EQ(log.linesWith("KHR_materials_clearcoat, KHR_materials_sheen"), 1u) << log.text();
    EXPECT_EQ(log.linesWith("KHR_lights_punctual"), 0u) << log.text();
}

TEST(GltfExtensions, OcclusionTexturesAreReportedAsNotRendered) {
    GltfBuilder b = withExtensions({}, {});
    b.doc["materials"] = json::array({{{"occlusionTexture", {{"index", 0}}}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["images"] =
        json::array({{{"bufferView", b.addView(kPngBytes)}, {"mimeType", "image/png"}}});
    const TempDir dir;
    CapturedLog log;
    const Scene s = loadGltf(b.writeDataUri(dir, "occlusion.gltf"));
    EXPECT_EQ(log.linesWith("not rendered: occlusion textures (1 material)"), 1u) << log.text();
    EXPECT_TRUE(s.textures.empty());  // not decoded for nothing
}

// A texture whose image is a KTX2 data: URI. tinygltf takes such a URI for a file name and
// says "File not found : data:image/ktx2;base64,..."; only svogi's own line may reach the user.
TEST(GltfExtensions, Ktx2DataUriImageGetsOnlySvogisMessage) {
    GltfBuilder b = withExtensions({}, {});
    b.doc["materials"] =
        json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["images"] =
        json::array({{{"uri", "data:image/ktx2;base64," + base64("\xABKTX 20\xBB\r\n\x1A\n")}}});
    const TempDir dir;
    const fs::path path = b.writeDataUri(dir, "ktx2.gltf");
    CapturedLog log;
    expectError([&] { loadGltf(path); },
                {path.string(), "image 0 is a data: URI of type 'image/ktx2'", "PNG and JPEG"});
    EXPECT_EQ(log.linesWith("File not found"), 0u) << log.text();
    EXPECT_EQ(log.linesWith("Failed to load external"), 0u) << log.text();
}

TEST(GltfExtensions, MissingImageFileStillGetsTinygltfsWarning) {
    // Only data: URIs lose the two lines: a missing file is still reported as such.
    GltfBuilder b = withExtensions({}, {});
    b.doc["images"] = json::array({{{"uri", "absent.png"}}});
    const TempDir dir;
    CapturedLog log;
    loadGltf(b.writeDataUri(dir, "absent-image.gltf"));
    EXPECT_EQ(log.linesWith("File not found : absent.png"), 1u) << log.text();
}

}  // namespace
}  // namespace svogi
