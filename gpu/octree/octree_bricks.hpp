#pragma once
// Stage "octree_filter": bottom-up node values and the brick pool (docs/octree.md, "Leaves,
// neighbour links, bricks and filtering"; CPU reference core/cpu_octree_bricks.hpp).
//  1. node values (octree_node_values.comp.glsl, one dispatch per level, leaves first): a leaf
//     node takes its input value; an interior node the mean of its 8 children (an absent child
//     is 0), so level l's values equal the dense mip chain's texels of the same cells;
//  2. bricks (octree_bricks.comp.glsl, one dispatch per level): every node writes a 3x3x3 brick
//     of the level's trilinear interpolation at cell + (i, j, k) / 2 (means of 1, 2, 4 or 8
//     same-level cells, found through the neighbour links and, for diagonal cells, by descent),
//     so trilinear filtering inside a brick equals the dense level's and shared borders of
//     adjacent bricks are bit-identical by construction.
// Anisotropic (OctreeFilterOptions::anisotropic, Crassin et al. 2011 section 5.2): every
// interior node also gets 6 directional values (+x, -x, +y, -y, +z, -z: what a ray travelling
// that way sees crossing it), filtered by the dense directional mips' rule from the isotropic
// leaves one level up and from the children's own directional values above, and 6 directional
// bricks of them in a second pool. So wherever a node exists its directional bricks equal the
// dense anisotropic levels as its isotropic bricks equal the dense isotropic ones. Leaves stay
// isotropic, as the dense volume's finest level is.
// The level ranges are the build's (already read back): no read-back here.
//
// Options (OctreeFilterOptions):
// | key                 | default | unit  | meaning                                       |
// |---------------------|---------|-------|-----------------------------------------------|
// | memory_budget_bytes | 1 GiB   | bytes | most bytes of node values and the brick pools |
// | anisotropic         | false   | -     | also the 6 directional values and bricks      |
//
// Inputs:  the OctreeBuildStage; the OctreeNeighboursStage run on it (cells, links);
//          leafValues: vec4 per leaf slot (leaf node - first leaf node), premultiplied RGBA
//          (rgb * a, a); tests use the leaves' albedo, light injection will write radiance.
// Outputs: nodeValues(): vec4 per node (tileCount() * 8; nodes 1..7 of tile 0 hold 0);
//          brickPool(): RGBA16F GL_TEXTURE_3D of 3B per axis (B = bricksPerAxis(), the
//          smallest with B^3 >= node count), linear filtering; the brick of node n at texel
//          3 (n % B, (n / B) % B, n / B^2); texels of unused nodes are 0.
//          Anisotropic only: directionalValues(): vec4 per direction d and interior node n
//          (n < interiorNodes(), the nodes above the leaf level) at d * interiorNodes() + n;
//          directionalPool(): the same layout as brickPool() for brick d * interiorNodes() + n,
//          directionalBricksPerAxis() per axis.

#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_neighbours.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

namespace svogi {

struct OctreeFilterOptions {
    /// Most bytes the node values and the brick pool may take.
    std::size_t memoryBudgetBytes = std::size_t(1) << 30;
    /// Also the 6 directional values and bricks of every interior node.
    bool anisotropic = false;

    nlohmann::json toJson() const;
};

class OctreeFilterStage {
  public:
    /// SSBO bindings (the node pool 5, info 6, node cells 11 and links 12 are the other
    /// stages').
    static constexpr unsigned kLeafValueBinding = 13;
    static constexpr unsigned kNodeValueBinding = 14;
    static constexpr unsigned kDirectionalValueBinding = 15;
    /// Image unit of the brick pool.
    static constexpr unsigned kBrickPoolUnit = 0;

    explicit OctreeFilterStage(const OctreeFilterOptions& options = {});

    /// Filters `leafValues` up the octree and writes every node's brick (timed as
    /// "octree_filter"). Throws svogi::Error for bad arguments or a pool over the budget or
    /// GL_MAX_3D_TEXTURE_SIZE.
    void run(const OctreeBuildStage& octree, const OctreeNeighboursStage& neighbours,
             const GlBuffer& leafValues, GpuTimer* timer = nullptr);

    const OctreeFilterOptions& options() const { return m_options; }
    const GlBuffer& nodeValues() const { return m_nodeValues; }
    const GlTexture& brickPool() const { return m_brickPool; }
    /// B: bricks per axis of the pool.
    std::uint32_t bricksPerAxis() const { return m_bricksPerAxis; }
    bool anisotropic() const { return m_options.anisotropic; }
    /// Nodes above the leaf level (anisotropic: the directional arrays' stride).
    std::uint32_t interiorNodes() const { return m_interiorNodes; }
    const GlBuffer& directionalValues() const { return m_directionalValues; }
    const GlTexture& directionalPool() const { return m_directionalPool; }
    std::uint32_t directionalBricksPerAxis() const { return m_directionalBricksPerAxis; }
    std::size_t bytes() const {
        return m_nodeValues.size() + m_brickPool.bytes() +
               (m_options.anisotropic ? m_directionalValues.size() + m_directionalPool.bytes() : 0);
    }
    /// {stage, options, bricks_per_axis, bytes}.
    nlohmann::json toJson() const;

  private:
    OctreeFilterOptions m_options;
    ShaderProgram m_values;
    ShaderProgram m_bricks;
    GlBuffer m_nodeValues;
    GlTexture m_brickPool;
    std::uint32_t m_bricksPerAxis = 0;
    std::uint32_t m_interiorNodes = 0;
    GlBuffer m_directionalValues;  // a 16-byte placeholder when isotropic (the shaders bind it)
    GlTexture m_directionalPool;
    std::uint32_t m_directionalBricksPerAxis = 0;
};

}  // namespace svogi
