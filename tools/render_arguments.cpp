#include "tools/render_arguments.hpp"

#include "core/error.hpp"
#include "tools/number_arguments.hpp"

#include <CLI/CLI.hpp>

namespace svogi::tools {

void RenderArguments::addTo(CLI::App& command, CLI::Option* eye) {
    command.add_option("--volume", volume, "Voxel structure: octree|dense")->capture_default_str();
    command.add_option("--res", options.resolution, "Voxels per side (a power of two)")
        ->capture_default_str();
    command.add_option("--mode", mode, "gi|direct|indirect|specular|ao|phong|voxels")
        ->capture_default_str();
    command.add_option("--voxelize", voxelize, "Voxelizer coverage: thin|conservative")
        ->capture_default_str();
    command
        .add_option("--voxelizer", voxelizer,
                    "How voxels are found: raster (the rasterizer on each triangle's dominant "
                    "axis) or compute (triangle-parallel, Schwarz-Seidel tests)")
        ->capture_default_str();
    command
        .add_option("--dynamic-update", dynamicUpdate,
                    "How a moved dynamic mesh is voxelized again: partial (only the dynamic "
                    "meshes, into their own part) or full (everything, for comparison)")
        ->capture_default_str();
    command.add_option("--cones", options.cone.diffuseCones, "Diffuse cones")
        ->capture_default_str();
    command
        .add_option("--aperture", options.cone.diffuseApertureDeg, "Diffuse cone aperture, degrees")
        ->check(finiteFloat())
        ->capture_default_str();
    command
        .add_option("--cone-offset", options.cone.coneOffsetVoxels,
                    "Diffuse, specular and AO cone start offset along the normal, voxels of "
                    "the surface's layer")
        ->check(finiteFloat())
        ->capture_default_str();
    command
        .add_option("--shadows", shadows,
                    "Direct light's shadows: maps (the lights' shadow maps, soft for sphere "
                    "lights), cones (cone-traced through the voxels) or none (unshadowed)")
        ->capture_default_str();
    command
        .add_option("--shadow-cone-offset", options.cone.shadowConeOffsetVoxels,
                    "Shadow cone start offset along the normal, voxels of the surface's layer")
        ->check(finiteFloat())
        ->capture_default_str();
    command
        .add_option("--step-factor", options.cone.stepFactor,
                    "Cone sample spacing, in texel layers of the sampled level (cone_tracing.glsl)")
        ->check(finiteFloat())
        ->capture_default_str();
    command
        .add_option("--cone-max-distance", options.cone.maxDistance,
                    "How far cones go, as a fraction of the volume's side")
        ->check(finiteFloat())
        ->capture_default_str();
    command
        .add_option("--bounces", options.bounces,
                    "Bounces of light the voxels hold: 1 the direct light, each more one gather "
                    "of the voxels' own light (1 to 8)")
        ->capture_default_str();
    command.add_option("--voxel-level", options.cone.voxelLevel, "Mip level for --mode voxels")
        ->capture_default_str();
    command.add_flag_callback(
        "--isotropic", [this] { options.mip.anisotropic = false; },
        "Isotropic mip levels only (no 6-direction anisotropic voxels)");
    command.add_flag_callback(
        "--full-plan", [this] { options.skipUnneeded = false; },
        "Run every stage, cone and mip level, also those the image does not read (the same "
        "image, slower: a check of the stage plan)");
    command.add_flag_callback(
        "--no-empty-space-skipping", [this] { options.cone.emptySpaceSkipping = false; },
        "Sample every cone step, also in empty octree regions (the same image, slower)");
    command
        .add_option("--temporal-history", options.cone.temporalHistory,
                    "Temporal accumulation of the diffuse gather over frames: the share of the "
                    "last frame's light kept at each surface point, in [0, 1), from the second "
                    "frame of a sequence on (0: off; 0.92, svogi render's default, meets the "
                    "motion targets with a lag of 12.5 frames; docs/cone_model.md section 7)")
        ->check(finiteFloat())
        ->capture_default_str();
    command.add_flag_callback(
        "--no-interleaved-cones", [this] { options.cone.interleavedCones = false; },
        "Trace the same diffuse cone set at every pixel, unfiltered (the default turns it per "
        "pixel over 4x4 tiles and filters the gather on each surface: docs/cone_model.md)");
    CLI::Option* camera =
        command.add_option("--camera", options.camera, "Camera index")->capture_default_str();
    if (eye != nullptr)
        camera->excludes(eye);
    command.add_option("--shadow-res", options.shadow.resolution, "Shadow map texels per side")
        ->capture_default_str();
    command
        .add_option("--memory-budget", memoryBudgetMiB,
                    "GPU memory for voxel structures, MiB (0: 4096); the shadow maps must fit "
                    "it too")
        ->check(finiteFloat());
}

RenderOptions RenderArguments::resolve() const {
    RenderOptions o = options;
    o.volume = parseVolumeKind(volume);
    o.cone.mode = parseConeTraceMode(mode);
    o.voxelize = parseVoxelizeMode(voxelize, "--voxelize");
    o.voxelizer = parseVoxelizeMethod(voxelizer, "--voxelizer");
    o.dynamicUpdate = parseDynamicUpdate(dynamicUpdate);
    o.cone.directShadows = parseDirectShadows(shadows);
    SVOGI_CHECK(memoryBudgetMiB >= 0.0, "--memory-budget {} MiB is negative", memoryBudgetMiB);
    // A size_t of bytes holds 2^44 MiB; no device has a millionth of that.
    constexpr double kLargestBudgetMiB = 1ull << 40;
    SVOGI_CHECK(memoryBudgetMiB <= kLargestBudgetMiB,
                "--memory-budget {} MiB is over {:.0f} MiB, more than any device has",
                memoryBudgetMiB, kLargestBudgetMiB);
    o.memoryBudgetBytes = static_cast<std::size_t>(memoryBudgetMiB * 1048576.0);
    return o;
}

}  // namespace svogi::tools
