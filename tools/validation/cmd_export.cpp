// svogi export SCENE --vdb FILE: the dense voxel volume of a scene as an OpenVDB file
// (validation/vdb_export.hpp lists the grids), for a look at the voxels in Blender or Houdini.
// svogi export SCENE --mitsuba DIR: the scene as svogi renders it, as a Mitsuba 3 scene for a
// path-traced reference (core/io/mitsuba_export.hpp; tools/reference.py renders it).
// The scene is voxelized and lit by the dense pipeline (one 1x1 frame in gi mode, so that the
// voxelize, shadow_maps and inject_light stages run); the textures are downloaded and the
// radiance is divided by its opacity (the volume stores it premultiplied).
#include "core/error.hpp"
#include "core/io/mitsuba_export.hpp"
#include "core/output_files.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "gpu/platform/context.hpp"
#include "tools/commands.hpp"
#include "tools/scene_arguments.hpp"
#include "validation/vdb_export.hpp"

#include <fmt/printf.h>
#include <CLI/CLI.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace svogi::tools {

namespace {

struct ExportCommand {
    SceneArguments scene;
    std::string vdb;
    std::string mitsuba;
    std::string size = "512x512";
    int camera = 0;
    std::string voxelize = "thin";
    double memoryBudgetMiB = 0.0;
    RenderOptions options;

    void run();
    // Each stages its files in `files` and appends what it wrote to `summary`, printed once
    // the files are in place.
    void writeVdb(const Scene& loaded, OutputFiles& files, std::string& summary);
    void writeMitsuba(const Scene& loaded, OutputFiles& files, std::string& summary) const;
};

// The dense textures as the CPU description the writer takes. RGBA8 is read as bytes and
// divided here, so that the albedo values do not depend on the driver's conversion.
VoxelGridExport downloadVolume(const DenseVolume& volume) {
    VoxelGridExport e = VoxelGridExport::empty(volume.grid);
    const auto albedo =
        volume.albedo.downloadValues<std::array<std::uint8_t, 4>>(GL_RGBA, GL_UNSIGNED_BYTE);
    const auto normal = volume.normal.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    const auto radiance = volume.radiance.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT, 0);
    SVOGI_CHECK_EQ(albedo.size(), e.opacity.size());
    SVOGI_CHECK_EQ(normal.size(), e.opacity.size());
    SVOGI_CHECK_EQ(radiance.size(), e.opacity.size());
    for (std::size_t i = 0; i < e.opacity.size(); ++i) {
        e.opacity[i] = static_cast<float>(albedo[i][3]) / 255.0f;
        e.albedo[i] = glm::vec3(albedo[i][0], albedo[i][1], albedo[i][2]) / 255.0f;
        e.normal[i] = glm::vec3(normal[i]);
        // Premultiplied by the opacity stored beside it (fp16, as the colour): divide by that
        // one, not by the albedo's 8-bit alpha, so that the colour comes back as it was.
        const float a = radiance[i].w;
        e.radiance[i] = a > 0.0f ? glm::vec3(radiance[i]) / a : glm::vec3(0.0f);
    }
    if (volume.emission) {
        const auto emission = volume.emission.downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
        SVOGI_CHECK_EQ(emission.size(), e.opacity.size());
        e.emission.resize(emission.size());
        for (std::size_t i = 0; i < emission.size(); ++i)
            e.emission[i] = glm::vec3(emission[i]);
    }
    return e;
}

void ExportCommand::run() {
    // Bad settings fail before the scene is loaded or a context is made.
    SVOGI_CHECK(!vdb.empty() || !mitsuba.empty(),
                "export: give --vdb FILE (the voxel volume as OpenVDB) or --mitsuba DIR (the "
                "scene for a path-traced reference), or both");
    if (!vdb.empty())
        SVOGI_CHECK(std::filesystem::path(vdb).extension() == ".vdb",
                    "--vdb {}: expected a .vdb file (OpenVDB)", vdb);
    parseImageSize(size);  // a bad --size fails before the scene is loaded
    // The outputs are checked before any work (docs/usage.md, "Outputs"), and put in place together
    // at the end: a failed run leaves neither, and what was there before as it was.
    OutputPlan outputs;
    scene.addInputsTo(outputs);
    if (!vdb.empty())
        outputs.addOutputFile("--vdb", vdb);
    if (!mitsuba.empty())
        outputs.addOutputFolder("--mitsuba", mitsuba);
    outputs.check();
    const Scene loaded = scene.load();
    outputs.addInputs(loaded);
    outputs.check();
    OutputFiles files;
    std::string summary;
    if (!mitsuba.empty())
        writeMitsuba(loaded, files, summary);
    if (!vdb.empty())
        writeVdb(loaded, files, summary);
    files.commit();
    std::fputs(summary.c_str(), stdout);
}

