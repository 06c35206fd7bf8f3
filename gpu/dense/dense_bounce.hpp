#pragma once
// Stage "voxel_bounce": more bounces of light in the voxels (Crassin et al. 2011, and step 10's
// option --bounces). After the injection and the filter, the voxels hold the direct light
// only. Each further bounce lets every occupied voxel (dense) or leaf (octree) gather the
// filtered radiance around it with the camera's diffuse cones, from its surface along its
// mean normal (shaders/include/diffuse_gather.glsl), and stores
//   radiance = direct + (albedo * gathered * opacity, 0)
// then filters again: with bounces B the voxels hold light that bounced up to B times, so the
// camera's diffuse cones add one more (the final gather), as a path tracer's max_depth B + 2.
// A closed room of albedo rho gains at most rho per bounce (tests/gpu/voxel_bounce_test.cpp),
// so no number of bounces runs away.
//
// Dense: the injected level 0 is kept in a copy (direct()); each bounce writes a second
// texture and copies it into the radiance's level 0, then the mip filter runs. Octree: the
// injection's leaf radiance is the direct light; each bounce writes leafValues(), which the
// octree's filter takes.
//
// Inputs:  the filtered volume; its static attributes (dense albedo and normal textures; the
//          leaves' albedo, normal and cells); the direct radiance (dense level 0; the
//          injection's leaf radiance); the cone options (count, aperture, tilt, offset, reach).
// Outputs: the volume's radiance with the bounced light, filtered.

#include "gpu/dense/mip_filter.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/volume/cone_options.hpp"
#include "gpu/volume/volume_sampling.hpp"
#include "gpu/voxelize/dense_volume.hpp"

namespace svogi {

/// The dense volume's part of stage "voxel_bounce" (the octree's: OctreeBounceStage).
class DenseBounceStage {
  public:
    DenseBounceStage();

    /// Adds bounces - 1 bounces to the dense volume, whose level 0 holds the injected light
    /// and whose levels `filter` has just filtered; filters again after each.
    void run(DenseVolume& volume, MipFilterStage& filter, const ConeTraceOptions& cone, int bounces,
             GpuTimer* timer = nullptr);

    /// GPU bytes held: the copies of level 0.
    std::size_t bytes() const { return m_direct.bytes() + m_bounced.bytes(); }

  private:
    ShaderProgram& program();

    ShaderProgram m_program;
    VolumeSamplingBlock m_sampling;
    VoxelBounceBlock m_params;
    GlTexture m_direct;   // the injected level 0
    GlTexture m_bounced;  // the next level 0
};

}  // namespace svogi
