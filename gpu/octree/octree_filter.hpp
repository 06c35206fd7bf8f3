#pragma once
// Stage "octree_filter": bottom-up node values and the brick pool (docs/octree.md, "Bricks and
// filtering"; CPU reference core/reference/cpu_octree_bricks.hpp). The layout is Crassin and
// Green's: a brick per node with children, none for the finest voxels or for empty nodes.
//  1. node values (octree_node_values.comp.glsl, one dispatch per level, from the level above
//     the leaves up, the isotropic and the 6 directional values together): a node with children
//     takes the mean of its 8 children's values (the leaves' are the input; an empty node is 0), so
//     level l's values equal the dense mip chain's texels of the same cells. Stored per child tile:
//     the value of the node whose child tile is t is nodeValues()[t].
//  2. bricks (octree_bricks.comp.glsl, one dispatch per level, all 7 bricks of a node together,
//     so its neighbour descents are made once): every node with a brick pointer
//     (OctreeCellsStage::nodeBricks(): the nodes whose window below holds anything, empty
//     nodes just below geometry included) writes a 3x3x3 brick of its child level's cells
//     2 cell + (0..2)^3 (its own 8 children and the first children of its upper neighbours), so the
//     brick's texel centres lie on the child level's cell centres and hardware trilinear filtering
//     inside it equals the dense child level's trilinear function (sampled with a half-child-cell
//     shift, octree_volume_sampling.glsl). Brick 0 belongs to the root's virtual parent: the root's
//     value at texel 0 (the coarsest level). Texels are copies: bit-identical borders.
//     The finest level (mip 0) lives in the bricks of the nodes above the leaves, so a finest
//     voxel costs 27/8 texels in an occupied tile rather than a brick of its own.
// Anisotropic (OctreeFilterOptions::anisotropic, Crassin et al. 2011 section 5.2): every node
// with children also gets 6 directional values (+x, -x, +y, -y, +z, -z: what a ray travelling
// that way sees crossing it), filtered by the dense directional mips' rule from the isotropic
// leaves one level up and from the children's own directional values above, and the nodes up to
// L - 3 get 6 directional bricks of their children's directional values in a second pool. So
// wherever a node exists its directional bricks equal the dense anisotropic levels as its
// isotropic bricks equal the dense isotropic ones. Leaves stay isotropic, as the dense volume's
// finest level is.
// The level ranges are the build's (already read back): no read-back here.
//
// Options (OctreeFilterOptions):
// | key                 | default | unit  | meaning                                       |
// |---------------------|---------|-------|-----------------------------------------------|
// | memory_budget_bytes | 1 GiB   | bytes | most bytes of node values and the brick pools |
// | anisotropic         | false   | -     | also the 6 directional values and bricks      |
// | brick_format        | rgba16f | -     | the pools' texel format (BrickFormat)         |
// | keep_values         | false   | -     | keep the node and directional values          |
//
// Inputs:  the OctreeBuildStage; the OctreeCellsStage run on it (node cells, brick
//          pointers and counts);
//          leafValues: per leaf slot (leaf node - first leaf node) premultiplied RGBA as 4 fp16
//          halves (SVOGI_LEAF_RADIANCE_BYTES, packLeafRadiance),
//          (rgb * a, a); tests use the leaves' albedo, light injection writes radiance.
// Outputs: brickPool(): a BrickPool (gpu/octree/brick_pool.hpp) of the options' brick format,
//          B = bricksPerAxis() bricks per axis (the smallest with B^3 >= the brick count);
//          brick p (a node's pointer) at texel 3 (p % B, (p / B) % B, p / B^2); unwritten
//          texels are 0.
//          Anisotropic only: directionalPool(): brick d * directionalStride() + p for the
//          pointers p < directionalStride() (those of the levels <= L - 3), the same format and
//          texel layout, directionalBricksPerAxis() per axis.
// Scratch, freed at the end of the run unless keepValues (nothing but the bricks pass reads
//          them, so a relight keeps only the pools between runs):
//          nodeValues(): vec4 per tile t (tiles()), the value of the node whose child tile is t
//          (entry 0 unused);
//          directionalValues() (anisotropic): vec4 at d * tiles() + t for direction d.

