#pragma once
// Why a stage of a frame was left out (docs/stage_plan.md): a cause and the settings its words
// name. The plan (gpu/frame/frame_plan.hpp) and the volumes decide with these values and never
// with words; describe() writes the words, for the report, `svogi render` and the viewer's panel.

#include "gpu/volume/cone_options.hpp"

#include <cstdint>
#include <string>

namespace svogi {

enum class SkipCause : std::uint8_t {
    None,                 ///< the stage ran, or no reason is known
    NoVoxelRead,          ///< the mode (and the direct light's shadows) read no voxel
    ModeOmits,            ///< the mode does not show the stage's term
    NothingMoved,         ///< no geometry moved since the last voxelization
    NoLightMoved,         ///< the radiance or the shadow maps are current
    OpacityNeedsNoLight,  ///< injection: mode ao reads only opacity, which no light changes
    OpacityOnly,          ///< bounce: mode ao reads only opacity
    NoLightDiffers,       ///< a relight found every light as injected
    LightsReachNoVoxel,   ///< the lights that changed reach no voxel
    RadianceUnchanged,    ///< nothing to filter or bounce again
    OneBounce,            ///< bounces 1: the voxels hold the direct light
    NoLights,             ///< the scene has no lights
    ShadowsNotRead,       ///< nothing reads the lights' shadows (the flags say what reads instead)
    ShadowsOff,           ///< shadows none
    ShadowsElsewhere,     ///< the direct light's shadows come from another source (`shadows`)
    PhongUnshadowed,      ///< mode phong is unshadowed
    NoGlossyMaterial,     ///< every roughness 1 and metallic 0
    DisabledByOption,     ///< the option turns the term off
    NoEmissiveMaterial,
    NoVoxelEmits,         ///< memory: no material of the voxels emits
    VoxelsRayMarch,       ///< mode voxels ray-marches the volume: no G-buffer
    NoDiffuseCones,       ///< no diffuse cones are traced: nothing to filter
    InterleavedConesOff,  ///< the gather is not interleaved: nothing to filter
    NoDiffuseGather,      ///< the mode gathers no diffuse light
};

/// A cause and what its words name. `mode` and `shadows` are the frame's; the flags are read by
/// ShadowsNotRead only (what the frame reads of the lights instead of their shadows).
struct SkipReason {
    SkipCause cause = SkipCause::None;
    ConeTraceMode mode = ConeTraceMode::Gi;
    DirectShadows shadows = DirectShadows::ShadowMaps;
    bool directShown = false;
    bool voxelsRead = false;
    bool radianceRead = false;

    SkipReason() = default;
    // Implicit on purpose: a cause that names no setting reads as itself.
    SkipReason(SkipCause c) : cause(c) {}  // NOLINT(google-explicit-constructor)
    SkipReason(SkipCause c, const ConeTraceOptions& cone)
        : cause(c), mode(cone.mode), shadows(cone.directShadows) {}

    bool empty() const { return cause == SkipCause::None; }
    bool operator==(const SkipReason&) const = default;
};

/// The words of the report: "no light moved", "mode phong reads no voxel", ...; empty for None.
std::string describe(const SkipReason& reason);

}  // namespace svogi
