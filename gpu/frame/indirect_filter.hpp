#pragma once
// Stage "indirect_filter": the geometry-aware filter of the interleaved diffuse gather
// (docs/cone_model.md, "Interleaved cones and the gather filter").
//
// With ConeTraceOptions::interleavedCones each pixel of a 4x4 tile turns its diffuse cone set
// about the normal by its own sixteenth of the azimuth spacing (a Bayer order), and the cone
// tracer writes the gathered light (the cosine-weighted mean incident radiance, before the
// albedo, and the occlusion) to ConeTraceStage::gather() instead of adding it to the image.
// This stage averages the gather over a 4x4 window, so that a flat region receives every one
// of the 16 cone sets in equal parts (weights 1/2, 1, 1, 1, 1/2 over 5 pixels per axis, whose
// residues modulo 4 each add up to 1), keeps only the neighbours that lie on the pixel's own
// surface (normal within about 20 degrees, within one voxel of its tangent plane), and adds the
// pixel's own diffuse colour times the average to the image in place (mode gi), writes it alone
// (mode indirect) or writes 1 - the occlusion (mode ao).
//
// Inputs:  ConeTraceStage's image and gather; the G-buffer (position, normal, base colour).
// Outputs: ConeTraceStage's image, completed.

#include "gpu/frame/cone_trace.hpp"
#include "gpu/frame/gbuffer.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"

namespace svogi {

class IndirectFilterStage {
  public:
    /// Filters `coneTrace`'s gather of the last run (made with options.interleavedCones, in
    /// mode gi, indirect or ao) into its image. `voxelSize` is the finest voxel edge, world
    /// units: the tolerance of the same-surface test.
    void run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
             ConeTraceStage& coneTrace, float voxelSize, GpuTimer* timer = nullptr);

    /// Whether a frame with these options has a gather to filter.
    static bool needed(const ConeTraceOptions& options);

  private:
    ShaderProgram m_program;  // compiled on first use
};

}  // namespace svogi
