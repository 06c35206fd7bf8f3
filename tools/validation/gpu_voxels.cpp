#include "tools/validation/gpu_voxels.hpp"

#include "core/error.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/setting_names.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/voxelize/solid_voxelize.hpp"

#include <fmt/format.h>

#include <chrono>

namespace svogi::tools {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

GpuVoxels runSurfaceVoxelizer(const GpuScene& gpuScene, const VoxelGridMap& grid, VoxelizeMode mode,
                              VoxelizeMethod method, std::size_t memoryBudgetBytes,
                              const CpuWorkLimits& limits) {
    VoxelFragmentListOptions listOptions;
    listOptions.memoryBudgetBytes = memoryBudgetBytes;
    listOptions.mode = mode;
    listOptions.method = method;
    VoxelFragmentListStage stage(listOptions);
    GpuTimer timer;
    const auto start = std::chrono::steady_clock::now();
    stage.run(gpuScene, grid, &timer);
    limits.checkTime("the GPU voxelizer");
    // The download, the unpacked fragments and the voxels they average into.
    constexpr std::uint64_t kUnpackedBytesPerFragment = 64;
    limits.requireMemory(
        fmt::format("the CPU copy of the GPU's {} voxel fragments", stage.fragmentCount()),
        std::uint64_t{stage.fragmentCount()} * (std::uint64_t{stage.wordsPerFragment()} * 4 +
                                                kUnpackedBytesPerFragment + sizeof(CpuVoxel)),
        fmt::format("{} bytes per fragment downloaded, unpacked and averaged",
                    stage.wordsPerFragment() * 4 + kUnpackedBytesPerFragment + sizeof(CpuVoxel)));
    const std::vector<std::uint32_t> words = stage.fragments().downloadValues<std::uint32_t>(
        0, std::size_t{stage.fragmentCount()} * stage.wordsPerFragment());
    const double drawSeconds = secondsSince(start);
    timer.collect(true);
    GpuVoxels out;
    out.voxels = voxelsOfFragments(unpackVoxelFragments(words, stage.hasEmission()), grid,
                                   stage.emissionUnit());
    for (const CpuVoxel& v : out.voxels)
        out.set.push_back(grid.linearIndex(v.voxel));
    out.report = {{"stage", "voxelize_fragments"},
                  {"voxelize_mode", voxelizeModeName(listOptions.mode)},
                  {"voxelizer", voxelizeMethodName(method)},
                  {"voxels", out.set.size()},
                  {"fragments", stage.fragmentCount()},
                  {"passes", stage.passes()},
                  {"wall_seconds", drawSeconds},
                  {"timings", timer.toJson()}};
    return out;
}

GpuVoxels runSolidVoxelizer(const GpuScene& gpuScene, const VoxelGridMap& grid,
                            std::size_t memoryBudgetBytes, const CpuWorkLimits& limits) {
    SolidVoxelizeOptions solidOptions;
    solidOptions.memoryBudgetBytes = memoryBudgetBytes;
    SolidVoxelizeStage stage(solidOptions);
    GpuTimer timer;
    const auto start = std::chrono::steady_clock::now();
    stage.run(gpuScene, grid, &timer);
    limits.checkTime("the GPU solid voxelizer");
    limits.requireMemory(
        fmt::format("the CPU copy of the GPU's solid {}^3 grid", grid.resolution()),
        denseGridBytes(grid.resolution(), 8.0), "at most 8 bytes per voxel of the grid");
    GpuVoxels out;
    out.set = stage.downloadVoxels();
    const double seconds = secondsSince(start);
    timer.collect(true);
    out.report = {{"stage", "solid_voxelize"},
                  {"voxels", out.set.size()},
                  {"wall_seconds", seconds},
                  {"timings", timer.toJson()}};
    return out;
}

}  // namespace

ValidationMode parseValidationMode(const std::string& name) {
    if (name == "thin")
        return ValidationMode::Thin;
    if (name == "conservative")
        return ValidationMode::Conservative;
    if (name == "solid")
        return ValidationMode::Solid;
    throw Error(fmt::format("{}: unknown mode (expected thin, conservative or solid)",
                            settingName("mode", name)));
}

const char* toString(ValidationMode mode) {
    switch (mode) {
        case ValidationMode::Thin:
            return "thin";
        case ValidationMode::Conservative:
            return "conservative";
        case ValidationMode::Solid:
            return "solid";
    }
    return "?";
}

GpuVoxels voxelizeOnGpu(const GpuScene& scene, const VoxelGridMap& grid, ValidationMode mode,
                        VoxelizeMethod method, std::size_t memoryBudgetBytes,
                        const CpuWorkLimits& limits) {
    if (mode == ValidationMode::Solid)
        return runSolidVoxelizer(scene, grid, memoryBudgetBytes, limits);
    return runSurfaceVoxelizer(
        scene, grid, mode == ValidationMode::Thin ? VoxelizeMode::Thin : VoxelizeMode::Conservative,
        method, memoryBudgetBytes, limits);
}

}  // namespace svogi::tools
