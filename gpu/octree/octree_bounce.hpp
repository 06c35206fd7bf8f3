#pragma once
// The octree's part of stage "voxel_bounce" (more bounces of light in the voxels; the rule is in
// gpu/dense/dense_bounce.hpp): the injection's leaf radiance is the direct light; each bounce
// lets every leaf gather the filtered light around it and writes leafValues(), which the
// octree's filter takes.

#include "gpu/octree/octree_volume.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/volume/cone_options.hpp"
#include "gpu/volume/volume_sampling.hpp"

namespace svogi {

class OctreeBounceStage {
  public:
    OctreeBounceStage();

    /// Adds bounces - 1 bounces to the octree: `direct` is the injection's leaf radiance, just
    /// filtered; filters again after each.
    void run(OctreeVolume& volume, const GlBuffer& direct, const ConeTraceOptions& cone,
             int bounces, GpuTimer* timer = nullptr);

    /// GPU bytes held: the leaf values.
    std::size_t bytes() const { return m_leafValues.size(); }

  private:
    ShaderProgram& program();

    ShaderProgram m_program;
    VolumeSamplingBlock m_sampling;
    VoxelBounceBlock m_params;
    GlBuffer m_leafValues;  // 4 fp16 halves per leaf slot (packLeafRadiance)
};

}  // namespace svogi
