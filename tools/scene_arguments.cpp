#include "tools/scene_arguments.hpp"

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "core/output_files.hpp"
#include "core/scene/camera_up.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "core/scene/scene_lighting.hpp"
#include "tools/number_arguments.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <vector>

namespace svogi::tools {

namespace {

// "a,b,c" as floats; `option` and `form` name the argument in the error.
std::vector<float> parseNumbers(const std::string& text, const char* option, const char* form,
                                size_t minCount, size_t maxCount) {
    std::vector<float> values;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma - start);
        char* end = nullptr;
        const float v = std::strtof(item.c_str(), &end);
        SVOGI_CHECK(!item.empty() && end == item.c_str() + item.size(),
                    "{} '{}': '{}' is not a number (expected {})", option, text, item, form);
        // strtof also reads 1e39 (as infinity), "inf" and "nan"; a value too small for a
        // float is read as 0 or subnormal, which is what it means.
        const std::string problem = finiteFloatProblem(item);
        SVOGI_CHECK(problem.empty(), "{} '{}': {} (expected {})", option, text, problem, form);
        values.push_back(v);
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    SVOGI_CHECK(values.size() >= minCount && values.size() <= maxCount,
                "{} '{}': {} numbers given (expected {})", option, text, values.size(), form);
    return values;
}

glm::vec3 parsePoint(const std::string& text, const char* option) {
    const std::vector<float> v = parseNumbers(text, option, "X,Y,Z in metres", 3, 3);
    const glm::vec3 p(v[0], v[1], v[2]);
    SVOGI_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                "{} '{}': the coordinates must be finite", option, text);
    return p;
}

// A scene path names a file: a folder or a missing path is said as such, before the loader
// (which judges a file by its extension) sees it.
void checkIsFile(const std::string& path) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found)
        throw Error(FileLoc{path}, "file not found: no file or folder of this name exists");
    if (error)
        throw Error(FileLoc{path}, fmt::format("cannot be read: {}", error.message()));
    if (status.type() == std::filesystem::file_type::directory)
        throw Error(FileLoc{path},
                    "is a directory, not a scene file (.gltf .glb .obj .ply .off) or 'cornell'");
}

constexpr const char* kSunForm = "AZIMUTH,ELEVATION[,IRRADIANCE]: degrees, degrees, W/m^2";
constexpr const char* kPointForm = "X,Y,Z,INTENSITY[,RADIUS]: metres, W/sr, metres";

}  // namespace

void SceneArguments::addTo(CLI::App& command) {
    command.add_option("scene", scene, "Scene file (.gltf .glb .obj .ply .off) or 'cornell'")
        ->required();
    command.add_option("--insert", inserts,
                       "Mesh file to place on the Cornell box floor (repeatable); "
                       "removes the blocks unless --blocks is given");
    command
        .add_option("--insert-height", insertHeight,
                    "Height in metres of an inserted mesh (the box is 0.55 m high)")
        ->check(finiteFloat())
        ->capture_default_str();
    command.add_flag("--blocks,!--no-blocks", blocks, "Keep the Cornell box's two blocks");
}

void SceneArguments::addLightingTo(CLI::App& command) {
    m_lighting = true;
    command.add_option("--sun", suns,
                       fmt::format("Add a sun (directional light with a shadow map), {}; "
                                   "azimuth from +z towards +x, elevation above the xz plane; "
                                   "irradiance defaults to {} (repeatable)",
                                   kSunForm, DefaultSun::kIrradiance));
    command.add_option("--light", points,
                       fmt::format("Add a white point light, {}; a radius > 0 makes it a "
                                   "sphere light (repeatable)",
                                   kPointForm));
    command.add_flag(
        "!--no-default-light", defaultLight,
        fmt::format("Do not light a scene that has no light and no emissive "
                    "material with the default sun (--sun {},{},{})",
                    DefaultSun::kAzimuthDeg, DefaultSun::kElevationDeg, DefaultSun::kIrradiance));
    m_lightRadiusOption =
        command
            .add_option("--light-radius", lightRadius,
                        "Override every point and spot light's radius, metres (>= 0; 0 makes "
                        "them points, > 0 spheres with soft shadows)")
            ->check(finiteFloat());
}

CLI::Option* SceneArguments::addViewTo(CLI::App& command) {
    CLI::Option* eyeOption =
        command.add_option("--eye", eye, "Camera position X,Y,Z in metres (with --target)");
    command.add_option("--target", target, "Point the --eye camera looks at, X,Y,Z in metres")
        ->needs(eyeOption);
    eyeOption->needs(command.get_option("--target"));
    // Only the --eye camera takes it: the scene's cameras keep the field of view they were
    // made with (a --fov alone would be silently ignored, so it is refused).
    command
        .add_option("--fov", fovDeg,
                    "Vertical field of view of the --eye camera, degrees (needs --eye)")
        ->check(finiteFloat())
        ->needs(eyeOption)
        ->capture_default_str();
    return eyeOption;
}

std::pair<int, int> parseImageSize(const std::string& text) {
    static const std::regex pattern(R"((\d{1,6})x(\d{1,6}))");
    std::smatch m;
    SVOGI_CHECK(std::regex_match(text, m, pattern),
                "--size '{}': expected WIDTHxHEIGHT, e.g. 512x512", text);
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    SVOGI_CHECK(w >= 1 && h >= 1 && w <= 16384 && h <= 16384,
                "--size {}x{}: each side must be between 1 and 16384", w, h);
    return {w, h};
}

