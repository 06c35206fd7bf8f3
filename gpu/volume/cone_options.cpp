#include "gpu/volume/cone_options.hpp"

#include "core/error.hpp"

#include <array>
#include <cmath>

namespace svogi {

namespace {

constexpr std::array<const char*, 7> kModeNames = {"gi", "direct", "indirect", "specular",
                                                   "ao", "phong",  "voxels"};

}  // namespace

const char* toString(ConeTraceMode mode) {
    return kModeNames[static_cast<std::size_t>(mode)];
}

ConeTraceMode parseConeTraceMode(const std::string& name) {
    for (std::size_t i = 0; i < kModeNames.size(); ++i)
        if (name == kModeNames[i])
            return static_cast<ConeTraceMode>(i);
    throw Error(fmt::format(
        "unknown mode '{}' (expected gi, direct, indirect, specular, ao, phong or voxels)", name));
}

const char* toString(DirectShadows shadows) {
    switch (shadows) {
        case DirectShadows::ShadowMaps:
            return "maps";
        case DirectShadows::Cones:
            return "cones";
        case DirectShadows::None:
            break;
    }
    return "none";
}

DirectShadows parseDirectShadows(const std::string& name) {
    if (name == "maps")
        return DirectShadows::ShadowMaps;
    if (name == "cones")
        return DirectShadows::Cones;
    if (name == "none")
        return DirectShadows::None;
    throw Error(fmt::format("unknown shadow source '{}' (expected maps, cones or none)", name));
}

void ConeTraceOptions::validate() const {
    SVOGI_CHECK(diffuseCones >= 1 && diffuseCones <= 64,
                "cones = {}: the number of diffuse cones must be between 1 and 64", diffuseCones);
    SVOGI_CHECK(diffuseApertureDeg > 0.0f && diffuseApertureDeg < 180.0f,
                "cone aperture {} deg must be in (0, 180)", diffuseApertureDeg);
    SVOGI_CHECK(diffuseTiltDeg >= 0.0f && diffuseTiltDeg < 90.0f,
                "cone tilt {} deg must be in [0, 90)", diffuseTiltDeg);
    SVOGI_CHECK(coneOffsetVoxels >= 0.0f, "cone offset {} voxels is negative", coneOffsetVoxels);
    SVOGI_CHECK(shadowConeOffsetVoxels >= 0.0f, "shadow cone offset {} voxels is negative",
                shadowConeOffsetVoxels);
    SVOGI_CHECK(shadowNormalOffsetTexels >= 0.0f && shadowConstantBiasTexels >= 0.0f &&
                    shadowSlopeBiasTexels >= 0.0f,
                "shadow-map offsets and biases must not be negative ({}, {}, {} texels)",
                shadowNormalOffsetTexels, shadowConstantBiasTexels, shadowSlopeBiasTexels);
    SVOGI_CHECK(maxDistance > 0.0f, "cone max distance {} must be positive", maxDistance);
    SVOGI_CHECK(aoDistance > 0.0f, "AO distance {} must be positive", aoDistance);
    SVOGI_CHECK(stepFactor >= kMinStepFactor && stepFactor <= kMaxStepFactor,
                "cone step factor {} must be in [{}, {}]", stepFactor, kMinStepFactor,
                kMaxStepFactor);
    SVOGI_CHECK(minShadowApertureDeg > 0.0f && minShadowApertureDeg < 180.0f,
                "minimum shadow aperture {} deg must be in (0, 180)", minShadowApertureDeg);
    SVOGI_CHECK(minSpecularApertureDeg > 0.0f && minSpecularApertureDeg < 180.0f,
                "minimum specular aperture {} deg must be in (0, 180)", minSpecularApertureDeg);
    SVOGI_CHECK(voxelLevel >= 0, "voxel level {} is negative", voxelLevel);
    SVOGI_CHECK(temporalHistory >= 0.0f && temporalHistory < 1.0f,
                "temporal history {} must be in [0, 1) (the share of the last frame's light kept; "
                "0: off)",
                temporalHistory);
}

nlohmann::json ConeTraceOptions::toJson() const {
    return {{"mode", toString(mode)},
            {"diffuse_cones", diffuseCones},
            {"diffuse_aperture_deg", diffuseApertureDeg},
            {"diffuse_tilt_deg", diffuseTiltDeg},
            {"cone_offset_voxels", coneOffsetVoxels},
            {"shadow_cone_offset_voxels", shadowConeOffsetVoxels},
            {"direct_shadows", toString(directShadows)},
            {"shadow_normal_offset_texels", shadowNormalOffsetTexels},
            {"shadow_constant_bias_texels", shadowConstantBiasTexels},
            {"shadow_slope_bias_texels", shadowSlopeBiasTexels},
            {"max_distance", maxDistance},
            {"ao_distance", aoDistance},
            {"step_factor", stepFactor},
            {"min_shadow_aperture_deg", minShadowApertureDeg},
            {"min_specular_aperture_deg", minSpecularApertureDeg},
            {"voxel_level", voxelLevel},
            {"specular", specular},
            {"interleaved_cones", interleavedCones},
            {"temporal_history", temporalHistory},
            {"empty_space_skipping", emptySpaceSkipping},
            {"emission", emission},
            {"terms",
             {{"direct", terms.direct},
              {"diffuse_cones", terms.diffuse},
              {"specular_cone", terms.specularCone}}},
            {"background", {background.x, background.y, background.z}}};
}

}  // namespace svogi
