#pragma once
// The cone model's settings (docs/cone_model.md): what the camera's cone trace shows and how its
// cones are shaped, marched and filtered. The voxels' own gather (more bounces) reads the same
// diffuse cones, so the settings sit below both the volumes and the frame.

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace svogi {

/// What the cone tracer writes: the full solution or one of its terms, or the comparison views
/// (local Phong without voxels: seed figure 11; the voxels themselves: seed figure 12).
enum class ConeTraceMode { Gi, Direct, Indirect, Specular, Ao, Phong, Voxels };
const char* toString(ConeTraceMode mode);
/// "gi", "direct", ...; throws svogi::Error for an unknown name.
ConeTraceMode parseConeTraceMode(const std::string& name);

/// Where the direct light's visibility comes from: the lights' shadow maps (percentage-closer
/// soft shadows for sphere lights, shaders/include/soft_shadow.glsl), a cone traced through the
/// voxels towards each light (cone_tracing.glsl traceVisibility), or nowhere (unshadowed).
enum class DirectShadows { ShadowMaps, Cones, None };
const char* toString(DirectShadows shadows);
/// "maps", "cones" or "none"; throws svogi::Error for another name.
DirectShadows parseDirectShadows(const std::string& name);

/// The temporal history of a sequence of frames in the command-line tools (render, bench
/// --dynamic): the smallest h that meets issue 26's motion targets on the bench's motion rows
/// (the Cornell box's short block in 1/8-voxel steps, octree 64^3: path ratio 1.06 <= 1.2,
/// 99th-percentile step 0.99% <= 1%; docs/cone_model.md section 7), at a lag of
/// 1 / (1 - h) = 12.5 frames. A single frame has no history, so it is unchanged.
inline constexpr float kSequenceTemporalHistory = 0.92f;

struct ConeTraceOptions {
    ConeTraceMode mode = ConeTraceMode::Gi;
    int diffuseCones = 6;              ///< count, >= 1
    float diffuseApertureDeg = 60.0f;  ///< full cone angle, degrees
    float diffuseTiltDeg = 60.0f;      ///< angle of the outer cones from the normal
    /// Start offset along the normal of the diffuse, specular and AO cones, in finest voxels of
    /// the surface's voxel layer (times |n|_1 along n; cone_tracing.glsl): 1.5 keeps even
    /// level 0 from reading the surface's own voxels.
    float coneOffsetVoxels = 1.5f;
    float shadowConeOffsetVoxels = 1.5f;  ///< the same for the shadow cones
    DirectShadows directShadows = DirectShadows::ShadowMaps;
    /// Shadow-map lookups of the camera view (DirectShadows::ShadowMaps): the lookup point moves
    /// this many shadow texels along the normal, and each comparison is biased by the constant
    /// and slope-scaled texels (tan capped at InjectLightStage::kMaxSlope), as the injection's.
    float shadowNormalOffsetTexels = 1.0f;
    float shadowConstantBiasTexels = 1.0f;
    float shadowSlopeBiasTexels = 1.0f;
    float maxDistance = 1.0f;  ///< fraction of the volume's extent
    float aoDistance = 0.15f;  ///< fraction of the volume's extent
    float stepFactor = 0.5f;   ///< sample spacing in texel layers (cone_tracing.glsl)
    /// The step factors validate() accepts (the viewer's slider spans them). The lower bound
    /// keeps a cone's march finite: 1e-30 passed "> 0" and would never end (100 samples per
    /// texel layer, the stability suite's smallest case, is far past where the image stops
    /// changing).
    static constexpr float kMinStepFactor = 0.01f;
    static constexpr float kMaxStepFactor = 1.0f;
    float minShadowApertureDeg = 1.0f;  ///< a point light still gets a thin cone
    float minSpecularApertureDeg = 2.0f;
    int voxelLevel = 0;    ///< mip level shown by mode voxels
    bool specular = true;  ///< the specular cone (skipped when no glossy material)
    bool emission = true;  ///< material emission (skipped when none is emissive)
    /// The terms traced: RenderPipeline's stage plan turns off those the mode does not show
    /// (frame_needs.hpp), so that no cone is traced for them; all on, every mode's image is the
    /// same.
    struct Terms {
        bool direct = true;        ///< direct light with its shadow cones or map lookups
        bool diffuse = true;       ///< the indirect diffuse and AO cones
        bool specularCone = true;  ///< the specular cone
    } terms;
    /// Interleaved cones (docs/cone_model.md): each pixel of a 4x4 tile turns its diffuse cone
    /// set about the normal by its own sixteenth of the azimuth spacing, and
    /// IndirectFilterStage averages the gather over the tile on the pixel's own surface, so a
    /// flat region gets 16 times the cone directions instead of the blocks that one shared set
    /// leaves. Off: every pixel traces the same set and the tracer adds its gather itself.
    bool interleavedCones = true;
    /// Temporal accumulation of the filtered gather (IndirectFilterStage, docs/cone_model.md
    /// section 7): each frame's gather is g + h (previous - g), with `previous` the last
    /// frame's accumulated gather at the same surface point (reprojected; a point not seen
    /// there starts afresh), so light that switches with the voxels as an object moves changes
    /// gradually, with a lag of about 1 / (1 - h) frames. 0 (the default of the library): off,
    /// every frame stands alone; `svogi render` and `svogi bench --dynamic` default to
    /// kSequenceTemporalHistory.
    float temporalHistory = 0.0f;
    /// Skip the samples of empty octree regions (bit-identical; cone_tracing.glsl).
    bool emptySpaceSkipping = true;
    /// Count the samples taken and skipped (ConeTraceStage::sampleCounts(); costs atomics).
    bool countSamples = false;
    glm::vec3 background{0.0f};  ///< radiance where no surface is seen

    /// Throws svogi::Error naming the option for a value out of range.
    void validate() const;
    nlohmann::json toJson() const;
};

}  // namespace svogi
