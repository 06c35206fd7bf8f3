#include "gpu/frame/cone_trace.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "gpu/frame/indirect_filter.hpp"
#include "gpu/volume/volume_sampling.hpp"
#include "gpu/volume/voxel_lighting.hpp"

#include "shaders/shared/bindings.h"
#include "shaders/shared/cone_trace_params.h"
#include "shaders/shared/light_types.h"
#include "shaders/shared/octree_types.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <vector>

namespace svogi {

namespace {

float radians(float degrees) {
    return degrees * glm::pi<float>() / 180.0f;
}

// ConeTraceParams in std140: 20 scalars of 4 bytes packed, the vec4 on a 16-byte boundary, then
// the soft shadows' 4 floats.
static_assert(offsetof(ConeTraceParams, interleavedCones) == 19 * 4);
static_assert(offsetof(ConeTraceParams, background) == 80);
static_assert(offsetof(ConeTraceParams, shadowNormalOffsetTexels) == 96);
static_assert(sizeof(ConeTraceParams) == 112);

// ConeTraceParams as C++ lays it out, checked against each program when it links.
#define SVOGI_CONE_MEMBER(m) SVOGI_UNIFORM_MEMBER(ConeTraceParams, "uCone", m)
constexpr UniformBlockMember kConeTraceParamsMembers[] = {
    SVOGI_CONE_MEMBER(mode),
    SVOGI_CONE_MEMBER(lightCount),
    SVOGI_CONE_MEMBER(diffuseConeCount),
    SVOGI_CONE_MEMBER(diffuseAperture),
    SVOGI_CONE_MEMBER(diffuseTilt),
    SVOGI_CONE_MEMBER(coneOffset),
    SVOGI_CONE_MEMBER(shadowConeOffset),
    SVOGI_CONE_MEMBER(shadowConesEnabled),
    SVOGI_CONE_MEMBER(shadowMapShadows),
    SVOGI_CONE_MEMBER(maxDistance),
    SVOGI_CONE_MEMBER(aoDistance),
    SVOGI_CONE_MEMBER(minShadowAperture),
    SVOGI_CONE_MEMBER(minSpecularAperture),
    SVOGI_CONE_MEMBER(specularEnabled),
    SVOGI_CONE_MEMBER(directEnabled),
    SVOGI_CONE_MEMBER(diffuseConesEnabled),
    SVOGI_CONE_MEMBER(specularConeEnabled),
    SVOGI_CONE_MEMBER(emissionEnabled),
    SVOGI_CONE_MEMBER(voxelLevel),
    SVOGI_CONE_MEMBER(interleavedCones),
    SVOGI_CONE_MEMBER(background),
    SVOGI_CONE_MEMBER(shadowNormalOffsetTexels),
    SVOGI_CONE_MEMBER(shadowConstantBiasTexels),
    SVOGI_CONE_MEMBER(shadowSlopeBiasTexels),
    SVOGI_CONE_MEMBER(shadowMaxSlope),
};
#undef SVOGI_CONE_MEMBER

int flag(bool on) {
    return on ? 1 : 0;
}

}  // namespace

ConeTraceStage::ConeTraceStage(int width, int height)
    : m_output(makePixelImage("cone_trace.output", GL_RGBA32F, width, height)),
      m_gather(makePixelImage("cone_trace.gather", GL_RGBA32F, width, height)),
      m_params("cone_trace.params", SVOGI_CONE_TRACE_PARAMS_BINDING, "ConeTraceBlock",
               kConeTraceParamsMembers),
      m_sampling("cone_trace.sampling"),
      m_camera("cone_trace.camera") {}

// Compiled on first use: a pipeline traces one volume, and llvmpipe's compile of this shader is
// a good part of a small frame's set-up.
ShaderProgram& ConeTraceStage::program(const FrameVolume& volume) {
    ShaderProgram& p = m_programs[volume.name()];
    if (!p) {
        // Kept only once its block checked out: a failed check is thrown again next time.
        ShaderProgram built =
            ShaderProgram::fromFiles(fmt::format("cone_trace.{}", volume.name()),
                                     {"cone_trace.comp.glsl"}, {volume.samplingDefine()});
        m_params.check(built);
        m_sampling.check(built);
        m_camera.check(built);
        p = std::move(built);
    }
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

VolumeSamplingParams ConeTraceStage::setCommon(const ConeTraceOptions& options,
                                               const GBufferStage& gbuffer,
                                               const VoxelGridMap& grid, int levels,
                                               const GlBuffer& lights, int lightCount,
                                               const ShadowMapStage* shadowMaps,
                                               const CameraMatrices& camera) {
    options.validate();
    SVOGI_CHECK(options.voxelLevel < levels,
                "voxel level {} does not exist: the volume has levels 0 to {}", options.voxelLevel,
                levels - 1);
    const auto h = static_cast<float>(grid.voxelSize());
    const auto extent = static_cast<float>(grid.extent());
    m_camera.set(camera);
    // Shadow maps for the direct light when asked for and made (a frame without lights, or of
    // a mode without shadows, has none).
    const bool mapShadows = options.directShadows == DirectShadows::ShadowMaps &&
                            shadowMaps != nullptr && lightCount > 0;
    ConeTraceParams params{};
    params.mode = static_cast<int>(options.mode);
    params.lightCount = lightCount;
    params.diffuseConeCount = options.diffuseCones;
    params.diffuseAperture = radians(options.diffuseApertureDeg);
    params.diffuseTilt = radians(options.diffuseTiltDeg);
    params.coneOffset = options.coneOffsetVoxels * h;
    params.shadowConeOffset = options.shadowConeOffsetVoxels * h;
    params.shadowConesEnabled = flag(options.directShadows == DirectShadows::Cones);
    params.shadowMapShadows = flag(mapShadows);
    params.maxDistance = options.maxDistance * extent;
    params.aoDistance = options.aoDistance * extent;
    params.minShadowAperture = radians(options.minShadowApertureDeg);
    params.minSpecularAperture = radians(options.minSpecularApertureDeg);
    params.specularEnabled = flag(options.specular);
    params.directEnabled = flag(options.terms.direct);
    params.diffuseConesEnabled = flag(options.terms.diffuse);
    params.specularConeEnabled = flag(options.terms.specularCone);
    params.emissionEnabled = flag(options.emission);
    params.voxelLevel = options.voxelLevel;
    params.interleavedCones = flag(IndirectFilterStage::needed(options));
    params.background = glm::vec4(options.background, 0.0f);
    params.shadowNormalOffsetTexels = options.shadowNormalOffsetTexels;
    params.shadowConstantBiasTexels = options.shadowConstantBiasTexels;
    params.shadowSlopeBiasTexels = options.shadowSlopeBiasTexels;
    params.shadowMaxSlope = kMaxShadowSlope;
    m_params.set(params);
    if (mapShadows) {
        shadowMaps->bindForSampling();
        shadowMaps->bindDepthForSampling();
    }
    if (lightCount > 0)
        lights.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LIGHT_BINDING);
    gbuffer.position().bindUnit(SVOGI_GBUFFER_POSITION_UNIT);
    gbuffer.normal().bindUnit(SVOGI_GBUFFER_NORMAL_UNIT);
    gbuffer.baseColor().bindUnit(SVOGI_GBUFFER_BASE_COLOR_UNIT);
    gbuffer.emission().bindUnit(SVOGI_GBUFFER_EMISSION_UNIT);
    return coneMarchParams(grid, levels, options.stepFactor, options.emptySpaceSkipping,
                           options.countSamples);
}

void ConeTraceStage::dispatch(const ShaderProgram& p, const GBufferStage& gbuffer,
                              bool countSamples) {
    m_counted = countSamples;
    if (countSamples) {
        if (!m_sampleCounts)
            m_sampleCounts = GlBuffer(GlBufferDesc{"cone_trace.sample_counts", 8});
        m_sampleCounts.clearToZero();
        m_sampleCounts.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_CONE_SAMPLE_COUNT_BINDING);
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
                         const FrameVolume& volume, const GlBuffer& lights, int lightCount,
                         const ShadowMapStage* shadowMaps, const CameraMatrices& camera,
                         GpuTimer* timer) {
    // Phong reads no voxel, and a Phong-only render skips the volume's stages: a volume not
    // built yet is fine then (nothing is bound for it), and an error in every other mode.
    const std::string problem = volume.samplingProblem();
    SVOGI_CHECK(problem.empty() || options.mode == ConeTraceMode::Phong, "cone tracing needs {}",
                problem);
    ShaderProgram& p = program(volume);
    VolumeSamplingParams sampling =
        setCommon(options, gbuffer, volume.grid(), volume.samplingLevels(), lights, lightCount,
                  shadowMaps, camera);
    GpuTimer::Scope scope(timer, stage::kConeTrace);
    volume.bindForSampling(sampling);
    m_sampling.set(sampling);
    dispatch(p, gbuffer, options.countSamples);
}

void ConeTraceStage::runWithoutVoxels(const FrameVolume& volume, const ConeTraceOptions& options,
                                      const GBufferStage& gbuffer, const GlBuffer& lights,
                                      int lightCount, const ShadowMapStage* shadowMaps,
                                      const CameraMatrices& camera, GpuTimer* timer) {
    const bool shadowCones = options.terms.direct && options.mode != ConeTraceMode::Phong &&
                             options.directShadows == DirectShadows::Cones;
    SVOGI_CHECK(!options.terms.diffuse && !options.terms.specularCone && !shadowCones &&
                    options.mode != ConeTraceMode::Voxels,
                "cone tracing in mode {} reads voxels, and no volume was given",
                toString(options.mode));
    ShaderProgram& p = program(volume);
    const VoxelGridMap& grid = volume.grid();
    const int levels = std::bit_width(static_cast<unsigned>(grid.resolution()));
    VolumeSamplingParams sampling =
        setCommon(options, gbuffer, grid, levels, lights, lightCount, shadowMaps, camera);
    // No cone reads the volume here, but its sampling block is declared: it gets the volume's
    // values, or "nothing to sample" when it is not built (bindForSampling).
    (void)volume.bindForSampling(sampling);
    m_sampling.set(sampling);
    GpuTimer::Scope scope(timer, stage::kConeTrace);
    dispatch(p, gbuffer, options.countSamples);
}

}  // namespace svogi