#include "gpu/octree/brick_pool.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_cells.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"

#include "shaders/shared/octree_filter_params.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

namespace svogi {

struct OctreeFilterOptions {
    /// Most bytes the node values and the brick pool may take.
    std::size_t memoryBudgetBytes = std::size_t(1) << 30;
    /// Also the 6 directional values and bricks of every interior node.
    bool anisotropic = false;
    /// The texel format of both brick pools.
    BrickFormat brickFormat = BrickFormat::Rgba16f;
    /// Keep the node and directional values after the run (tests; scratch otherwise).
    bool keepValues = false;

    nlohmann::json toJson() const;
};

class OctreeFilterStage {
  public:
    /// Image units of the brick pools.
    static constexpr unsigned kBrickPoolUnit = 0;
    static constexpr unsigned kDirectionalPoolUnit = 1;
    /// The compact format's opacity textures.
    static constexpr unsigned kBrickOpacityUnit = 2;
    static constexpr unsigned kDirectionalOpacityUnit = 3;

    explicit OctreeFilterStage(const OctreeFilterOptions& options = {});

    /// Filters `leafValues` up the octree and writes the brick of every node with children
    /// (timed as "octree_filter"). `leafNormals` (the leaves' packed normals, or null): the
    /// first directional level weights each leaf's radiance by the side a ray sees
    /// (facingWeight, core/reference/volume_filter.hpp); null leaves it out. Throws svogi::Error
    /// for bad arguments or a pool over the budget or GL_MAX_3D_TEXTURE_SIZE.
    void run(const OctreeBuildStage& octree, const OctreeCellsStage& cells,
             const GlBuffer& leafValues, GpuTimer* timer = nullptr,
             const GlBuffer* leafNormals = nullptr);

    const OctreeFilterOptions& options() const { return m_options; }
    const GlBuffer& nodeValues() const { return m_nodeValues; }
    const BrickPool& brickPool() const { return m_brickPool; }
    BrickFormat brickFormat() const { return m_options.brickFormat; }
    /// B: bricks per axis of the pool.
    std::uint32_t bricksPerAxis() const { return m_bricksPerAxis; }
    bool anisotropic() const { return m_options.anisotropic; }
    /// Tiles of the octree filtered last: the value arrays' stride, and bricks in brickPool().
    std::uint32_t tiles() const { return m_tiles; }
    /// Directional bricks per direction (0 when isotropic): those of the levels <= L - 3.
    std::uint32_t directionalStride() const { return m_directionalStride; }
    const GlBuffer& directionalValues() const { return m_directionalValues; }
    const BrickPool& directionalPool() const { return m_directionalPool; }
    std::uint32_t directionalBricksPerAxis() const { return m_directionalBricksPerAxis; }
    std::size_t bytes() const {
        return m_nodeValues.size() + m_brickPool.bytes() +
               (m_options.anisotropic ? m_directionalValues.size() + m_directionalPool.bytes() : 0);
    }
    /// Most bytes the last run held at once: the pools and the values it freed after.
    std::size_t peakBytes() const { return m_peakBytes; }
    /// {stage, options, bricks_per_axis, bytes}.
    nlohmann::json toJson() const;

  private:
    OctreeFilterOptions m_options;
    ShaderProgram m_values[2];  // [directional]; the directional ones only when anisotropic
    ShaderProgram m_bricks[2];
    UniformBlock<OctreeFilterParams> m_params;  // set before each level's dispatch
    GlBuffer m_nodeValues;
    BrickPool m_brickPool;
    std::uint32_t m_bricksPerAxis = 0;
    std::uint32_t m_tiles = 0;
    std::uint32_t m_directionalStride = 0;
    GlBuffer m_directionalValues;  // a 16-byte placeholder when isotropic (the shaders bind it)
    BrickPool m_directionalPool;
    std::uint32_t m_directionalBricksPerAxis = 0;
    std::size_t m_peakBytes = 0;
};

}  // namespace svogi
