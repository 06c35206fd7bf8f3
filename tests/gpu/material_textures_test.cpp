// Material textures beyond base colour and vertex attributes beyond TEXCOORD_0 (issue 25): the
// G-buffer against core/scene/texture_sampling.hpp's CPU rule and analytic values, the dense
// voxelizer against the CPU voxelizer (core/reference/cpu_voxelizer.hpp) voxel for voxel. Scenes
// are built here by hand: one quad, textures of one size (GpuScene resamples differing sizes).
#include "core/reference/cpu_voxelizer.hpp"
#include "core/reference/packed_attributes.hpp"
#include "core/scene/material_point.hpp"
#include "core/scene/texture_sampling.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/scene/camera_matrices.hpp"
#include "gpu/scene/gbuffer.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tests/gpu/gl_test_environment.hpp"
#include "tests/gpu/surface_pixels.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace svogi {
namespace {

constexpr int kImage = 96;
constexpr std::size_t kBudget = std::size_t{1} << 30;

// A w x h texture whose texel (x, y) is f(x, y).
Texture makeTexture(int w, int h, const std::function<glm::u8vec4(int, int)>& f) {
    Texture t;
    t.name = "test";
    t.width = w;
    t.height = h;
    t.rgba8.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::u8vec4 c = f(x, y);
            const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                    static_cast<std::size_t>(x)) *
                                   4;
            for (int k = 0; k < 4; ++k)
                t.rgba8[at + static_cast<std::size_t>(k)] = c[k];
        }
    return t;
}

// Distinct, irregular texels (a hash), opaque.
Texture irregularTexture(int w, int h) {
    return makeTexture(w, h, [](int x, int y) {
        const auto v = [&](int c) {
            return static_cast<std::uint8_t>((x * 97 + y * 57 + c * 71 + x * y * 13) % 256);
        };
        return glm::u8vec4(v(0), v(1), v(2), 255);
    });
}

// The quad z = 0, x and y in [-1, 1], facing +z, two triangles; uv (and uv1) an affine
// function of (x, y): uv = uvAt(x, y).
struct QuadUv {
    glm::vec2 origin{0.0f};  // uv at (-1, -1)
    glm::vec2 perX{0.5f, 0.0f};
    glm::vec2 perY{0.0f, 0.5f};
    glm::dvec2 at(double x, double y) const {
        return glm::dvec2(origin) + (x + 1.0) * glm::dvec2(perX) + (y + 1.0) * glm::dvec2(perY);
    }
};

Mesh quadMesh(const QuadUv& uv, const QuadUv& uv1) {
    Mesh m;
    m.name = "quad";
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const glm::vec2 c : corners) {
        m.positions.push_back(glm::vec3(c, 0.0f));
        m.normals.push_back(glm::vec3(0, 0, 1));
        m.uvs.push_back(glm::vec2(uv.at(c.x, c.y)));
        m.uvs1.push_back(glm::vec2(uv1.at(c.x, c.y)));
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

Scene quadScene(const Material& material, std::vector<Texture> textures, const QuadUv& uv = {},
                const QuadUv& uv1 = {}) {
    Scene scene;
    scene.name = "material textures";
    scene.materials.push_back(material);
    scene.textures = std::move(textures);
    scene.meshes.push_back(quadMesh(uv, uv1));
    return scene;
}

// The G-buffer of a camera on +z looking at the quad, which covers the middle of the image.
struct GBufferImage {
    std::vector<glm::vec4> position, normal, baseColor, emission;
};

GBufferImage renderGBuffer(const Scene& scene) {
    const GpuScene gpuScene(scene);
    GBufferStage stage(kImage, kImage);
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.0f, 3.0f);
    camera.target = glm::vec3(0.0f);
    camera.yfov = 2.0f * std::atan(1.2f / 3.0f);
    glViewport(0, 0, kImage, kImage);
    stage.run(gpuScene, makeCameraMatrices(camera, kImage, kImage));
    GBufferImage out;
    out.position = stage.position().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    out.normal = stage.normal().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    out.baseColor = stage.baseColor().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    out.emission = stage.emission().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    return out;
}

