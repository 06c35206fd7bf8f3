#include "tools/voxelizer_bench.hpp"

#include "core/error.hpp"
#include "gpu/octree/voxel_fragment_list.hpp"
#include "gpu/platform/gl.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/dense_volume.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tools/bench_matrix.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace svogi::tools {

namespace {

constexpr std::size_t kBudget = std::size_t{2} << 30;

// Mean milliseconds of `repeats` calls after one warm-up, each between glFinish calls.
template <typename F>
double meanMs(int repeats, F&& run) {
    run();
    glFinish();
    double total = 0.0;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        run();
        glFinish();
        total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count();
    }
    return total / repeats;
}

unsigned long long symmetricDifference(const std::vector<std::uint64_t>& a,
                                       const std::vector<std::uint64_t>& b) {
    std::vector<std::uint64_t> d;
    std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d));
    return d.size();
}

}  // namespace

std::vector<VoxelizerBenchRow> runVoxelizerBench(
    const VoxelizerBenchOptions& options,
    const std::function<void(const VoxelizerBenchRow&)>& progress) {
    SVOGI_CHECK(options.repeats >= 1 && options.repeats <= 1000,
                "bench voxelizers: --repeats {} is not 1 to 1000", options.repeats);
    std::vector<VoxelizerBenchRow> rows;
    for (const std::string& name : options.scenes) {
        const Scene scene = loadBenchScene(name, SVOGI_SOURCE_DIR, options.sponzaPath);
        const GpuScene gpuScene(scene);
        for (const int n : options.resolutions) {
            const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), n);
            for (const VoxelizeMode mode : {VoxelizeMode::Thin, VoxelizeMode::Conservative}) {
                std::vector<std::uint64_t> first;
                for (const VoxelizeMethod method :
                     {VoxelizeMethod::Raster, VoxelizeMethod::Compute}) {
                    VoxelizerBenchRow row;
                    row.scene = name;
                    row.triangles = gpuScene.triangleCount();
                    row.resolution = n;
                    row.mode = voxelizeModeName(mode);
                    row.method = voxelizeMethodName(method);
                    {
                        VoxelizeOptions o;
                        o.memoryBudgetBytes = kBudget;
                        o.mode = mode;
                        o.method = method;
                        VoxelizeStage stage(o);
                        DenseVolume volume =
                            DenseVolume::allocate(grid, gpuScene.hasEmissiveMaterial(), kBudget);
                        row.denseMs = meanMs(options.repeats, [&] { stage.run(gpuScene, volume); });
                        const std::vector<std::uint64_t> set = volume.occupiedVoxels();
                        row.voxels = set.size();
                        row.stageMiB = static_cast<double>(stage.bytes()) / 1048576.0;
                        if (method == VoxelizeMethod::Compute)
                            row.largeTriangles = stage.lastLargeTriangles();
                        if (first.empty())
                            first = set;
                        else
                            row.differingVoxels = symmetricDifference(first, set);
                    }
                    {
                        VoxelFragmentListOptions o;
                        o.memoryBudgetBytes = kBudget;
                        o.mode = mode;
                        o.method = method;
                        VoxelFragmentListStage stage(o);
                        row.fragmentsMs =
                            meanMs(options.repeats, [&] { stage.run(gpuScene, grid); });
                        row.fragments = stage.fragmentCount();
                    }
                    rows.push_back(row);
                    progress(row);
                }
            }
        }
    }
    return rows;
}

std::string voxelizerTable(const std::vector<VoxelizerBenchRow>& rows,
                           const VoxelizerBenchOptions& options) {
    std::string out = fmt::format(
        "Voxelizers side by side (`svogi bench voxelizers`): mean of {} runs after a warm-up, "
        "wall clock with glFinish. *dense*: the voxelize stage (sums and resolve); *fragments*: "
        "the octree's voxel-fragment list. *differ*: voxels in one method's dense set and not "
        "the other's.\n\n",
        options.repeats);
    out +=
        "| scene | triangles | N | mode | method | dense ms | fragments ms | compute / raster "
        "(dense, fragments) | voxels | fragments | large triangles | stage MiB | differ |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const VoxelizerBenchRow& r = rows[i];
        std::string ratio;
        if (r.method == "compute" && i > 0 && rows[i - 1].method == "raster")
            ratio = fmt::format("{:.2f}, {:.2f}", r.denseMs / rows[i - 1].denseMs,
                                r.fragmentsMs / rows[i - 1].fragmentsMs);
        out += fmt::format(
            "| {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {} | {} | {} | {} | {:.2f} | {} |\n",
            r.scene, r.triangles, r.resolution, r.mode, r.method, r.denseMs, r.fragmentsMs, ratio,
            r.voxels, r.fragments, r.method == "compute" ? std::to_string(r.largeTriangles) : "",
            r.stageMiB, r.method == "compute" ? std::to_string(r.differingVoxels) : "");
    }
    return out;
}

std::string voxelizerJson(const std::vector<VoxelizerBenchRow>& rows,
                          const VoxelizerBenchOptions& options) {
    nlohmann::json out = {{"schema", "svogi-bench-voxelizers/1"}, {"repeats", options.repeats}};
    nlohmann::json list = nlohmann::json::array();
    for (const VoxelizerBenchRow& r : rows)
        list.push_back({{"scene", r.scene},
                        {"triangles", r.triangles},
                        {"resolution", r.resolution},
                        {"mode", r.mode},
                        {"method", r.method},
                        {"dense_ms", r.denseMs},
                        {"fragments_ms", r.fragmentsMs},
                        {"voxels", r.voxels},
                        {"fragments", r.fragments},
                        {"large_triangles", r.largeTriangles},
                        {"stage_mib", r.stageMiB},
                        {"differing_voxels", r.differingVoxels}});
    out["rows"] = std::move(list);
    return out.dump(2) + "\n";
}

}  // namespace svogi::tools
