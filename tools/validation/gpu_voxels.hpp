#pragma once
// The voxels the GPU voxelizer produces for one mode, downloaded: what `svogi validate` holds
// to the references (tools/validation/voxelizer_validation.hpp) and what the Python module's
// voxelize() returns (docs/python.md), from one piece of code so that the two count the same.
//  - thin, conservative: the voxel-fragment list (gpu/octree/voxel_fragment_list.hpp, the
//    octree path's input; its voxels are the dense path's, tested), averaged per voxel on the
//    CPU exactly as the dense resolve averages them (core/reference/voxel_fragments.hpp);
//  - solid: gpu/voxelize/solid_voxelize.hpp (voxel centres inside, by parity); no attributes.
// Each CPU copy is checked against the limits' memory budget before it is made.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/voxelize.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace svogi::tools {

enum class ValidationMode { Thin, Conservative, Solid };
/// "thin", "conservative" or "solid"; throws svogi::Error naming the value otherwise.
ValidationMode parseValidationMode(const std::string& name);
const char* toString(ValidationMode mode);

/// What the GPU produced: the voxel set and, for the surface modes, each voxel's means.
struct GpuVoxels {
    std::vector<std::uint64_t> set;  ///< linear indices (VoxelGridMap::linearIndex), ascending
    std::vector<CpuVoxel> voxels;    ///< surface modes only, ordered as `set`
    /// {stage, voxels, wall_seconds, timings, ...}: the report's "gpu" entry.
    nlohmann::json report;
};

/// Runs the voxelizer of `mode` (with `method` for the surface modes) on `scene` over `grid`
/// and downloads its voxels; a headless context must be current. Throws svogi::Error when a
/// copy would exceed the limits' budget or the time limit has passed.
GpuVoxels voxelizeOnGpu(const GpuScene& scene, const VoxelGridMap& grid, ValidationMode mode,
                        VoxelizeMethod method, std::size_t memoryBudgetBytes,
                        const CpuWorkLimits& limits);

}  // namespace svogi::tools