// Visits the covered pixels with their (x, y) on the quad; returns how many.
int forEachQuadPixel(const GBufferImage& g,
                     const std::function<void(std::size_t, double, double)>& f) {
    int covered = 0;
    for (std::size_t i = 0; i < g.position.size(); ++i) {
        if (g.position[i].w <= 0.0f)
            continue;
        ++covered;
        f(i, g.position[i].x, g.position[i].y);
    }
    return covered;
}

// Whether st lies within `margin` texels of a texel boundary (nearest filtering is
// discontinuous there: float and double may pick different texels).
bool nearTexelEdge(const Texture& t, glm::dvec2 st, double margin) {
    const double x = st.x * t.width, y = st.y * t.height;
    return std::abs(x - std::round(x)) < margin || std::abs(y - std::round(y)) < margin;
}

// Half-float targets, GPU bilinear weights and sRGB tables against double.
constexpr double kColourTolerance = 1.0 / 255.0 + 2e-3;

// The base colour of each covered pixel against the CPU rule at the pixel's uv; returns the
// worst difference.
double worstBaseColourError(const Scene& scene, const GBufferImage& g, const QuadUv& uv,
                            const QuadUv& uv1) {
    const Material& m = scene.materials[0];
    const TextureRef& ref = m.baseColorTexture;
    const Texture& texture = scene.textures[static_cast<std::size_t>(ref.texture)];
    double worst = 0.0;
    int compared = 0;
    const int covered = forEachQuadPixel(g, [&](std::size_t i, double x, double y) {
        const glm::dvec2 at = ref.texCoord == 1 ? uv1.at(x, y) : uv.at(x, y);
        if (ref.magFilter == TextureFilter::Nearest &&
            nearTexelEdge(texture, glm::dvec2(ref.transformUv(glm::vec2(at))), 1e-3))
            return;
        const glm::dvec4 expected =
            glm::dvec4(m.baseColorFactor) * sampleTextureRef(texture, ref, at, TexelEncoding::Srgb);
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(static_cast<double>(g.baseColor[i][c]) - expected[c]));
        ++compared;
    });
    EXPECT_GT(covered, kImage * kImage / 3);
    EXPECT_GT(compared, covered / 2);
    return worst;
}

class MaterialTextures : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { test::glContext(); }
};

TEST_F(MaterialTextures, GBufferWrapModesFollowTheCpuRule) {
    // uv from -0.75 to 1.75 across the quad: every wrap mode shows its behaviour beyond [0, 1].
    const QuadUv uv{.origin = {-0.75f, -0.75f}, .perX = {1.25f, 0.0f}, .perY = {0.0f, 1.25f}};
    const TextureWrap modes[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge,
                                 TextureWrap::MirroredRepeat};
    for (const TextureWrap s : modes)
        for (const TextureWrap t : modes) {
            Material m;
            m.baseColorFactor = glm::vec4(0.9f, 0.8f, 1.0f, 1.0f);
            m.baseColorTexture.texture = 0;
            m.baseColorTexture.wrapS = s;
            m.baseColorTexture.wrapT = t;
            const Scene scene = quadScene(m, {irregularTexture(4, 4)}, uv);
            const GBufferImage g = renderGBuffer(scene);
            EXPECT_LE(worstBaseColourError(scene, g, uv, {}), kColourTolerance)
                << "wrapS " << static_cast<int>(s) << " wrapT " << static_cast<int>(t);
        }
}

