#include "tools/bench_matrix.hpp"

#include "core/error.hpp"
#include "core/io/scene_loader.hpp"
#include "core/reference/brick_format.hpp"
#include "core/scene/cornell_box.hpp"
#include "core/scene/scene_lighting.hpp"

#include <fmt/format.h>

#include <bit>
#include <filesystem>

namespace svogi::tools {

std::string BenchCell::label() const {
    return fmt::format("{} res {} {} {} {}{}", scene, resolution, volume,
                       anisotropic ? "anisotropic" : "isotropic", setting,
                       brickFormat == BrickFormat::Rgba16f
                           ? ""
                           : fmt::format(" {} bricks", brickFormatName(brickFormat)));
}

nlohmann::json BenchCell::toJson() const {
    return {{"index", index},
            {"label", label()},
            {"scene", scene},
            {"resolution", resolution},
            {"volume", volume},
            {"filtering", anisotropic ? "anisotropic" : "isotropic"},
            {"setting", setting},
            {"cones", cones},
            {"aperture_deg", apertureDeg},
            {"step_factor", stepFactor},
            {"shadows", shadows},
            {"brick_format", brickFormatName(brickFormat)},
            {"width", width},
            {"height", height}};
}

nlohmann::json BenchMatrixOptions::toJson() const {
    return {{"scenes", scenes},
            {"resolutions", resolutions},
            {"volumes", volumes},
            {"filterings", filterings},
            {"variation_scenes", variationScenes},
            {"variation_resolution", variationResolution},
            {"brick_formats", brickFormats},
            {"width", width},
            {"height", height}};
}

namespace {

struct Variation {
    std::string name;
    int cones = 6;
    float apertureDeg = 60.0f;
    float stepFactor = 0.5f;
    std::string shadows = "maps";
};

// One setting at a time around the defaults (cones 6, aperture 60, step factor 0.5, shadows
// from the shadow maps).
const Variation kVariations[] = {
    {"cones=3", 3, 60.0f, 0.5f},
    {"cones=12", 12, 60.0f, 0.5f},
    {"aperture=30", 6, 30.0f, 0.5f},
    {"aperture=90", 6, 90.0f, 0.5f},
    {"step_factor=0.25", 6, 60.0f, 0.25f},
    {"step_factor=1", 6, 60.0f, 1.0f},
    {"shadows=cones", 6, 60.0f, 0.5f, "cones"},
};

// The (volume, anisotropic) pairs of the matrix: both volumes have both filterings.
std::vector<std::pair<std::string, bool>> volumeFilterings(const BenchMatrixOptions& o) {
    std::vector<std::pair<std::string, bool>> out;
    for (const std::string& volume : o.volumes) {
        SVOGI_CHECK(volume == "dense" || volume == "octree",
                    "bench: volume '{}' is unknown (expected dense or octree)", volume);
        for (const std::string& filtering : o.filterings) {
            SVOGI_CHECK(filtering == "anisotropic" || filtering == "isotropic",
                        "bench: filtering '{}' is unknown (expected anisotropic or isotropic)",
                        filtering);
            out.emplace_back(volume, filtering == "anisotropic");
        }
    }
    return out;
}

}  // namespace

std::vector<BenchCell> benchMatrix(const BenchMatrixOptions& o) {
    for (int n : o.resolutions)
        SVOGI_CHECK(n >= 2 && std::has_single_bit(static_cast<unsigned>(n)),
                    "bench: resolution {} is not a power of two", n);
    SVOGI_CHECK(o.width >= 1 && o.height >= 1, "bench: image size {}x{} is empty", o.width,
                o.height);
    const auto pairs = volumeFilterings(o);
    std::vector<BenchCell> cells;
    auto add = [&](BenchCell c) {
        c.index = static_cast<int>(cells.size());
        c.width = o.width;
        c.height = o.height;
        cells.push_back(std::move(c));
    };
    for (const std::string& scene : o.scenes)
        for (int n : o.resolutions)
            for (const auto& [volume, anisotropic] : pairs)
                add({.scene = scene,
                     .resolution = n,
                     .volume = volume,
                     .anisotropic = anisotropic,
                     .setting = "default"});
    if (!o.variationScenes.empty()) {
        SVOGI_CHECK(o.variationResolution >= 2 &&
                        std::has_single_bit(static_cast<unsigned>(o.variationResolution)),
                    "bench: variation resolution {} is not a power of two", o.variationResolution);
        for (const std::string& scene : o.variationScenes)
            for (const Variation& v : kVariations)
                for (const auto& [volume, anisotropic] : pairs)
                    add({.scene = scene,
                         .resolution = o.variationResolution,
                         .volume = volume,
                         .anisotropic = anisotropic,
                         .setting = v.name,
                         .cones = v.cones,
                         .apertureDeg = v.apertureDeg,
                         .stepFactor = v.stepFactor,
                         .shadows = v.shadows});
    }
    SVOGI_CHECK(!o.brickFormats.empty(), "bench: --brick-formats names no format");
    std::vector<BrickFormat> formats;
    for (const std::string& format : o.brickFormats)
        formats.push_back(
            parseBrickFormat(format, fmt::format("bench: brick format '{}'", format)));
    // The other formats' octree cells after all of the first's, so that a matrix of one format
    // numbers its cells as before.
    const std::size_t firstFormatCells = cells.size();
    for (std::size_t f = 1; f < formats.size(); ++f)
        for (std::size_t i = 0; i < firstFormatCells; ++i)
            if (cells[i].volume == "octree") {
                BenchCell c = cells[i];
                c.brickFormat = formats[f];
                add(std::move(c));
            }
    for (std::size_t i = 0; i < firstFormatCells; ++i)
        if (cells[i].volume == "octree")
            cells[i].brickFormat = formats.front();
    SVOGI_CHECK(!cells.empty(), "bench: the matrix has no cells");
    return cells;
}

Scene loadBenchScene(const std::string& name, const std::string& sourceDir,
                     const std::string& sponzaPath) {
    if (name == "cornell")
        return makeCornellBox();
    if (name == "cornell_bunny") {
        const std::filesystem::path bunny =
            std::filesystem::path(sourceDir) / "data" / "meshes" / "bunny00.off";
        SVOGI_CHECK(std::filesystem::exists(bunny),
                    "bench: scene cornell_bunny needs {} (the set-up unpacks it from "
                    "libcgal-demo)",
                    bunny.string());
        CornellBoxOptions box;
        box.blocks = false;
        box.inserts.push_back({.path = bunny.string()});
        return makeCornellBox(box);
    }
    Scene scene = loadScene(name == "sponza" ? sponzaPath : name);
    if (name == "sponza") {
        // Sponza brings neither light nor camera: the view of the atrium in docs/usage.md.
        Camera camera;
        camera.name = "bench";
        camera.position = {-11.0f, 1.8f, -0.4f};
        camera.target = {4.0f, 4.0f, -0.4f};
        camera.yfov = 65.0f * 0.01745329252f;
        camera.znear = 0.05f;
        scene.cameras.insert(scene.cameras.begin(), camera);
    }
    if (!hasLightSource(scene))
        scene.lights.push_back(makeDefaultSun());
    return scene;
}

}  // namespace svogi::tools
