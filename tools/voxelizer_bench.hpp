#pragma once
// svogi bench voxelizers (bench/README.md "Step 10: the compute voxelizer"): the rasterizer
// and the compute voxelizer (gpu/voxelize/voxelize_compute.hpp) side by side, per scene,
// resolution and mode, in the same run. Each row times the dense voxelize stage (sums and
// resolve) and the octree's voxel-fragment list, mean of `repeats` runs after a warm-up (wall
// clock, glFinish around each run: llvmpipe's timer queries read 0), and gives the voxels and
// fragments each method produced, the GPU bytes the stage holds, and how many voxels the two
// methods' sets differ by (thin: the compute voxelizer gives the 6-separating set, the
// rasterizer one voxel per covered pixel centre; conservative: both give C, up to ties).

#include <functional>
#include <string>
#include <vector>

namespace svogi::tools {

struct VoxelizerBenchOptions {
    std::vector<std::string> scenes = {"cornell", "cornell_bunny", "sponza"};
    std::vector<int> resolutions = {64, 128, 256};
    int repeats = 3;
    std::string sponzaPath;  ///< Sponza's glTF
};

struct VoxelizerBenchRow {
    std::string scene;
    unsigned triangles = 0;
    int resolution = 0;
    std::string mode;          ///< thin, conservative
    std::string method;        ///< raster, compute
    double denseMs = 0.0;      ///< voxelize + voxelize_resolve, mean
    double fragmentsMs = 0.0;  ///< voxelize_fragments, mean
    unsigned long long voxels = 0;
    unsigned long long fragments = 0;
    unsigned largeTriangles = 0;             ///< compute: triangles shared by a work group
    double stageMiB = 0.0;                   ///< the dense stage's buffers between runs
    unsigned long long differingVoxels = 0;  ///< against the other method's set (second row)
};

/// Runs every scene, resolution, mode and method on the current GL context; `progress` gets
/// each row when it is done.
std::vector<VoxelizerBenchRow> runVoxelizerBench(
    const VoxelizerBenchOptions& options,
    const std::function<void(const VoxelizerBenchRow&)>& progress);

/// The rows as a Markdown table, with the compute / raster time ratio per pair.
std::string voxelizerTable(const std::vector<VoxelizerBenchRow>& rows,
                           const VoxelizerBenchOptions& options);
/// The rows as JSON ({"schema": "svogi-bench-voxelizers/1", "repeats": K, "rows": [...]}, one
/// object per row with the fields above), for bench/voxelizer_plot.py.
std::string voxelizerJson(const std::vector<VoxelizerBenchRow>& rows,
                          const VoxelizerBenchOptions& options);

}  // namespace svogi::tools
