#include "core/scene/cornell_box.hpp"

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>

namespace svogi {

namespace {

constexpr float kMillimetre = 0.001f;
constexpr float kCeilingY = 548.8f;
// Classic data: the light spans x in [213, 343], z in [227, 332] (mm).
constexpr glm::vec2 kLightMinXZ{213.0f, 227.0f};
constexpr glm::vec2 kLightMaxXZ{343.0f, 332.0f};
// Mitsuba 3 cornell-box emitter radiance (linear RGB).
constexpr glm::vec3 kLightRadiance{18.387f, 13.9873f, 6.75357f};

enum MaterialId : uint32_t { kWhite, kRed, kGreen, kLight, kMaterialCount };

using Quad = std::array<glm::vec3, 4>;  // millimetres, as in the data set

// Adds a quad as two triangles with a flat normal that faces towards `facing` (a point the
// surface is seen from), whatever the winding of the data set.
void addQuad(Mesh& mesh, const Quad& q, const glm::vec3& facing) {
    glm::vec3 n = glm::normalize(glm::cross(q[1] - q[0], q[2] - q[0]));
    const bool flip = glm::dot(n, facing - q[0]) < 0.0f;
    if (flip)
        n = -n;
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (const glm::vec3& p : q) {
        mesh.positions.push_back(p * kMillimetre);
        mesh.normals.push_back(n);
    }
    const std::array<uint32_t, 6> fan = flip ? std::array<uint32_t, 6>{0, 2, 1, 0, 3, 2}
                                             : std::array<uint32_t, 6>{0, 1, 2, 0, 2, 3};
    for (uint32_t i : fan)
        mesh.indices.push_back(base + i);
}

Mesh makeMesh(const char* name, MaterialId material) {
    Mesh m;
    m.name = name;
    m.material = material;
    return m;
}

// A block from its four top corners (bottom at y = 0): top face and four sides, normals out.
Mesh makeBlock(const char* name, const std::array<glm::vec3, 4>& top) {
    Mesh m = makeMesh(name, kWhite);
    glm::vec3 centre(0.0f);
    for (const glm::vec3& p : top)
        centre += 0.25f * glm::vec3(p.x, 0.0f, p.z);
    centre.y = top[0].y * 0.5f;
    auto outside = [&](const glm::vec3& faceCentre) { return faceCentre + (faceCentre - centre); };
    addQuad(m, top, outside(0.25f * (top[0] + top[1] + top[2] + top[3])));
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 a = top[static_cast<size_t>(i)], b = top[static_cast<size_t>((i + 1) % 4)];
        const Quad side{glm::vec3(a.x, 0.0f, a.z), a, b, glm::vec3(b.x, 0.0f, b.z)};
        addQuad(m, side, outside(0.25f * (side[0] + side[1] + side[2] + side[3])));
    }
    return m;
}

void insertMesh(Scene& scene, const CornellInsert& insert) {
    Scene loaded = loadScene(insert.path);
    const FileLoc loc{insert.path.string()};
    if (!(insert.height > 0.0f))
        throw Error(loc, "insert height must be positive");
    // Rotate first, then scale and move using the rotated bounds.
    const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), insert.rotationY, glm::vec3(0, 1, 0));
    Bounds3f rotatedBounds;
    for (Mesh& m : loaded.meshes)
        for (glm::vec3& p : m.positions) {
            p = glm::vec3(rotation * glm::vec4(p, 1.0f));
            rotatedBounds.expand(p);
        }
    const float height = rotatedBounds.extent().y;
    if (!(height > 0.0f))
        throw Error(loc, "mesh has zero height: cannot scale it into the box");
    const float scale = insert.height / height;
    const glm::vec3 bottomCentre(rotatedBounds.center().x, rotatedBounds.min.y,
                                 rotatedBounds.center().z);
    const auto textureBase = static_cast<int>(scene.textures.size());
    // A mesh file without materials (OFF, PLY) gets the loaders' white "default"; in the box
    // it takes the box's white instead, as the classic scene's blocks do.
    std::vector<uint32_t> remap;
    for (Material mat : loaded.materials) {
        if (mat.name == "default" && mat.baseColorTexture.texture < 0 && !mat.isEmissive()) {
            remap.push_back(kWhite);
            continue;
        }
        if (mat.baseColorTexture.texture >= 0)
            mat.baseColorTexture.texture += textureBase;
        remap.push_back(static_cast<uint32_t>(scene.materials.size()));
        scene.materials.push_back(mat);
    }
    for (Texture& t : loaded.textures)
        scene.textures.push_back(std::move(t));
    for (Mesh& m : loaded.meshes) {
        for (glm::vec3& p : m.positions)
            p = (p - bottomCentre) * scale + insert.floorPosition;
        for (glm::vec3& n : m.normals)
            n = glm::normalize(glm::vec3(rotation * glm::vec4(n, 0.0f)));
        m.material = remap[m.material];
        m.name = loaded.name + "/" + m.name;
        scene.meshes.push_back(std::move(m));
    }
}

}  // namespace

