#pragma once
// Stage "cone_trace": deferred shading of every G-buffer pixel by voxel cone tracing
// (Crassin et al. 2011), over any volume that implements the sampling interface of
// shaders/include/cone_tracing.glsl: the dense volume (one program compiled with
// SVOGI_VOLUME_DENSE) and the sparse voxel octree (another, with SVOGI_VOLUME_OCTREE: isotropic
// bricks, shaders/include/octree_volume_sampling.glsl).
//
// Per pixel (shaders/cone_trace.comp.glsl):
// - direct light from each light, times a soft-shadow cone towards it whose full aperture is
//   2 asin(radius / distance) (at least minShadowApertureDeg), so a larger or nearer sphere
//   light gives a softer shadow; Lambert plus, when a material is glossy, a normalised
//   Blinn-Phong lobe with Schlick Fresnel;
// - indirect diffuse from `diffuseCones` cones of full aperture diffuseApertureDeg: one along
//   the normal and the others tilted by diffuseTiltDeg at even azimuths, weighted by the
//   cosine of their tilt and normalised (a cosine-weighted quadrature of the hemisphere: a
//   uniform incident radiance L gives irradiance exactly pi L); outgoing = albedo * sum(w L);
// - ambient occlusion from the same cones: 1 - sum(w occlusion), each sample's opacity
//   weighted by 1 / (1 + t / aoDistance);
// - glossy specular from one cone along the reflected view direction, aperture
//   max(minSpecularApertureDeg, pi/2 roughness^2), times Schlick Fresnel;
// - emission from the material.
// Each cone sample sits at mip level log2(D / h), D = max(h, min(d, z / (1.5 |n|_1))), where
// d = 2 t tan(aperture / 2) is the cone's footprint and z the sample's height above the
// surface, so that no sample reads the receiving surface's own voxels (cone_tracing.glsl,
// docs/cone_model.md); cones start coneOffset (shadow cones: shadowConeOffset) voxels of the
// surface's layer along the normal and stop at maxDistance (a fraction of the volume's
// extent) or when opaque.
//
// Inputs:  G-buffer (position, normal, base colour, emission); the volume's premultiplied
//          radiance (the dense mip chain, or the octree's node pool and brick pool); the light
//          buffer (GpuLight, shaders/shared/light_types.h); the camera.
// Outputs: RGBA32F image of linear radiance, width x height.

#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/camera_block.hpp"
#include "gpu/scene/camera_matrices.hpp"
#include "gpu/scene/gbuffer.hpp"
#include "gpu/scene/shadow_map.hpp"
#include "gpu/volume/cone_options.hpp"
#include "gpu/volume/frame_volume.hpp"
#include "gpu/volume/volume_sampling.hpp"

#include "shaders/shared/cone_trace_params.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace svogi {

class ConeTraceStage {
  public:
    ConeTraceStage(int width, int height);

    /// Shades the G-buffer with `volume` (bound through FrameVolume::bindForSampling).
    /// `lights` holds lightCount GpuLight records; `shadowMaps` made them (null when lightCount
    /// is 0 or the mode shades no shadow). Throws svogi::Error when the volume cannot be sampled
    /// and the mode reads voxels.
    void run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
             const FrameVolume& volume, const GlBuffer& lights, int lightCount,
             const ShadowMapStage* shadowMaps, const CameraMatrices& camera,
             GpuTimer* timer = nullptr);

    /// Shades a frame whose options read no voxel (RenderPipeline's plan: the terms that need
    /// cones are off, no shadow cones, not the voxel view) with `volume`'s program over its
    /// grid, without any of its structures allocated or bound. Throws svogi::Error for options
    /// that would read voxels.
    void runWithoutVoxels(const FrameVolume& volume, const ConeTraceOptions& options,
                          const GBufferStage& gbuffer, const GlBuffer& lights, int lightCount,
                          const ShadowMapStage* shadowMaps, const CameraMatrices& camera,
                          GpuTimer* timer = nullptr);

    /// The shaded image (RGBA32F).
    const GlTexture& output() const { return m_output; }
    /// The diffuse gather of an interleaved run (RGBA32F: mean incident radiance, occlusion),
    /// which IndirectFilterStage adds to output().
    const GlTexture& gather() const { return m_gather; }
    /// Reallocates the output image for a new size (the programs are kept).
    void resize(int width, int height);

    /// Samples taken and skipped by the cones of the last run, when it counted them
    /// (ConeTraceOptions::countSamples; a read-back), else {0, 0}.
    struct SampleCounts {
        std::uint64_t taken = 0;
        std::uint64_t skipped = 0;
    };
    SampleCounts sampleCounts() const;

  private:
    /// Sets the parameters both programs share (options, camera, grid of `grid` with `levels`
    /// mip levels: the uniform blocks ConeTraceParams and CameraParams) and binds the
    /// lights and the G-buffer; returns the march's members of the sampling block, which the
    /// caller completes with the volume's (FrameVolume::bindForSampling) and sets.
    VolumeSamplingParams setCommon(const ConeTraceOptions& options, const GBufferStage& gbuffer,
                                   const VoxelGridMap& grid, int levels, const GlBuffer& lights,
                                   int lightCount, const ShadowMapStage* shadowMaps,
                                   const CameraMatrices& camera);
    /// Dispatches one invocation per pixel, with the barriers around it, then releases the
    /// shadow maps' depth sampling.
    void dispatch(const ShaderProgram& program, const GBufferStage& gbuffer, bool countSamples);

    GlTexture m_output;
    GlTexture m_gather;
    GlBuffer m_sampleCounts;
    UniformBlock<ConeTraceParams> m_params;
    VolumeSamplingBlock m_sampling;
    CameraBlock m_camera;
    bool m_counted = false;
    ShaderProgram& program(const FrameVolume& volume);

    std::map<std::string, ShaderProgram> m_programs;  // by volume, compiled on first use
};

}  // namespace svogi
