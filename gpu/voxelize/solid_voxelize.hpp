#pragma once
// Stage "solid_voxelize": the voxels whose centre lies inside a closed mesh, by parity (XOR)
// fill on the GPU (Eisemann and Decoret 2008, "Single-pass GPU solid voxelization for real-time
// applications"; Schwarz and Seidel 2010, "Fast parallel surface and solid voxelization on
// GPUs"). It is the GPU side of `svogi validate --mode solid`, compared with
// validation/cgal_reference.hpp's cgalSolidVoxels.
//
// Rule: every triangle is projected along z (not on its dominant axis) onto an N x N
// framebuffer without attachments; a fragment at pixel (i, j) with surface depth z (grid units,
// the triangle's plane at the pixel centre (i + 0.5, j + 0.5); see Snapping for a centre outside
// the triangle) flips the bit of every voxel (i, j, k) of its column whose centre lies on or
// above the surface: k + 0.5 >= z. After all of a mesh's triangles, a voxel's bit is the parity of
// the surface crossings at or below its centre, so for a closed mesh a set bit means inside. The
// tie rule makes the solid half-open along z like the grid's voxels (core/grid/voxel_grid_map.hpp):
// a centre exactly on a face whose inside lies above it (a lower face) is inside, one exactly on a
// face whose inside lies below it (an upper face) is outside. The CGAL reference counts both as
// outside (strictly inside only), so the two differ exactly on voxel centres lying on a lower face.
//
// Watertightness: GL's rasterization rule covers a pixel centre on an edge shared by two
// triangles exactly once (GL 4.5 core, 14.6.1); a silhouette edge, whose two triangles project
// to the same side of it, covers such a centre twice or not at all. Either way the parity of a
// column's crossings is that of a closed surface. (A centre exactly on a projected vertex
// relies on the rasterizer's tie rule partitioning the fan around it, which the top-left rule
// of the drivers in use does, though the spec only states it for edges.) Triangles seen edge-on
// (zero projected area) produce no fragments, which is right: a column through such a face
// touches it without crossing it. The rasterizer snaps vertices to its sub-pixel grid (1/256
// pixel on llvmpipe: edges move by up to 1/512 pixel), consistently for shared vertices, so the
// fill stays watertight but centres that close to an edge's projection may go either way.
//
// Snapping: a centre the snapped triangle covers though it lies outside the unsnapped projection
// (within 1/512 pixel of it) takes the depth of the triangle's closest point (in x, y; on an
// edge), not the plane extrapolated there. Extrapolating a steep plane puts the crossing far
// (up to the triangle's depth range) from the surface, and where snapping moves a silhouette
// edge across a centre, the two faces folded over it both cover the centre: their extrapolated
// depths flipped the voxels between them, up to 0.07 voxel from the surface on bunny00 at 512^3
// (the `svogi validate --mode solid` tie rule allows 0.01). At the closest point both faces give
// the shared edge's depth and cancel. The inside test and the closest point are in double.
//
// Determinism: as in gpu/voxelize/voxelize.hpp, grid coordinates are computed in float with
// `precise`, the geometry shader puts each triangle's vertices in a canonical (lexicographic)
// order, and the depth is a flat plane equation evaluated at the pixel centre (or the closest
// point, from the flat vertices), without interpolation, so the result depends on the triangles as
// sets of points, not on their order or winding.
//
// Several meshes: XOR over all of them would give the symmetric difference of overlapping
// solids, while the reference unions the per-mesh inside sets. So each mesh is filled into a
// scratch bit buffer (GpuScene::drawMesh) and ORed into the result by a compute pass
// (shaders/solid_voxelize_merge.comp.glsl); a scene of one mesh is filled straight into the
// result. The result of an open mesh (or one that intersects itself) is undefined: the caller
// checks closedness (the CGAL reference throws for an open mesh).
//
// Options (SolidVoxelizeOptions):
// | key                 | default | unit  | meaning                                         |
// |---------------------|---------|-------|-------------------------------------------------|
// | memory_budget_bytes | 2 GiB   | bytes | largest total of the bit buffers it may allocate |
//
// Inputs:
//  - GpuScene: vertex attribute 0 (position, world space) and its per-mesh index ranges; the
//    other attributes and the materials are not read (alpha masks do not cut solids).
//  - VoxelGridMap: origin, voxel size, N (a power of two >= 2).
// Outputs:
//  - voxels(): the bit buffer, bit-packed per column along z: column (i, j) owns the
//    wordsPerColumn(N) = max(1, N / 32) uint32 words starting at word (i + N * j) *
//    wordsPerColumn(N); voxel (i, j, k) is bit k % 32 of the column's word k / 32. Bits k >= N
//    (N < 32: one word, its low N bits used) are always 0.
//  - downloadVoxels(): the set voxels' linear indices i + N * (j + N * k), sorted.
// Internal: a scratch bit buffer of the same layout, only for scenes of several meshes. Both
// are kept between runs for reuse.
//
// Limits: N must be a power of two of at least 2 within the device's viewport and framebuffer
// limits (VoxelizeDraw::checkResolution); each bit buffer (N^2 * wordsPerColumn(N) * 4 bytes,
// N^3 / 8 for N >= 32) must fit GL_MAX_SHADER_STORAGE_BLOCK_SIZE (llvmpipe: 128 MiB, so N <=
// 1024), and both together the memory budget. Errors are svogi::Error naming N, the bytes and
// the limit, thrown before anything is allocated.

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/gpu_scene.hpp"

