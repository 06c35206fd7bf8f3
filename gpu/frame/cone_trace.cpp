#include "gpu/frame/cone_trace.hpp"

#include "core/error.hpp"
#include "gpu/dense/inject_light.hpp"
#include "gpu/frame/indirect_filter.hpp"
#include "gpu/frame/volume_sampling.hpp"

#include "shaders/shared/light_types.h"
#include "shaders/shared/octree_types.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <vector>

namespace svogi {

namespace {

constexpr std::array<const char*, 7> kModeNames = {"gi", "direct", "indirect", "specular",
                                                   "ao", "phong",  "voxels"};

float radians(float degrees) {
    return degrees * glm::pi<float>() / 180.0f;
}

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

ConeTraceStage::ConeTraceStage(int width, int height)
    : m_output(makePixelImage("cone_trace.output", GL_RGBA32F, width, height)),
      m_gather(makePixelImage("cone_trace.gather", GL_RGBA32F, width, height)) {}

// Compiled on first use: a pipeline traces one volume, and llvmpipe's compile of this shader is
// a good part of a small frame's set-up.
ShaderProgram& ConeTraceStage::program(bool dense) {
    ShaderProgram& p = dense ? m_denseProgram : m_octreeProgram;
    if (!p)
        p = ShaderProgram::fromFiles(dense ? "cone_trace.dense" : "cone_trace.octree",
                                     {"cone_trace.comp.glsl"},
                                     {{dense ? "SVOGI_VOLUME_DENSE" : "SVOGI_VOLUME_OCTREE", "1"}});
    return p;
}

void ConeTraceStage::resize(int width, int height) {
    if (width != m_output.desc().width || height != m_output.desc().height) {
        m_output = makePixelImage("cone_trace.output", GL_RGBA32F, width, height);
        m_gather = makePixelImage("cone_trace.gather", GL_RGBA32F, width, height);
    }
}

ConeTraceStage::SampleCounts ConeTraceStage::sampleCounts() const {
    if (!m_counted)
        return {};
    const std::vector<std::uint32_t> counts = m_sampleCounts.downloadValues<std::uint32_t>(0, 2);
    return {counts[0], counts[1]};
}

void ConeTraceStage::setCommon(ShaderProgram& p, const ConeTraceOptions& options,
                               const GBufferStage& gbuffer, const VoxelGridMap& grid, int levels,
                               const GlBuffer& lights, int lightCount,
                               const ShadowMapStage* shadowMaps, const CameraMatrices& camera) {
    options.validate();
    SVOGI_CHECK(options.voxelLevel < levels,
                "voxel level {} does not exist: the volume has levels 0 to {}", options.voxelLevel,
                levels - 1);
    const auto h = static_cast<float>(grid.voxelSize());
    const auto extent = static_cast<float>(grid.extent());
    p.setUniform("uInverseViewProjection", camera.inverseViewProjection);
    p.setUniform("uCameraPosition", camera.position);
    setConeMarchUniforms(p, grid, levels, options.stepFactor, options.emptySpaceSkipping,
                         options.countSamples);
    p.setUniform("uMode", static_cast<int>(options.mode));
    p.setUniform("uLightCount", lightCount);
    p.setUniform("uDiffuseConeCount", options.diffuseCones);
    p.setUniform("uDiffuseAperture", radians(options.diffuseApertureDeg));
    p.setUniform("uDiffuseTilt", radians(options.diffuseTiltDeg));
    p.setUniform("uConeOffset", options.coneOffsetVoxels * h);
    p.setUniform("uShadowConeOffset", options.shadowConeOffsetVoxels * h);
    // Shadow maps for the direct light when asked for and made (a frame without lights, or of
    // a mode without shadows, has none).
    const bool mapShadows = options.directShadows == DirectShadows::ShadowMaps &&
                            shadowMaps != nullptr && lightCount > 0;
    p.setUniform("uShadowMapShadows", mapShadows ? 1 : 0);
    p.setUniform("uShadowConesEnabled", options.directShadows == DirectShadows::Cones ? 1 : 0);
    p.setUniform("uShadowNormalOffsetTexels", options.shadowNormalOffsetTexels);
    p.setUniform("uShadowConstantBiasTexels", options.shadowConstantBiasTexels);
    p.setUniform("uShadowSlopeBiasTexels", options.shadowSlopeBiasTexels);
    p.setUniform("uShadowMaxSlope", InjectLightStage::kMaxSlope);
    if (mapShadows) {
        shadowMaps->bindForSampling();
        shadowMaps->bindDepthForSampling();
    }
    p.setUniform("uMaxDistance", options.maxDistance * extent);
    p.setUniform("uAoDistance", options.aoDistance * extent);
    p.setUniform("uMinShadowAperture", radians(options.minShadowApertureDeg));
    p.setUniform("uMinSpecularAperture", radians(options.minSpecularApertureDeg));
    p.setUniform("uSpecularEnabled", options.specular ? 1 : 0);
    p.setUniform("uEmissionEnabled", options.emission ? 1 : 0);
    p.setUniform("uDirectEnabled", options.terms.direct ? 1 : 0);
    p.setUniform("uDiffuseConesEnabled", options.terms.diffuse ? 1 : 0);
    p.setUniform("uSpecularConeEnabled", options.terms.specularCone ? 1 : 0);
    p.setUniform("uVoxelLevel", options.voxelLevel);
    p.setUniform("uInterleavedCones", IndirectFilterStage::needed(options) ? 1 : 0);
    p.setUniform("uBackground", options.background);
    if (lightCount > 0)
        lights.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LIGHT_BINDING);
    gbuffer.position().bindUnit(11);
    gbuffer.normal().bindUnit(12);
    gbuffer.baseColor().bindUnit(13);
    gbuffer.emission().bindUnit(14);
}

void ConeTraceStage::dispatch(const ShaderProgram& p, const GBufferStage& gbuffer,
                              bool countSamples) {
    m_counted = countSamples;
    if (countSamples) {
        if (!m_sampleCounts)
            m_sampleCounts = GlBuffer(GlBufferDesc{"cone_trace.sample_counts", 8});
        m_sampleCounts.clearToZero();
        m_sampleCounts.bindBase(GL_SHADER_STORAGE_BUFFER, kSampleCountBinding);
    }
    m_output.bindImage(0, 0, GL_WRITE_ONLY);
    m_gather.bindImage(1, 0, GL_WRITE_ONLY);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    p.dispatchInvocations(glm::uvec3(static_cast<unsigned>(gbuffer.width()),
                                     static_cast<unsigned>(gbuffer.height()), 1u));
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    ShadowMapStage::releaseDepthSampling();
}

void ConeTraceStage::run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
                         const DenseVolume& volume, const GlBuffer& lights, int lightCount,
                         const ShadowMapStage* shadowMaps, const CameraMatrices& camera,
                         GpuTimer* timer) {
    ShaderProgram& p = program(true);
    setCommon(p, options, gbuffer, volume.grid, volume.levels(), lights, lightCount, shadowMaps,
              camera);
    GpuTimer::Scope scope(timer, "cone_trace");
    bindForSampling(p, volume);
    dispatch(p, gbuffer, options.countSamples);
}