void SceneArguments::addDynamicTo(CLI::App& command) {
    command.add_option(
        "--dynamic", dynamicMeshes,
        "Mark mesh NAME dynamic (repeatable; a glTF mesh's name marks all its "
        "primitives): it is re-voxelized alone when it moves (docs/dynamic_objects.md)");
}

void SceneArguments::addDynamicOffsetTo(CLI::App& command) {
    command.add_option("--dynamic-offset", dynamicOffset,
                       "Move the dynamic meshes by X,Y,Z metres (the last point of a render's "
                       "--path, for its reference)");
}

Scene SceneArguments::load() const {
    Scene loaded;
    if (scene == "cornell") {
        CornellBoxOptions options;
        // Inserted meshes stand where the blocks would; keep the blocks only when asked.
        options.blocks = inserts.empty() ? blocks : false;
        for (const std::string& path : inserts) {
            checkIsFile(path);
            options.inserts.push_back({.path = path, .height = insertHeight});
        }
        loaded = makeCornellBox(options);
    } else {
        SVOGI_CHECK(inserts.empty(),
                    "--insert works with the built-in 'cornell' scene only, not {}", scene);
        checkIsFile(scene);
        loaded = loadScene(scene);
    }
    markDynamicMeshes(loaded, dynamicMeshes);
    if (!dynamicOffset.empty()) {
        SVOGI_CHECK(hasDynamicMeshes(loaded),
                    "--dynamic-offset {}: scene '{}' has no dynamic mesh (--dynamic NAME)",
                    dynamicOffset, scene);
        const glm::vec3 offset = parsePoint(dynamicOffset, "--dynamic-offset");
        for (const std::size_t i : dynamicMeshIndices(loaded))
            translateMesh(loaded.meshes[i], offset);
    }
    if (m_lighting)
        applyLighting(loaded);
    if (!eye.empty())
        applyView(loaded);
    return loaded;
}

void SceneArguments::applyView(Scene& s) const {
    Camera camera;
    camera.name = "command line";
    camera.position = parsePoint(eye, "--eye");
    camera.target = parsePoint(target, "--target");
    SVOGI_CHECK(glm::length(camera.target - camera.position) > 0.0f,
                "--eye {} and --target {} are the same point: no view direction", eye, target);
    // Looking straight up or down, y cannot be the up vector (the viewer's camera shares it).
    camera.up = cameraUp(camera.target - camera.position);
    SVOGI_CHECK(std::isfinite(fovDeg) && fovDeg > 0.0f && fovDeg < 180.0f,
                "--fov {}: expected an angle between 0 and 180 degrees", fovDeg);
    camera.yfov = fovDeg * 0.01745329252f;
    const float extent = std::max(s.bounds().maxExtent(), 1e-6f);
    camera.znear = std::max(1e-4f, 1e-3f * extent);
    s.cameras.insert(s.cameras.begin(), camera);
}

void SceneArguments::applyLighting(Scene& s) const {
    // Parse everything before changing the scene: a bad argument fails before any work.
    std::vector<Light> added;
    for (const std::string& text : suns) {
        const std::vector<float> v = parseNumbers(text, "--sun", kSunForm, 2, 3);
        added.push_back(makeSun(v[0], v[1], v.size() > 2 ? v[2] : DefaultSun::kIrradiance));
    }
    for (const std::string& text : points) {
        const std::vector<float> v = parseNumbers(text, "--light", kPointForm, 4, 5);
        added.push_back(makePointLight({v[0], v[1], v[2]}, v[3], v.size() > 4 ? v[4] : 0.0f));
    }
    const bool hadSource = hasLightSource(s);
    s.lights.insert(s.lights.end(), added.begin(), added.end());
    if (m_lightRadiusOption != nullptr && m_lightRadiusOption->count() > 0) {
        SVOGI_CHECK(lightRadius >= 0.0f,
                    "--light-radius {}: a light's radius must be >= 0 metres (0: a point, > 0: a "
                    "sphere)",
                    lightRadius);
        bool overridden = false;
        for (Light& l : s.lights)
            if (l.type != LightType::Directional) {
                l.radius = lightRadius;
                overridden = true;
            }
        SVOGI_CHECK(overridden,
                    "--light-radius {}: scene '{}' has no point or spot light to give it to (add "
                    "one with --light)",
                    lightRadius, scene);
    }
    if (hadSource || !added.empty())
        return;
    if (defaultLight) {
        s.lights.push_back(makeDefaultSun());
        spdlog::warn(
            "{}: the scene has no lights and no emissive material: lit by the default sun "
            "(--sun {},{},{}); --sun or --light choose the light, --no-default-light leaves it "
            "unlit",
            scene, DefaultSun::kAzimuthDeg, DefaultSun::kElevationDeg, DefaultSun::kIrradiance);
    } else {
        spdlog::warn(
            "{}: the scene has no lights and no emissive material and --no-default-light is "
            "given: every lit view of it is black (add --sun or --light)",
            scene);
    }
}

void SceneArguments::addInputsTo(OutputPlan& plan) const {
    plan.addInput(scene);
    for (const std::string& insert : inserts)
        plan.addInput(insert);
}

}  // namespace svogi::tools