// Textures of different sizes in one scene: each is read at its own size (its layer repeats
// it from the corner), not resampled to the largest. Resampled, a 6x5 texture beside a 16x16
// one was blurred (an emissive panel lost 4% of its light, bench/README.md "Issue 25").
TEST_F(MaterialTextures, GBufferReadsEachTextureAtItsOwnSizeBesideALargerOne) {
    const QuadUv uv{.origin = {-0.4f, -0.3f}, .perX = {1.7f, 0.0f}, .perY = {0.0f, 1.3f}};
    for (const TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Linear}) {
        Material m;
        m.baseColorTexture.texture = 1;  // the small one; texture 0 is larger
        m.baseColorTexture.magFilter = m.baseColorTexture.minFilter = filter;
        m.baseColorTexture.wrapT = TextureWrap::MirroredRepeat;
        const Scene scene = quadScene(m, {irregularTexture(16, 16), irregularTexture(6, 5)}, uv);
        const GBufferImage g = renderGBuffer(scene);
        EXPECT_LE(worstBaseColourError(scene, g, uv, {}), kColourTolerance)
            << "filter " << static_cast<int>(filter);
    }
}

TEST_F(MaterialTextures, GBufferTextureTransformAndSecondUvSetFollowTheCpuRule) {
    const QuadUv uv{};
    // TEXCOORD_1 differs from TEXCOORD_0 (mirrored and shifted), so reading the wrong set shows.
    const QuadUv uv1{.origin = {1.3f, 0.2f}, .perX = {-0.6f, 0.1f}, .perY = {0.15f, 0.55f}};
    Material m;
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.offset = glm::vec2(0.3f, -0.2f);
    m.baseColorTexture.rotation = 0.6f;
    m.baseColorTexture.scale = glm::vec2(1.5f, 0.75f);
    for (const int texCoord : {0, 1}) {
        m.baseColorTexture.texCoord = texCoord;
        const Scene scene = quadScene(m, {irregularTexture(8, 8)}, uv, uv1);
        const GBufferImage g = renderGBuffer(scene);
        EXPECT_LE(worstBaseColourError(scene, g, uv, uv1), kColourTolerance)
            << "texCoord " << texCoord;
    }
    // The other uv set would be far off: the comparison can tell them apart.
    m.baseColorTexture.texCoord = 1;
    const Scene scene = quadScene(m, {irregularTexture(8, 8)}, uv, uv1);
    const GBufferImage g = renderGBuffer(scene);
    EXPECT_GT(worstBaseColourError(scene, g, uv1, uv), 0.1);
}

TEST_F(MaterialTextures, GBufferNearestAndLinearFiltersDifferAsTheCpuRuleSays) {
    const QuadUv uv{};
    Material m;
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.magFilter = TextureFilter::Nearest;
    const Scene nearest = quadScene(m, {irregularTexture(4, 4)}, uv);
    m.baseColorTexture.magFilter = TextureFilter::Linear;
    const Scene linear = quadScene(m, {irregularTexture(4, 4)}, uv);
    const GBufferImage gn = renderGBuffer(nearest), gl = renderGBuffer(linear);
    EXPECT_LE(worstBaseColourError(nearest, gn, uv, {}), kColourTolerance);
    EXPECT_LE(worstBaseColourError(linear, gl, uv, {}), kColourTolerance);
    // Where the CPU rule's two filters differ by much, the G-buffer's do too; nearest is
    // piecewise constant: the pixel's texel exactly.
    int differing = 0;
    forEachQuadPixel(gn, [&](std::size_t i, double x, double y) {
        const glm::dvec2 at = uv.at(x, y);
        const Texture& t = nearest.textures[0];
        const double cpuGap = std::abs(
            sampleTextureRef(t, nearest.materials[0].baseColorTexture, at, TexelEncoding::Srgb).r -
            sampleTextureRef(t, linear.materials[0].baseColorTexture, at, TexelEncoding::Srgb).r);
        if (cpuGap > 0.1) {
            ++differing;
            EXPECT_GT(std::abs(gn.baseColor[i].r - gl.baseColor[i].r), 0.1 - kColourTolerance);
        }
    });
    EXPECT_GT(differing, 100);
}