#include "shaders/shared/solid_voxelize_params.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svogi {

struct SolidVoxelizeOptions {
    /// Largest total of the bit buffers (result and scratch) the stage may allocate, in bytes.
    std::size_t memoryBudgetBytes = std::size_t{2} << 30;
};

class SolidVoxelizeStage {
  public:
    /// Compiles the fill and merge programs.
    explicit SolidVoxelizeStage(const SolidVoxelizeOptions& options = {});

    /// Fills voxels() with the solid voxels of the scene over `grid` (see the header comment).
    /// Throws svogi::Error before any GPU work for settings that cannot work (checkSettings).
    /// With a timer, times "solid_voxelize" (clears, draws and merges).
    void run(const GpuScene& scene, const VoxelGridMap& grid, GpuTimer* timer = nullptr);

    /// Throws svogi::Error naming N, the bytes and the limit when N^3 cannot be voxelized: N
    /// not a power of two >= 2 or beyond the projection limits, a bit buffer over
    /// GL_MAX_SHADER_STORAGE_BLOCK_SIZE, or the buffers (two when `meshCount` > 1) over the
    /// memory budget.
    void checkSettings(int resolution, std::size_t meshCount) const;
    /// uint32 words per column: max(1, N / 32).
    static std::uint32_t wordsPerColumn(int resolution);
    /// Bytes of one bit buffer for N^3.
    static std::size_t bitBufferBytes(int resolution);

    const SolidVoxelizeOptions& options() const { return m_options; }
    /// The result bit buffer of the last run (layout in the header comment); empty before.
    const GlBuffer& voxels() const { return m_result; }
    /// N of the last run (0 before the first).
    int resolution() const { return m_resolution; }
    /// The last run's solid voxels as sorted linear indices i + N * (j + N * k). Reads back
    /// (waits for the GPU). Empty before the first run.
    std::vector<std::uint64_t> downloadVoxels() const;
    /// GPU bytes the stage holds between runs.
    std::size_t bytes() const { return m_result.size() + m_scratch.size(); }

  private:
    SolidVoxelizeOptions m_options;
    ShaderProgram m_fill;
    ShaderProgram m_merge;
    UniformBlock<SolidVoxelizeParams> m_params;
    GlFramebuffer m_framebuffer;
    int m_framebufferSize = 0;
    GlBuffer m_result;
    GlBuffer m_scratch;
    int m_resolution = 0;
};

}  // namespace svogi