void ConeTraceStage::run(const ConeTraceOptions& options, const GBufferStage& gbuffer,
                         const OctreeVolume& volume, const GlBuffer& lights, int lightCount,
                         const ShadowMapStage* shadowMaps, const CameraMatrices& camera,
                         GpuTimer* timer) {
    const OctreeFilterStage& bricks = volume.bricks();
    // Phong reads no voxel, and a Phong-only render skips the octree's stages: an octree not
    // built yet is fine then (nothing is bound for it), and an error in every other mode.
    const bool built = volume.levelCount() > 0 && bricks.bricksPerAxis() > 0;
    SVOGI_CHECK(built || options.mode == ConeTraceMode::Phong,
                "cone tracing needs a built and filtered octree (levels {}, bricks per axis {})",
                volume.levelCount(), bricks.bricksPerAxis());
    ShaderProgram& p = program(false);
    setCommon(p, options, gbuffer, volume.grid(), std::max(volume.levelCount(), 1), lights,
              lightCount, shadowMaps, camera);
    GpuTimer::Scope scope(timer, "cone_trace");
    bindForSampling(p, volume);
    dispatch(p, gbuffer, options.countSamples);
}

void ConeTraceStage::runWithoutVoxels(bool denseProgram, const ConeTraceOptions& options,
                                      const GBufferStage& gbuffer, const VoxelGridMap& grid,
                                      const GlBuffer& lights, int lightCount,
                                      const ShadowMapStage* shadowMaps,
                                      const CameraMatrices& camera, GpuTimer* timer) {
    const bool shadowCones = options.terms.direct && options.mode != ConeTraceMode::Phong &&
                             options.directShadows == DirectShadows::Cones;
    SVOGI_CHECK(!options.terms.diffuse && !options.terms.specularCone && !shadowCones &&
                    options.mode != ConeTraceMode::Voxels,
                "cone tracing in mode {} reads voxels, and no volume was given",
                toString(options.mode));
    ShaderProgram& p = program(denseProgram);
    const int levels = std::bit_width(static_cast<unsigned>(grid.resolution()));
    setCommon(p, options, gbuffer, grid, levels, lights, lightCount, shadowMaps, camera);
    GpuTimer::Scope scope(timer, "cone_trace");
    dispatch(p, gbuffer, options.countSamples);
}

}  // namespace svogi