TEST_F(MaterialTextures, GBufferBaseColourIsTheInterpolatedVertexColour) {
    Material m;
    m.baseColorFactor = glm::vec4(0.5f, 1.0f, 0.8f, 1.0f);
    Scene scene = quadScene(m, {});
    // An affine colour of (x, y), so that either triangle's interpolation gives it exactly.
    const auto colourAt = [](double x, double y) {
        return glm::dvec4(0.5 + 0.4 * x, 0.5 - 0.3 * y, 0.3 + 0.1 * x + 0.2 * y, 1.0);
    };
    for (const glm::vec3& p : scene.meshes[0].positions)
        scene.meshes[0].colors.push_back(glm::vec4(colourAt(p.x, p.y)));
    const GBufferImage g = renderGBuffer(scene);
    double worst = 0.0;
    forEachQuadPixel(g, [&](std::size_t i, double x, double y) {
        const glm::dvec4 expected = glm::dvec4(m.baseColorFactor) * colourAt(x, y);
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(static_cast<double>(g.baseColor[i][c]) - expected[c]));
    });
    EXPECT_LE(worst, 2e-3);
}

TEST_F(MaterialTextures, GBufferRoughnessAndMetallicAreTheFactorsTimesTheTexels) {
    Material m;
    m.roughness = 0.8f;
    m.metallic = 0.6f;
    m.metallicRoughnessTexture.texture = 0;
    const Scene scene = quadScene(m, {irregularTexture(4, 4)});
    const GBufferImage g = renderGBuffer(scene);
    double worstRoughness = 0.0, worstMetallic = 0.0;
    forEachQuadPixel(g, [&](std::size_t i, double x, double y) {
        // Linear data: no sRGB decoding (decoding would be off by up to 0.2).
        const glm::dvec4 texel = sampleTextureRef(scene.textures[0], m.metallicRoughnessTexture,
                                                  QuadUv{}.at(x, y), TexelEncoding::Linear);
        worstRoughness = std::max(worstRoughness, std::abs(g.normal[i].w - m.roughness * texel.g));
        worstMetallic = std::max(worstMetallic, std::abs(g.baseColor[i].a - m.metallic * texel.b));
    });
    EXPECT_LE(worstRoughness, kColourTolerance);
    EXPECT_LE(worstMetallic, kColourTolerance);
    // A roughness factor of 1 with a texture whose G is below 255 is glossy.
    Material rough;
    rough.roughness = 1.0f;
    rough.metallicRoughnessTexture.texture = 0;
    // (the stage plan's rule, frame_needs.cpp: the specular cone runs for such a material).
    const Scene glossy = quadScene(rough, {irregularTexture(4, 4)});
    EXPECT_TRUE(mayBeGlossy(glossy, glossy.materials[0]));
    const Texture allRough =
        makeTexture(4, 4, [](int, int) { return glm::u8vec4(0, 255, 0, 255); });
    const Scene matte = quadScene(rough, {allRough});
    EXPECT_FALSE(mayBeGlossy(matte, matte.materials[0]));
}

