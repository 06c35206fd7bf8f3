#pragma once
// Stage "mip_filter": the dense radiance volume's mips (docs/architecture.md, step 5).
// One compute pass per level l -> l + 1 (local size 4^3; a barrier between levels), down to
// 1x1x1.
//
// Rule (core/reference/volume_filter.hpp isotropicParent, docs/cone_model.md): each parent texel is
// what a ray along one of the 6 axis directions sees crossing it, averaged over the 6: the 12
// column pairs of its 2x2x2 children composited both ways in premultiplied RGBA
// (rgb = outgoing radiance * opacity, a = opacity), the 24 composites averaged. A one-voxel wall
// keeps the opacity 1 along its normal and its coverage across (0.29 at level 6, against the
// mean's 1/64); a region of one colour keeps its colour (empty children have no weight).
// The sum is taken in fp32 in a fixed order and rounded to fp16 once per level; the CPU reference
// is core/reference/volume_filter.hpp (downsampleVolume), which the tests compare every level with.
//
// Directional levels (anisotropic, Crassin et al. 2011 section 5.2), built when the option is on
// and the volume has them (DenseVolume::directional), timed as "mip_filter_directional": one
// pass per level and direction. Why: the isotropic mean dilutes a one-voxel-thick wall to
// 1/2^l opacity at level l, so the wide cones of diffuse indirect light see walls as nearly
// transparent, although every ray that crosses a wall is stopped by it. The value for
// direction +x is what a ray travelling along +x sees crossing the parent: for each of the 4
// (y, z) columns of its 2x2x2 children, the two children composited front to back, the -x one
// first, in premultiplied RGBA (c = c_front + (1 - a_front) c_back, a likewise), and the 4
// columns averaged; likewise for -x, +y, -y, +z, -z. A wall across the direction stays opaque
// and keeps its front side's colour; a wall along it keeps its coverage at level 1 but is
// over-estimated above (the column mean forgets where the opacity lies: a one-voxel wall
// parallel to the ray gives 1/2, 3/8, 0.30, 0.26 at levels 1-4 against a coverage of 2^-l), the
// price of Crassin et al.'s scheme for keeping walls across the cone opaque. Directional level 1
// (texture level 0) is built from the isotropic radiance level 0; level k + 1 of direction D
// from level k of D; with the volume's normal texture, level 1 weights each finest voxel's
// radiance by the side of its surface the direction meets (facingWeight). The CPU references
// are downsampleDirectional and downsampleDirectionalFacing (core/reference/volume_filter.hpp).
//
// Options (MipFilterOptions): lastLevel (-1: down to 1^3), also the last directional level
// (volume level numbering); anisotropic (true): build the directional levels.
//
// Inputs:  radiance level 0 RGBA16F (image, read), then each level l (image, read);
//          directional levels k (image, read).
// Outputs: radiance levels 1 .. last RGBA16F (image, write); directional levels for volume
//          levels 1 .. last, 6 textures, RGBA16F (image, write).

#include "core/grid/voxel_box.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/gpu_timer.hpp"
#include "gpu/platform/shader_program.hpp"
#include "gpu/platform/uniform_block.hpp"
#include "gpu/voxelize/dense_volume.hpp"

#include "shaders/shared/mip_filter_params.h"

#include <nlohmann/json.hpp>

#include <array>

namespace svogi {

struct MipFilterOptions {
    /// Last level to write; -1 for the whole chain down to 1x1x1. Levels beyond it are left as
    /// they are.
    int lastLevel = -1;
    /// Also build the 6 directional (anisotropic) levels when the volume has them; off, cone
    /// tracing samples the isotropic chain only (volumes must then be allocated without them,
    /// or the cone tracer would read stale directional levels).
    bool anisotropic = true;

    nlohmann::json toJson() const;
};

/// What one run filters (the stage plan's choice, frame by frame): the levels up to lastLevel
/// (-1: all; the options' lastLevel still caps it), and only the texels above `region`, the
/// level-0 voxels whose radiance changed (empty: all). Texels outside are left as they are, so
/// they must hold what a full run would write.
struct MipFilterScope {
    int lastLevel = -1;
    VoxelBox region;
};

class MipFilterStage {
  public:
    explicit MipFilterStage(const MipFilterOptions& options = {});

    /// Filters volume.radiance (timed as "mip_filter" when timer is not null), then, when
    /// options().anisotropic and the volume has them, the directional levels (timed as
    /// "mip_filter_directional").
    void run(DenseVolume& volume, GpuTimer* timer = nullptr, const MipFilterScope& scope = {});
    /// Filters any cubic 3D RGBA16F texture with a full mip chain, from level 0.
    void run(GlTexture& radiance, GpuTimer* timer = nullptr, const MipFilterScope& scope = {});
    /// Builds the 6 directional textures (RGBA16F, half the size of radiance, its levels minus
    /// one) from radiance level 0.
    /// `normals` (the volume's unit normal texture, RGBA16F, or null): the first directional
    /// level weights each finest voxel's radiance by the side a ray sees (facingWeight,
    /// core/reference/volume_filter.hpp); null leaves it out (the CPU reference
    /// downsampleDirectional).
    void runDirectional(const GlTexture& radiance, std::array<GlTexture, 6>& directional,
                        GpuTimer* timer = nullptr, const GlTexture* normals = nullptr,
                        const MipFilterScope& scope = {});

    const MipFilterOptions& options() const { return m_options; }

  private:
    /// The last volume level a run writes, for a chain of `levels` levels.
    int lastLevel(int levels, const MipFilterScope& scope) const;
    /// Sets the parameters for the parents of `sourceBox` (and the directional pass's
    /// `direction` and `facing`), dispatches `program` over them and returns their box.
    VoxelBox dispatchRegion(ShaderProgram& program, const VoxelBox& sourceBox, int direction,
                            bool facing);

    MipFilterOptions m_options;
    ShaderProgram m_program;
    ShaderProgram m_directionalProgram;
    UniformBlock<MipFilterParams> m_params;  // set before each dispatch
};

}  // namespace svogi
