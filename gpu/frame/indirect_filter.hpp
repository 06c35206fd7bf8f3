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
//
// With ConeTraceOptions::temporalHistory h > 0 the average is then accumulated over frames: a
// pixel's point is projected into the last frame's view, and where the last frame saw the same
// point (within one voxel) the gather becomes g + h (previous - g); elsewhere (a point that came
// into view, the first frame, a new image size) it starts from g. The history is kept per stage
// (two images, the last frame's positions and view-projection).
//
// Inputs:  ConeTraceStage's image and gather; the G-buffer (position, normal, base colour); the
//          camera; the last frame's accumulated gather and positions.
// Outputs: ConeTraceStage's image, completed; the accumulated gather for the next frame.

#include "gpu/frame/cone_trace.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/scene/camera_matrices.hpp"
#include "gpu/scene/gbuffer.hpp"

#include "shaders/shared/indirect_filter_params.h"

#include <glm/glm.hpp>

#include <cstddef>

namespace svogi {

class IndirectFilterStage {
  public:
    IndirectFilterStage();

    /// Filters `coneTrace`'s gather of the last run (made with options.interleavedCones, in
    /// mode gi, indirect or ao) into its image. `voxelSize` is the finest voxel edge, world
    /// units: the tolerance of the same-surface test.
    void run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
             ConeTraceStage& coneTrace, const CameraMatrices& camera, float voxelSize,
             GpuTimer* timer = nullptr);

    /// Whether a frame with these options has a gather to filter.
    static bool needed(const ConeTraceOptions& options);

    /// Forgets the accumulated history: the next frame starts afresh.
    void resetHistory() { m_historyValid = false; }

    /// GPU bytes held by the history (0 while temporal accumulation was never on).
    std::size_t bytes() const;

  private:
    void ensureHistory(int width, int height);

    ShaderProgram m_program;  // compiled on first use
    UniformBlock<IndirectFilterParams> m_params;
    GlTexture m_history[2];  // accumulated gather: [m_current] is the last frame's
    GlTexture m_previousPosition;
    glm::mat4 m_previousViewProjection{1.0f};
    int m_current = 0;
    bool m_historyValid = false;
    // The mode whose gather the history holds: another mode's gather is not this one's past
    // (an AO frame's gather between two gi frames, svogi render --aovs).
    ConeTraceMode m_historyMode = ConeTraceMode::Gi;
};

}  // namespace svogi