TEST_F(MaterialTextures, GBufferNormalIsTheTangentFrameTimesTheNormalTexel) {
    const glm::u8vec4 texel(200, 90, 230, 255);
    const Texture normalTexture = makeTexture(4, 4, [&](int, int) { return texel; });
    for (const float w : {1.0f, -1.0f}) {
        Material m;
        m.normalTexture.texture = 0;
        m.normalScale = 0.7f;
        Scene scene = quadScene(m, {normalTexture});
        // A tangent not orthogonal to the normal: the frame orthogonalises it.
        const glm::vec3 tangent = glm::normalize(glm::vec3(0.8f, 0.6f, 0.3f));
        scene.meshes[0].tangents.assign(4, glm::vec4(tangent, w));
        const GBufferImage g = renderGBuffer(scene);
        const glm::dvec3 n(0, 0, 1);
        const glm::dvec3 t =
            glm::normalize(glm::dvec3(tangent) - n * glm::dot(n, glm::dvec3(tangent)));
        const glm::dvec3 b = static_cast<double>(w) * glm::cross(n, t);
        const glm::dvec3 tn = (2.0 * glm::dvec3(texel) / 255.0 - 1.0) * glm::dvec3(0.7, 0.7, 1.0);
        const glm::dvec3 expected = glm::normalize(tn.x * t + tn.y * b + tn.z * n);
        double worst = 0.0;
        forEachQuadPixel(g, [&](std::size_t i, double, double) {
            worst = std::max(worst, glm::length(glm::dvec3(g.normal[i]) - expected));
        });
        EXPECT_LE(worst, 1e-2) << "w " << w;
        EXPECT_GT(glm::length(expected - n), 0.2);  // the map does tilt it
    }
    // Without tangents the map is skipped (and GpuScene warns): the vertex normal.
    Material m;
    m.normalTexture.texture = 0;
    const GBufferImage g = renderGBuffer(quadScene(m, {normalTexture}));
    double worst = 0.0;
    forEachQuadPixel(g, [&](std::size_t i, double, double) {
        worst = std::max(worst, glm::length(glm::dvec3(g.normal[i]) - glm::dvec3(0, 0, 1)));
    });
    EXPECT_LE(worst, 1e-3);
}

TEST_F(MaterialTextures, GBufferEmissionIsTheFactorTimesTheTexture) {
    Material m;
    m.emissiveFactor = glm::vec3(2.0f, 1.5f, 1.0f);
    m.emissiveStrength = 2.0f;
    m.emissiveTexture.texture = 0;
    const Scene scene = quadScene(m, {irregularTexture(4, 4)});
    const GBufferImage g = renderGBuffer(scene);
    double worst = 0.0;
    if (std::getenv("SVOGI_DEBUG_TEST") != nullptr)
        for (std::size_t i = 0; i < g.emission.size(); i += 397)
            if (g.position[i].w > 0.0f)
                fmt::print("pixel {}: {} {} {} {}\n", i, g.emission[i].x, g.emission[i].y,
                           g.emission[i].z, g.emission[i].w);
    forEachQuadPixel(g, [&](std::size_t i, double x, double y) {
        const glm::dvec3 expected =
            glm::dvec3(m.emission()) *
            glm::dvec3(sampleTextureRef(scene.textures[0], m.emissiveTexture, QuadUv{}.at(x, y),
                                        TexelEncoding::Srgb));
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(g.emission[i][c] - expected[c]) / m.emission()[c]);
    });
    EXPECT_LE(worst, kColourTolerance);
}

