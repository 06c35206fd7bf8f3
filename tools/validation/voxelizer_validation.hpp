#pragma once
// `svogi validate`: the GPU voxelizer's output for one mesh and mode against the exact CPU
// references (validation/), with every number the command prints and writes as JSON.
//
// Per mode, what the GPU produces and what it is held to (docs/validation.md gives the rules):
//  - thin: the voxel-fragment list (gpu/octree/voxel_fragment_list.hpp, the octree path's input;
//    its voxels are the dense path's, tested). References: the 6-separating set of Schwarz &
//    Seidel (its definition, primary) and CGAL's exact set C. With the rasterizer (plain
//    rasterization) it must have no extra voxel against either; recall is what it is, and is
//    reported. With the compute voxelizer (--voxelizer compute) it must equal the 6-separating
//    set outside that set's tie band (sixSeparatingTieBand, 1e-4 voxel): no extra and no missed
//    voxel.
//  - conservative: the same list in conservative mode (either voxelizer) against CGAL's C: no
//    extra and no missed voxel outside the tie band (voxels a triangle touches or misses by at most
//    1e-4 voxel, core/reference/conservative_voxelizer.hpp). OpenVDB's distance bracket of C is
//    checked alongside.
//  - solid: gpu/voxelize/solid_voxelize.hpp (voxel centres inside, by parity) against CGAL's solid
//  set;
//    a difference counts as a tie only when the voxel's centre lies within 0.01 voxel of the
//    surface (rasterizer snapping). An open mesh has no solid reference: an error.
// For every mode: counts, extra and missed voxels, precision, recall, IoU, Dice and both
// directed Hausdorff distances (voxels); for thin and conservative, a leak test (6- and
// 26-connected floods from outside against the voxel centres inside a closed mesh) and the
// colour and normal error on the voxels both sets share against the closest surface point.
//
// Bounds (docs/validation.md): every CPU structure sized by the input is checked
// against cpuMemoryBudgetBytes before it is allocated, and the work stops at timeLimitSeconds,
// each with a one-line svogi::Error naming the structure or the stage. The scene's degenerate
// and repeated triangles are counted in the report (core/scene/triangle_census.hpp); the set
// references (C, the 6-separating set, the tie bands, OpenVDB's bracket) run on the soup
// without repeated triangles, which gives the same sets; the solid set and the attributes see
// every triangle.

#include "core/grid/voxel_grid_map.hpp"
#include "core/reference/cpu_work_limits.hpp"
#include "core/scene/scene.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "tools/validation/gpu_voxels.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace svogi::tools {

struct ValidationOptions {
    int resolution = 64;
    ValidationMode mode = ValidationMode::Conservative;
    /// Thin and conservative modes: the rasterizer or the compute voxelizer.
    VoxelizeMethod method = VoxelizeMethod::Raster;
    /// GPU memory the voxelizer may use, bytes.
    std::size_t memoryBudgetBytes = std::size_t{2} << 30;
    /// CPU memory each reference structure may use, bytes (core/reference/cpu_work_limits.hpp).
    std::uint64_t cpuMemoryBudgetBytes = CpuWorkLimits::defaultMemoryBudgetBytes();
    /// Wall time the validation may take from its start, seconds; <= 0: no limit.
    double timeLimitSeconds = 600.0;
    /// Folder for slice images (empty: none).
    std::filesystem::path imagesDirectory;
    /// Progress lines on stderr for long references.
    bool progress = true;

    /// Sets both budgets from MiB, as the command's flags and the module's keywords carry them;
    /// throws svogi::Error naming the setting (memory-budget, cpu-memory-budget).
    void setBudgetsMiB(double gpuMiB, double cpuMiB);
    /// Throws svogi::Error naming the setting (before any work).
    void validate() const;
};

/// The outcome: the JSON report (layout in docs/validation.md) and the verdict.
struct ValidationResult {
    nlohmann::json report;
    bool passed = false;
    std::string verdict;  ///< one line: what was required and whether it held
    /// Which summary line the verdict rests on, and why the cross-check lines do not decide it.
    std::string decidedBy;
};

/// Runs the GPU voxelizer (a headless context must be current) and the references on `scene`.
/// Throws svogi::Error for bad settings, an empty scene, or solid mode on an open mesh.
ValidationResult validateVoxelizer(const Scene& scene, const ValidationOptions& options);

/// The report as the lines the command prints.
std::string validationSummary(const ValidationResult& result);

}  // namespace svogi::tools