Scene makeCornellBox(const CornellBoxOptions& options) {
    Scene scene;
    scene.name = "cornell";
    scene.materials.resize(kMaterialCount);
    scene.materials[kWhite] = {.name = "white",
                               .baseColorFactor = {0.885809f, 0.698859f, 0.666422f, 1.0f}};
    scene.materials[kRed] = {.name = "red",
                             .baseColorFactor = {0.570068f, 0.0430135f, 0.0443706f, 1.0f}};
    scene.materials[kGreen] = {.name = "green",
                               .baseColorFactor = {0.105421f, 0.37798f, 0.076425f, 1.0f}};
    scene.materials[kLight] = {.name = "light",
                               .baseColorFactor = {0.78f, 0.78f, 0.78f, 1.0f},
                               .emissiveFactor = kLightRadiance,
                               .isLightSurface = true};

    const glm::vec3 inside(278.0f, 274.4f, 279.6f);  // the middle of the box, in mm
    Mesh floor = makeMesh("floor", kWhite);
    addQuad(floor, {{{552.8f, 0, 0}, {0, 0, 0}, {0, 0, 559.2f}, {549.6f, 0, 559.2f}}}, inside);
    Mesh ceiling = makeMesh("ceiling", kWhite);
    addQuad(ceiling,
            {{{556.0f, kCeilingY, 0},
              {556.0f, kCeilingY, 559.2f},
              {0, kCeilingY, 559.2f},
              {0, kCeilingY, 0}}},
            inside);
    Mesh back = makeMesh("back_wall", kWhite);
    addQuad(back,
            {{{549.6f, 0, 559.2f},
              {0, 0, 559.2f},
              {0, kCeilingY, 559.2f},
              {556.0f, kCeilingY, 559.2f}}},
            inside);
    Mesh red = makeMesh("left_wall_red", kRed);
    addQuad(red,
            {{{552.8f, 0, 0},
              {549.6f, 0, 559.2f},
              {556.0f, kCeilingY, 559.2f},
              {556.0f, kCeilingY, 0}}},
            inside);
    Mesh green = makeMesh("right_wall_green", kGreen);
    addQuad(green, {{{0, 0, 559.2f}, {0, 0, 0}, {0, kCeilingY, 0}, {0, kCeilingY, 559.2f}}},
            inside);
    // The light quad sits 0.1 mm below the ceiling so the two never share a depth.
    const float ly = kCeilingY - 0.1f;
    Mesh light = makeMesh("light", kLight);
    addQuad(light,
            {{{kLightMaxXZ.x, ly, kLightMinXZ.y},
              {kLightMaxXZ.x, ly, kLightMaxXZ.y},
              {kLightMinXZ.x, ly, kLightMaxXZ.y},
              {kLightMinXZ.x, ly, kLightMinXZ.y}}},
            inside);
    for (Mesh* m : {&floor, &ceiling, &back, &red, &green, &light})
        scene.meshes.push_back(std::move(*m));
    if (options.blocks) {
        scene.meshes.push_back(makeBlock("short_block", {{{130.0f, 165.0f, 65.0f},
                                                          {82.0f, 165.0f, 225.0f},
                                                          {240.0f, 165.0f, 272.0f},
                                                          {290.0f, 165.0f, 114.0f}}}));
        scene.meshes.push_back(makeBlock("tall_block", {{{423.0f, 330.0f, 247.0f},
                                                         {265.0f, 330.0f, 296.0f},
                                                         {314.0f, 330.0f, 456.0f},
                                                         {472.0f, 330.0f, 406.0f}}}));
    }
    for (const CornellInsert& insert : options.inserts)
        insertMesh(scene, insert);

    // The ceiling quad is modelled once, as a light: a diffuse emitter of radiance L and area A
    // has intensity I = L A cos(angle) about its normal, which is a spot light facing down with
    // inner angle 0, outer angle 90 degrees and falloff exponent 1 (t = cos(angle)); like the
    // quad it lights nothing above its own plane, and its flux is pi L A, the quad's. Its radius
    // gives a sphere of the quad's area (pi r^2 = A) for soft shadows. The quad itself stays as
    // geometry the camera sees emitting (isLightSurface: its voxels carry no emission, so the
    // diffuse cones do not gather the same light a second time).
    const glm::vec2 size = (kLightMaxXZ - kLightMinXZ) * kMillimetre;
    const float area = size.x * size.y;
    const float peak = glm::max(kLightRadiance.x, glm::max(kLightRadiance.y, kLightRadiance.z));
    Light sphere;
    sphere.name = "ceiling_light";
    sphere.type = LightType::Spot;
    sphere.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    sphere.innerConeAngle = 0.0f;
    sphere.outerConeAngle = 0.5f * glm::pi<float>();
    sphere.spotExponent = 1.0f;
    sphere.surfaceMaterial = kLight;
    sphere.color = kLightRadiance / peak;
    sphere.intensity = peak * area;
    sphere.radius = std::sqrt(area / glm::pi<float>());
    sphere.position = glm::vec3(0.5f * (kLightMinXZ.x + kLightMaxXZ.x), kCeilingY - 1.0f,
                                0.5f * (kLightMinXZ.y + kLightMaxXZ.y)) *
                      kMillimetre;
    scene.lights.push_back(sphere);

    Camera camera;
    camera.name = "cornell_camera";
    camera.position = glm::vec3(278.0f, 273.0f, -800.0f) * kMillimetre;
    camera.target = glm::vec3(278.0f, 273.0f, -799.0f) * kMillimetre;
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.yfov = glm::radians(39.3077f);
    camera.aspectRatio = 1.0f;
    camera.znear = 0.01f;
    scene.cameras.push_back(camera);

    scene.validate();
    return scene;
}

Scene makeStagePlanCornellBox() {
    Scene s = makeCornellBox();
    Material glossy = s.materials[kWhite];
    glossy.name = "glossy_white";
    glossy.roughness = 0.3f;
    s.materials.push_back(glossy);
    const int glossyIndex = static_cast<int>(s.materials.size()) - 1;
    for (Mesh& mesh : s.meshes)
        if (mesh.name == "tall_block")
            mesh.material = glossyIndex;
    s.lights.push_back({.name = "ranged_spot",
                        .type = LightType::Spot,
                        .color = {1.0f, 0.8f, 0.6f},
                        .intensity = 0.05f,
                        .position = {0.15f, 0.30f, 0.25f},
                        .direction = {0.0f, -1.0f, 0.0f},
                        .range = 0.2f,
                        .outerConeAngle = glm::radians(35.0f)});
    return s;
}

}  // namespace svogi