TEST_F(MaterialTextures, AnEmissiveTexturedPanelLightsTheFloorInFrontOfItsBrightHalf) {
    // A vertical panel whose emissive texture is white on its left half (x < 0) and black on
    // its right, above a white floor; no other light. The floor in front of the white half
    // gets the light, the floor in front of the black half little (with the factor alone,
    // both would be lit alike). SVOGI_TEST_IMAGE_DIR keeps the picture.
    Scene scene;
    scene.name = "emissive panel";
    Material floor;
    floor.name = "floor";
    floor.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    Material panel;
    panel.name = "panel";
    panel.baseColorFactor = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    panel.emissiveFactor = glm::vec3(4.0f, 3.0f, 2.0f);
    panel.emissiveTexture.texture = 0;
    panel.emissiveTexture.wrapS = TextureWrap::ClampToEdge;
    scene.materials = {floor, panel};
    scene.textures.push_back(makeTexture(8, 8, [](int x, int y) {
        return x < 4 && (y + x) % 3 != 0 ? glm::u8vec4(255, 255, 255, 255)
                                         : glm::u8vec4(0, 0, 0, 255);
    }));
    Mesh floorMesh;
    floorMesh.name = "floor";
    floorMesh.positions = {
        {-1.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}, {1.0f, 0.0f, -1.0f}, {-1.0f, 0.0f, -1.0f}};
    floorMesh.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
    floorMesh.indices = {0, 1, 2, 0, 2, 3};
    floorMesh.material = 0;
    Mesh panelMesh;
    panelMesh.name = "panel";
    panelMesh.positions = {
        {-0.8f, 0.05f, -0.5f}, {0.8f, 0.05f, -0.5f}, {0.8f, 0.7f, -0.5f}, {-0.8f, 0.7f, -0.5f}};
    panelMesh.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
    panelMesh.uvs = {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}};
    panelMesh.indices = {0, 1, 2, 0, 2, 3};
    panelMesh.material = 1;
    scene.meshes = {floorMesh, panelMesh};
    Camera camera;
    camera.position = glm::vec3(0.0f, 1.1f, 1.9f);
    camera.target = glm::vec3(0.0f, 0.2f, -0.2f);
    camera.yfov = 0.9f;
    scene.cameras.push_back(camera);

    RenderOptions options;
    options.volume = VolumeKind::Dense;
    options.resolution = 64;
    options.width = options.height = 128;
    RenderPipeline pipeline(scene, options);
    pipeline.renderFrame();
    if (const char* dir = std::getenv("SVOGI_TEST_IMAGE_DIR"); dir != nullptr)
        writeImage(std::filesystem::path(dir) / "emissive_panel.png", pipeline.readImage());
    double left = 0.0, right = 0.0;
    int leftCount = 0, rightCount = 0;
    for (const test::SurfacePixel& px : test::surfacePixels(pipeline)) {
        if (px.position.y > 0.01f || px.position.z < -0.4f || px.position.z > 0.0f)
            continue;  // the floor just in front of the panel
        const double luminance = px.radiance.x + px.radiance.y + px.radiance.z;
        if (px.position.x < -0.3f) {
            left += luminance;
            ++leftCount;
        } else if (px.position.x > 0.3f) {
            right += luminance;
            ++rightCount;
        }
    }
    ASSERT_GT(leftCount, 50);
    ASSERT_GT(rightCount, 50);
    left /= leftCount;
    right /= rightCount;
    EXPECT_GT(left, 0.0);
    EXPECT_GT(left, 2.0 * right) << "left " << left << " right " << right;
}

// --- The dense voxelizer ----------------------------------------------------------------

struct DenseResult {
    std::vector<std::uint8_t> albedo;     // RGBA8 per voxel
    std::vector<std::uint16_t> normal;    // RGBA16F per voxel (w = 1 where occupied)
    std::vector<std::uint16_t> emission;  // RGBA16F per voxel
    std::vector<std::uint32_t> sums;
    std::uint32_t words = 0;
};

DenseResult voxelizeDense(const Scene& scene, const VoxelGridMap& grid, VoxelizeMethod method) {
    const GpuScene gpuScene(scene);
    DenseVolume volume = DenseVolume::allocate(grid, gpuScene.hasEmissiveMaterial(), kBudget);
    VoxelizeOptions options;
    options.method = method;
    VoxelizeStage stage(options);
    stage.run(gpuScene, volume);
    DenseResult r;
    r.albedo = volume.albedo.downloadValues<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE);
    r.normal = volume.normal.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    if (volume.emission)
        r.emission = volume.emission.downloadValues<std::uint16_t>(GL_RGBA, GL_HALF_FLOAT);
    r.sums = stage.accumulator().downloadValues<std::uint32_t>();
    r.words = stage.accumulatorWordsPerVoxel();
    return r;
}

int subpixelBits() {
    GLint bits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
    return bits;
}

