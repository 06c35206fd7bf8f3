#pragma once
// The voxelize stage's compute method (VoxelizeMethod::Compute): a triangle-parallel voxelizer
// in one compute program (shaders/voxelize_compute.comp.glsl) with the triangle/box tests of
// Schwarz and Seidel 2010, for devices whose raster hardware is weak (data-centre GPUs expose
// little of it) and for triangles much larger or smaller than a voxel. Both voxel outputs use
// it through VoxelizeDraw (gpu/voxelize/voxelize.hpp): the dense sums and the octree's fragment
// list, with the same output includes as the rasterizer.
//
// Sets (core/reference/conservative_voxelizer.hpp defines both and computes them on the CPU):
//  - thin: the 6-separating set, by its definition (not the rasterizer's one voxel per covered
//    pixel centre, which it contains up to ties; the rasterizer's set is what VoxelizeMethod::
//    Raster gives);
//  - conservative: every voxel whose closed box, grown by kConservativeTieBracket, meets the
//    triangle: the rasterizer's conservative set, without its dilation.
// Attributes: those of the voxel's column centre projected on the triangle along its dominant
// axis, clamped to the triangle (the rasterizer takes the pixel centre, extrapolated off the
// triangle in conservative mode), so the two methods agree on every voxel whose column centre
// lies on the triangle, up to float round-off.
//
// Work: pass 0 runs one invocation per triangle (64 per group, groups in rows of 65,535, see
// gpu/platform/dispatch.hpp); a triangle with more than largeTriangleColumns bounding-box
// columns on its dominant axis is listed instead, and pass 1 (glDispatchComputeIndirect, one
// group per listed triangle) shares its columns among 64 invocations. The list holds up to
// min(triangles, 65,535) entries; triangles beyond it stay in pass 0.
//
// Inputs: GpuScene's positions, normals, uvs, material ids and indices as storage buffers
// (GpuScene::bindTrianglesForCompute, SVOGI_SCENE_*_BINDING = 5..9), its materials and texture
// array; the output's buffers, bound by the caller. Internal: the large-triangle list (binding
// SVOGI_LARGE_TRIANGLE_BINDING, 16 + 4 * entries bytes).
// Limits: the program uses up to 10 shader storage blocks; checkDevice() throws on a device
// whose GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS is smaller (GL guarantees 8).

#include "core/grid/voxel_grid_map.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/gpu_scene.hpp"

#include "shaders/shared/voxelize_params.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace svogi {

enum class VoxelizeMode;

class VoxelizeCompute {
  public:
    /// Shader storage blocks the program declares at most (materials, five scene buffers, the
    /// list, and the output's two or one).
    static constexpr int kStorageBlocks = 9;
    /// Columns above which a triangle goes to pass 1.
    static constexpr std::uint32_t kDefaultLargeTriangleColumns = 256;

    explicit VoxelizeCompute(std::uint32_t largeTriangleColumns = kDefaultLargeTriangleColumns);

    /// The program for an output (`defines` as for the rasterizer's programs) and a mode.
    static ShaderProgram compile(const std::string& label, std::vector<ShaderDefine> defines,
                                 VoxelizeMode mode);
    /// Throws svogi::Error, prefixed with `stage`, when this device cannot run the program.
    static void checkDevice(std::string_view stage);

    /// Completes `params` (the grid's and the output's members set by VoxelizeDraw::draw) with
    /// the triangles of `part` of the scene and each pass, sets them in `block` and runs both
    /// passes with `program`; the caller binds the output's buffers first and issues the
    /// barrier after.
    void run(const GpuScene& scene, ShaderProgram& program, VoxelizeParams params,
             UniformBlock<VoxelizeParams>& block, ScenePart part = ScenePart::All);

    std::uint32_t largeTriangleColumns() const { return m_largeTriangleColumns; }
    /// Triangles the last run() gave to pass 1 (reads the list's header back: for tests and
    /// reports).
    std::uint32_t lastLargeTriangles() const;
    /// GPU bytes held between runs.
    std::size_t bytes() const { return m_largeTriangles.size(); }

  private:
    std::uint32_t m_largeTriangleColumns;
    GlBuffer m_largeTriangles;
    std::uint32_t m_capacity = 0;
};

}  // namespace svogi
