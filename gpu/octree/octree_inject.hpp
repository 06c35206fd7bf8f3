#pragma once
// Stage "octree_inject": direct light into the octree's leaves (docs/octree.md; the sparse
// counterpart of InjectLightStage, gpu/dense/inject_light.hpp). One compute pass, one invocation
// per leaf slot (a 2-D dispatch, gpu/platform/dispatch.hpp); for every leaf with opacity > 0:
//
//   L = emission + albedo / pi * sum over lights of E * max(0, n.l) * visibility
//   radiance[leaf] = (L * opacity, opacity)   (premultiplied; empty leaves: 0)
//
// at the centre of the leaf's cell (OctreeCellsStage::tileCells()). The shading of one
// voxel (lights loop, shadow lookup with normal offset and bias, emission) is the dense pass's
// own code, shaders/include/voxel_lighting.glsl, included by both shaders, so the two paths
// agree up to the dense texture's RGBA16F rounding (here full floats).
//
// Radiance is kept apart from the static attributes (OctreeLeavesStage): a light that moves
// needs new shadow maps and a new run of this stage only, never a new voxelization or leaf pass.
//
// Options (InjectLightOptions, the dense stage's): normalOffsetVoxels (1, voxels),
// constantBiasTexels (1, shadow texels), slopeBiasTexels (1, shadow texels per unit of
// tan(theta)), shadows (true).
//
// Inputs:  the OctreeLeavesStage (albedo, normal, emission per leaf slot), the
//          OctreeCellsStage (cell of every node), the OctreeBuildStage they came from, the
//          VoxelGridMap of the fragment list, the lights (GpuLight) and their shadow maps
//          (ShadowMapStage::bindForSampling()).
// Outputs: radiance(): per leaf slot (leaf node index - OctreeLeavesStage::firstLeafNode(),
//          leafCount() entries) premultiplied outgoing radiance (W m^-2 sr^-1) and opacity as
//          4 fp16 halves (SVOGI_LEAF_RADIANCE_BYTES, core/reference/packed_attributes.hpp),
//          the `leafValues` input of OctreeFilterStage.

#include "core/grid/voxel_box.hpp"
#include "core/grid/voxel_grid_map.hpp"
#include "gpu/octree/octree_build.hpp"
#include "gpu/octree/octree_cells.hpp"
#include "gpu/octree/octree_leaves.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/volume/voxel_lighting.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <span>

namespace svogi {

class OctreeInjectStage {
  public:
    explicit OctreeInjectStage(const InjectLightOptions& options = {});

    /// `region` (leaf-level voxels; empty: all): only the leaves whose cell lies in it are
    /// written, the others keep the last run's radiance (a moved light, docs/stage_plan.md).
    /// Writes radiance(): per leaf slot (leaf node - first leaf node) the premultiplied
    /// (L * opacity, opacity), L = emission + albedo / pi * sum(E max(0, n.l) visibility) — the
    /// dense injection's formula at the leaf's voxel centre; empty leaves 0. Timed "octree_inject".
    void run(const OctreeBuildStage& octree, const OctreeCellsStage& cells,
             const OctreeLeavesStage& leaves, const VoxelGridMap& grid,
             const ShadowMapStage& shadows, GpuTimer* timer = nullptr, const VoxelBox& region = {});
    /// The same with explicit lights and optional shadow maps (no lights: emission only; pass
    /// std::span<const GpuLight>(), a bare {} is ambiguous with the overload above).
    void run(const OctreeBuildStage& octree, const OctreeCellsStage& cells,
             const OctreeLeavesStage& leaves, const VoxelGridMap& grid,
             std::span<const GpuLight> lights, const ShadowMapStage* shadows,
             GpuTimer* timer = nullptr, const VoxelBox& region = {});

    const InjectLightOptions& options() const { return m_options; }
    /// 4 fp16 halves per leaf slot of the last run (packLeafRadiance).
    const GlBuffer& radiance() const { return m_radiance; }
    /// Leaf slots of the last run.
    std::uint32_t leafCount() const { return m_leafCount; }
    /// GPU bytes held: radiance and the light buffer.
    std::size_t bytes() const { return m_radiance.size() + m_lighting.bytes(); }
    /// {stage, options, leaves, bytes}.
    nlohmann::json toJson() const;

  private:
    ShaderProgram& program(bool withEmission);

    InjectLightOptions m_options;
    ShaderProgram m_programs[2];  // without, with emission
    VoxelLightingBuffers m_lighting{"octree_inject"};
    GlBuffer m_radiance;
    std::uint32_t m_leafCount = 0;
};

}  // namespace svogi