// The quad in a 32^3 grid over [-1.25, 1.25]^3, tilted a little off z (so that it is a plane
// of voxels without depth ties), its vertices off the sub-pixel rounding ties.
Scene voxelQuadScene(const Material& material, std::vector<Texture> textures) {
    Scene scene = quadScene(material, std::move(textures));
    Mesh& mesh = scene.meshes[0];
    for (glm::vec3& p : mesh.positions) {
        p.x *= 0.9713f;
        p.y *= 0.9617f;
        p.z = 0.0137f + 0.05f * p.x + 0.03f * p.y;
    }
    const glm::vec3 n = glm::normalize(glm::vec3(-0.05f, -0.03f, 1.0f));
    mesh.normals.assign(4, n);
    return scene;
}

VoxelGridMap voxelGrid() {
    return VoxelGridMap(glm::dvec3(-1.25), 2.5 / 32.0, 32);
}

TEST_F(MaterialTextures, VoxelEmissionIsTheCpuVoxelizersAndTheTextureMeanTimesTheFactor) {
    // Half the texels black, half white (columns): the mean is half the factor.
    const Texture texture = makeTexture(4, 4, [](int x, int) {
        return x < 2 ? glm::u8vec4(0, 0, 0, 255) : glm::u8vec4(255, 255, 255, 255);
    });
    Material m;
    m.emissiveFactor = glm::vec3(3.0f, 2.0f, 1.0f);
    m.emissiveTexture.texture = 0;
    const Scene scene = voxelQuadScene(m, {texture});
    const VoxelGridMap grid = voxelGrid();
    const CpuVoxelization cpu = voxelizeOnCpu(scene, grid, {.subpixelBits = subpixelBits()});
    ASSERT_GT(cpu.voxels.size(), 500u);
    EXPECT_GT(cpu.stats.minDepthMargin, 1e-4);
    EXPECT_GT(cpu.stats.minSnapMargin, 0.02);
    const DenseResult gpu = voxelizeDense(scene, grid, VoxelizeMethod::Raster);
    ASSERT_FALSE(gpu.emission.empty());

    std::size_t gpuOccupied = 0;
    for (std::size_t i = 0; i < gpu.normal.size() / 4; ++i)
        gpuOccupied += gpu.normal[4 * i + 3] != 0 ? 1 : 0;
    EXPECT_EQ(gpuOccupied, cpu.voxels.size());
    glm::dvec3 meanEmission(0.0);
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = grid.linearIndex(v.voxel);
        const std::string where =
            fmt::format("voxel ({}, {}, {})", v.voxel.x, v.voxel.y, v.voxel.z);
        ASSERT_EQ(gpu.sums[i * gpu.words], v.count) << where;
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t w =
                VoxelizeStage::kWordEmission + 2 * static_cast<std::uint32_t>(c);
            const std::uint64_t sum = std::uint64_t{gpu.sums[i * gpu.words + w]} |
                                      (std::uint64_t{gpu.sums[i * gpu.words + w + 1]} << 32);
            // Fixed-point units of cpu.emissionUnit per fragment, far finer than float: the
            // GPU interpolates the uv in float and filters in float, within 1e-4 of the
            // CPU's double where the filter blends a black and a white texel.
            EXPECT_LE(std::abs(static_cast<double>(sum) - static_cast<double>(v.emissionSum[c])),
                      static_cast<double>(v.count) + 1e-4 * static_cast<double>(v.emissionSum[c]))
                << where << " channel " << c;
            EXPECT_NEAR(halfBitsToFloat(gpu.emission[4 * i + static_cast<std::size_t>(c)]),
                        v.emission[c], 2e-3 * m.emissiveFactor[c] + 1e-3)
                << where;
        }
        meanEmission += v.emission;
    }
    meanEmission /= static_cast<double>(cpu.voxels.size());
    // The texture's mean (1/2) times the factor, not the factor: repeat-wrapped bilinear
    // filtering keeps the mean over a whole period, the voxels sample it at their centres.
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(meanEmission[c], 0.5 * m.emissiveFactor[c], 0.05 * m.emissiveFactor[c]);

    // The compute voxelizer (its own coverage rule) gives the same mean.
    const DenseResult compute = voxelizeDense(scene, grid, VoxelizeMethod::Compute);
    glm::dvec3 computeMean(0.0);
    std::size_t computeVoxels = 0;
    for (std::size_t i = 0; i < compute.normal.size() / 4; ++i)
        if (compute.normal[4 * i + 3] != 0) {
            ++computeVoxels;
            for (int c = 0; c < 3; ++c)
                computeMean[c] +=
                    halfBitsToFloat(compute.emission[4 * i + static_cast<std::size_t>(c)]);
        }
    ASSERT_GT(computeVoxels, 500u);
    computeMean /= static_cast<double>(computeVoxels);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(computeMean[c], 0.5 * m.emissiveFactor[c], 0.05 * m.emissiveFactor[c]);
}