void ExportCommand::writeMitsuba(const Scene& loaded, OutputFiles& files,
                                 std::string& summary) const {
    MitsubaExportOptions o;
    std::tie(o.width, o.height) = parseImageSize(size);
    o.camera = camera;
    files.createFolder(mitsuba);
    const MitsubaExportResult r = writeMitsubaScene(loaded, mitsuba, o, files);
    summary += fmt::sprintf("wrote %s: %d meshes, %d textures, %d emitters, integrator %s, %dx%d\n",
                            r.sceneFile.string().c_str(), r.meshes, r.textures, r.emitters,
                            r.integrator.c_str(), o.width, o.height);
    for (const std::string& note : r.notes)
        summary += fmt::sprintf("  note: %s\n", note.c_str());
    summary += fmt::sprintf("render it: .venv/bin/python tools/reference.py render %s --spp 1024\n",
                            mitsuba.c_str());
}

void ExportCommand::writeVdb(const Scene& loaded, OutputFiles& files, std::string& summary) {
    options.volume = VolumeKind::Dense;
    options.width = options.height = 1;  // the image is not wanted, only the voxel stages
    options.cone.mode = ConeTraceMode::Gi;
    options.voxelize = parseVoxelizeMode(voxelize, "--voxelize");
    SVOGI_CHECK(memoryBudgetMiB >= 0.0, "--memory-budget {} MiB is negative", memoryBudgetMiB);
    options.memoryBudgetBytes = static_cast<std::size_t>(memoryBudgetMiB * 1048576.0);
    options.validate();

    auto context = createHeadlessContext();
    RenderPipeline pipeline(loaded, options);
    pipeline.renderFrame();
    const VoxelGridExport data = downloadVolume(denseVolumeOf(pipeline.frameVolume()));

    const bool hasLights = !loaded.lights.empty();
    const bool hasEmission = !data.emission.empty();
    VdbExportMetadata metadata;
    metadata.sceneName = loaded.name;
    metadata.voxelize = voxelizeModeName(options.voxelize);
    metadata.radiance = hasLights
                            ? "direct light injected from the scene's lights (no indirect light)"
                            : "no lights in the scene: zero except for emission";
    if (hasEmission)
        metadata.radiance += ", plus the voxels' emission";
    // The counts come from the file as OpenVDB reads it back, not from what was meant to go
    // in; reading it back is also how a write that OpenVDB did not check (a full disk) fails.
    VdbFileContents written;
    std::uintmax_t bytes = 0;
    files.writeWith(vdb, [&](const std::filesystem::path& temporary) {
        writeVdbFile(temporary, data, metadata);
        written = readVdbFile(temporary);
        bytes = std::filesystem::file_size(temporary);
    });
    const VoxelGridMap& g = data.grid;
    summary +=
        fmt::sprintf("wrote %s (%.2f MiB)\n", vdb.c_str(), static_cast<double>(bytes) / 1048576.0);
    summary += fmt::sprintf(
        "grid: %d^3, voxel size %.6g m, origin (%.6g, %.6g, %.6g) m, voxelize %s\n", g.resolution(),
        g.voxelSize(), g.origin().x, g.origin().y, g.origin().z, metadata.voxelize.c_str());
    summary += fmt::sprintf("grids (active voxels):\n");
    for (const char* name : {"density", "albedo", "normal", "radiance", "emission"})
        if (const VdbGridContents* grid = written.find(name))
            summary += fmt::sprintf(
                "  %-9s %zu  %s %s\n", name, grid->voxels.size(), grid->valueType.c_str(),
                grid->gridClass == "fog volume" ? "(fog volume)" : grid->vectorType.c_str());
    if (hasLights)
        summary += fmt::sprintf(
            "radiance: direct light injected from the scene's %zu light%s%s; no indirect "
            "light\n",
            loaded.lights.size(), loaded.lights.size() == 1 ? "" : "s",
            hasEmission ? ", plus emission" : "");
    else
        summary += fmt::sprintf("radiance: the scene has no lights, so it is zero%s\n",
                                hasEmission ? " except for emission" : "");
}

}  // namespace

void addExportCommand(CLI::App& app) {
    auto c = std::make_shared<ExportCommand>();
    CLI::App* command = app.add_subcommand(
        "export",
        "Write the dense voxel volume as OpenVDB (--vdb), or the scene as a Mitsuba 3 scene for a "
        "path-traced reference (--mitsuba)");
    c->scene.addTo(*command);
    c->scene.addLightingTo(*command);
    c->scene.addDynamicTo(*command);
    c->scene.addDynamicOffsetTo(*command);
    // Not ->required(): a missing --vdb is an svogi::Error (exit code 1) like all bad input.
    command->add_option("--vdb", c->vdb, "OpenVDB file to write (.vdb)");
    command->add_option("--mitsuba", c->mitsuba,
                        "Folder to write the Mitsuba 3 scene to (scene.xml, meshes/, textures/)");
    command->add_option("--size", c->size, "Film size WIDTHxHEIGHT (--mitsuba)")
        ->capture_default_str();
    CLI::Option* eye = c->scene.addViewTo(*command);
    command->add_option("--camera", c->camera, "Camera index (--mitsuba)")
        ->capture_default_str()
        ->excludes(eye);
    command->add_option("--res", c->options.resolution, "Voxels per side (a power of two)")
        ->capture_default_str();
    command->add_option("--voxelize", c->voxelize, "Voxelizer coverage: thin|conservative")
        ->capture_default_str();
    command->add_option("--memory-budget", c->memoryBudgetMiB,
                        "GPU memory for voxel structures, MiB (0: 4096)");
    command->callback([c] { c->run(); });
}

}  // namespace svogi::tools
