#pragma once
// Stage "voxelize_fragments" (octree path, step 3): the voxelize stage's draw
// (gpu/voxelize/voxelize.hpp: same shaders, same rule, same quantisation) with the fragment-list
// output (shaders/include/voxel_output_fragments.glsl): every fragment takes an index from an
// atomic counter and writes one record (shaders/shared/octree_types.h; unpacked on the CPU by
// core/reference/voxel_fragments.hpp) when the index is below the list's capacity. After the draw
// the count is read back (one read-back per voxelization); a count over the capacity grows the list
// to exactly the count and draws again, so an overflow is never silent: passes() says 2.
// Because the quantisation is the dense voxelizer's, the per-voxel sums of the list equal the
// dense stage's accumulator sums exactly (the octree's leaves equal the dense voxels).
//
// Options (VoxelFragmentListOptions):
// | key                 | default | unit      | meaning                                          |
// |---------------------|---------|-----------|--------------------------------------------------|
// | initial_capacity    | 0       | fragments | first run's list size; 0: estimate 6 N^2 + T     |
// |                     |         |           | (a closed surface around the grid, T triangles)  |
// | memory_budget_bytes | 2 GiB   | bytes     | largest fragment list this stage may allocate    |
// | mode                | "thin"  |           | "thin" or "conservative"
// (gpu/voxelize/voxelize.hpp) | | method              | raster  |           | "raster" or "compute"
// (gpu/voxelize/voxelize.hpp)   | | large_triangle_columns | 256  | columns   | compute: a
// triangle's columns above which a work | |                     |         |           | group
// shares it (gpu/voxelize/voxelize_compute.hpp) | Later runs start from the current list (at least
// the last count), so a steady scene draws once.
//
// Inputs:
//  - GpuScene: as the voxelize stage (vertex array, materials SSBO at SVOGI_MATERIAL_BINDING,
//    base-colour texture array at SVOGI_BASE_COLOR_UNIT).
//  - VoxelGridMap: origin, voxel size, N (a power of two, 2 <= N <= 2048: 11 bits per axis).
// Outputs:
//  - fragments(): SSBO (bound at SVOGI_FRAGMENT_LIST_BINDING during the draw) of capacity()
//    records of wordsPerFragment() uint32 words (3, or 6 with emission); the first
//    fragmentCount() are valid, in no particular order (scheduling decides it).
//  - fragmentCount(), hasEmission(), emissionUnit() (the dense path's, voxelEmissionUnit).
// Internal: the counter buffer (SVOGI_FRAGMENT_COUNTER_BINDING): word 0 the count, word 1 the
// number of times it wrapped past 2^32 (a run that wraps throws).
//
// Limits: the list (capacity * 12 bytes, 24 with emission) must fit the memory budget, and
// GL_MAX_SHADER_STORAGE_BLOCK_SIZE (llvmpipe: 128 MiB, about 11 million fragments) unless the
// device addresses a larger binding whole (gpu/platform/storage_reach.hpp; llvmpipe does, so
// Sponza's 38 million fragments at 2048^3 fit); a scene with more fragments throws svogi::Error
// naming the count, the bytes and the limit. The first list, sized by an estimate, stays within
// the advertised limit; a count beyond it regrows the list to the count.

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/gpu_scene.hpp"
#include "gpu/voxelize/voxelize.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace svogi {

struct VoxelFragmentListOptions {
    /// Records of the first run's list; 0: estimated from N and the triangle count.
    std::size_t initialCapacity = 0;
    /// Largest fragment list the stage may allocate, in bytes.
    std::size_t memoryBudgetBytes = std::size_t{2} << 30;
    /// Thin or conservative coverage (VoxelizeMode).
    VoxelizeMode mode = VoxelizeMode::Thin;
    /// The rasterizer or the compute voxelizer (VoxelizeMethod).
    VoxelizeMethod method = VoxelizeMethod::Raster;
    /// Compute method: columns above which a triangle is shared by a work group.
    std::uint32_t largeTriangleColumns = VoxelizeCompute::kDefaultLargeTriangleColumns;

    /// {"initial_capacity": ..., "memory_budget_bytes": ..., "mode": "conservative", "method":
    /// "compute", "large_triangle_columns": C} ("mode" only when not thin, the last two only for
    /// the compute method).
    nlohmann::json toJson() const;
};

class VoxelFragmentListStage {
  public:
    /// Compiles the draw programs (with and without emission).
    explicit VoxelFragmentListStage(const VoxelFragmentListOptions& options = {});

    /// Voxelizes the scene over `grid` into the fragment list, growing it and drawing again
    /// when the count exceeds it. Throws svogi::Error for a bad N (not a power of two in
    /// [2, 2048], beyond the device's projection), an explicit initialCapacity or a count
    /// beyond the limits above. With a timer, times "voxelize_fragments" (both passes).
    ///
    /// Dynamic objects: `part` chooses the meshes, and `keepFirst` > 0 keeps the first keepFirst
    /// records of the last run (the static meshes' fragments) and appends behind them, so that
    /// only the dynamic meshes are drawn again (a grown list copies the kept records over).
    void run(const GpuScene& scene, const VoxelGridMap& grid, GpuTimer* timer = nullptr,
             ScenePart part = ScenePart::All, std::uint32_t keepFirst = 0);

    /// The largest first list, in records, with or without emission: the budget's and the
    /// advertised block limit's (a count past it regrows the list, if the device reaches).
    std::uint64_t maxCapacity(bool withEmission) const;

    const VoxelFragmentListOptions& options() const { return m_options; }
    /// The fragment list of the last run (empty before the first).
    const GlBuffer& fragments() const { return m_fragments; }
    /// Valid records in fragments() after the last run.
    std::uint32_t fragmentCount() const { return m_count; }
    /// Whether the last run's records carry emission (the scene has an emissive material).
    bool hasEmission() const { return m_hasEmission; }
    /// uint32 words per record of the last run (3, or 6 with emission).
    std::uint32_t wordsPerFragment() const { return m_wordsPerFragment; }
    /// The emission fixed-point unit of the last run (0 without emission).
    double emissionUnit() const { return m_emissionUnit; }
    /// Records fragments() holds.
    std::uint32_t capacity() const { return m_capacity; }
    /// Draws of the last run: 1, or 2 when the list was grown.
    int passes() const { return m_passes; }
    /// Frees the list (the octree keeps only what it built from it); the next run allocates
    /// one of the same capacity. Counts and flags of the last run stay.
    void release();
    /// GPU bytes the stage holds between runs.
    std::size_t bytes() const { return m_fragments.size() + m_counter.size(); }

  private:
    /// What a user can change for a scene whose fragments do not fit (for the errors).
    std::string fewerFragments() const;
    // A list of `capacity` records; the first `keep` records of the old one are copied over.
    void allocate(std::uint64_t capacity, std::uint32_t words, std::uint32_t keep = 0);
    // Sets the counter to `first`, draws `part`, and returns the count (the one read-back).
    std::uint32_t drawPass(const GpuScene& scene, const VoxelGridMap& grid, int variant,
                           ScenePart part, std::uint32_t first);

    VoxelFragmentListOptions m_options;
    VoxelizeDraw m_drawPass;
    ShaderProgram m_draw[2];  // [withEmission]
    GlBuffer m_fragments;
    GlBuffer m_counter;
    std::uint32_t m_capacity = 0;
    std::uint32_t m_count = 0;
    int m_resolution = 0;  // of the last run's grid
    std::uint32_t m_wordsPerFragment = 0;
    bool m_hasEmission = false;
    double m_emissionUnit = 0.0;
    int m_passes = 0;
};

}  // namespace svogi