TEST_F(MaterialTextures, VoxelAlbedoWithVertexColoursIsTheCpuVoxelizers) {
    Material m;
    m.baseColorFactor = glm::vec4(0.9f, 1.0f, 0.7f, 1.0f);
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.wrapS = TextureWrap::MirroredRepeat;
    m.baseColorTexture.scale = glm::vec2(2.5f, 1.5f);
    Scene scene = voxelQuadScene(m, {irregularTexture(4, 4)});
    const glm::vec4 colours[4] = {{1.0f, 0.2f, 0.3f, 1.0f},
                                  {0.1f, 0.9f, 0.4f, 1.0f},
                                  {0.2f, 0.3f, 1.0f, 1.0f},
                                  {0.8f, 0.8f, 0.1f, 1.0f}};
    scene.meshes[0].colors.assign(colours, colours + 4);
    const VoxelGridMap grid = voxelGrid();
    const CpuVoxelization cpu = voxelizeOnCpu(scene, grid, {.subpixelBits = subpixelBits()});
    ASSERT_GT(cpu.voxels.size(), 500u);
    const DenseResult gpu = voxelizeDense(scene, grid, VoxelizeMethod::Raster);
    double worst = 0.0;
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = grid.linearIndex(v.voxel);
        ASSERT_NE(gpu.normal[4 * i + 3], 0);
        for (int c = 0; c < 3; ++c)
            worst = std::max(
                worst,
                std::abs(gpu.albedo[4 * i + static_cast<std::size_t>(c)] / 255.0 - v.albedo[c]));
    }
    // The GPU's bilinear weights and sRGB decoding have a few bits less than double.
    EXPECT_LE(worst, 3.0 / 255.0);
}

TEST_F(MaterialTextures, VoxelNormalsFollowTheNormalMap) {
    const glm::u8vec4 texel(200, 90, 230, 255);
    Material m;
    m.normalTexture.texture = 0;
    Scene scene = voxelQuadScene(m, {makeTexture(4, 4, [&](int, int) { return texel; })});
    scene.meshes[0].tangents.assign(4, glm::vec4(1.0f, 0.0f, 0.05f, 1.0f));
    const VoxelGridMap grid = voxelGrid();
    const CpuVoxelization cpu = voxelizeOnCpu(scene, grid, {.subpixelBits = subpixelBits()});
    ASSERT_GT(cpu.voxels.size(), 500u);
    const DenseResult gpu = voxelizeDense(scene, grid, VoxelizeMethod::Raster);
    const glm::dvec3 unmapped = glm::dvec3(scene.meshes[0].normals[0]);
    double worst = 0.0;
    for (const CpuVoxel& v : cpu.voxels) {
        const std::size_t i = grid.linearIndex(v.voxel);
        const glm::dvec3 n(halfBitsToFloat(gpu.normal[4 * i]),
                           halfBitsToFloat(gpu.normal[4 * i + 1]),
                           halfBitsToFloat(gpu.normal[4 * i + 2]));
        worst = std::max(worst, glm::length(n - v.normal));
        EXPECT_GT(glm::length(v.normal - unmapped), 0.2);
    }
    EXPECT_LE(worst, 1e-2);
}

}  // namespace
}  // namespace svogi
