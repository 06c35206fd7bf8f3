#include "gpu/volume/skip_reason.hpp"

#include "core/setting_names.hpp"

#include <fmt/format.h>

namespace svogi {

namespace {

std::string shadowsNotRead(const SkipReason& r) {
    const std::string direct = !r.directShown ? "is not shown"
                               : r.mode == ConeTraceMode::Phong
                                   ? "is local Phong, unshadowed"
                                   : fmt::format("has shadows {}", toString(r.shadows));
    const char* voxels = !r.voxelsRead     ? "are not read"
                         : !r.radianceRead ? "need only opacity"
                                           : "are lit without shadows";
    return fmt::format("no light's shadows are read: the direct light {}, and the voxels {}",
                       direct, voxels);
}

}  // namespace

std::string describe(const SkipReason& r) {
    switch (r.cause) {
        case SkipCause::None:
            return {};
        case SkipCause::NoVoxelRead:
            if (r.mode == ConeTraceMode::Phong)
                return "mode phong reads no voxel";
            return fmt::format("mode {} with shadows {} reads no voxel", toString(r.mode),
                               toString(r.shadows));
        case SkipCause::ModeOmits:
            return fmt::format("mode {} does not show it", toString(r.mode));
        case SkipCause::NothingMoved:
            return "nothing moved since the last voxelization";
        case SkipCause::NoLightMoved:
            return "no light moved";
        case SkipCause::OpacityNeedsNoLight:
            return "mode ao reads only opacity, which no light changes";
        case SkipCause::OpacityOnly:
            return "mode ao reads only opacity";
        case SkipCause::NoLightDiffers:
            return "no light differs from the injected ones";
        case SkipCause::LightsReachNoVoxel:
            return "the lights that changed reach no voxel";
        case SkipCause::RadianceUnchanged:
            return "the radiance did not change";
        case SkipCause::OneBounce:
            return fmt::format("one bounce: the voxels hold the direct light ({})",
                               settingName("bounces", "1"));
        case SkipCause::NoLights:
            return "the scene has no lights";
        case SkipCause::ShadowsNotRead:
            return shadowsNotRead(r);
        case SkipCause::ShadowsOff:
            return fmt::format("shadows are off ({})", settingName("shadows", "none"));
        case SkipCause::ShadowsElsewhere:
            return fmt::format("the shadows come from {} ({})",
                               r.shadows == DirectShadows::Cones ? "cones" : "the shadow maps",
                               settingName("shadows", toString(r.shadows)));
        case SkipCause::PhongUnshadowed:
            return "mode phong is unshadowed";
        case SkipCause::NoGlossyMaterial:
            return "no glossy material (all roughness 1, metallic 0)";
        case SkipCause::DisabledByOption:
            return "disabled by option";
        case SkipCause::NoEmissiveMaterial:
            return "no emissive material";
        case SkipCause::NoVoxelEmits:
            return "no material of the voxels emits";
        case SkipCause::VoxelsRayMarch:
            return "mode voxels ray-marches the volume from the camera";
        case SkipCause::NoDiffuseCones:
            return "no diffuse cones are traced";
        case SkipCause::InterleavedConesOff:
            return fmt::format("interleaved cones are off ({})",
                               settingName("interleaved-cones", "off"));
        case SkipCause::NoDiffuseGather:
            return "only modes gi, indirect and ao gather diffuse light";
    }
    return {};
}

}  // namespace svogi
