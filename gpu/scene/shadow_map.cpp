#include "gpu/scene/shadow_map.hpp"
#include "core/setting_names.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "shaders/shared/bindings.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cstddef>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace svogi {

namespace {

bool addsLight(const Light& light) {
    return light.intensity > 0.0f && glm::any(glm::greaterThan(light.color, glm::vec3(0.0f)));
}

bool needsCubeMap(const Light& light) {
    return light.type == LightType::Point ||
           (light.type == LightType::Spot &&
            light.outerConeAngle > ShadowMapStage::kMaxPlanarSpotAngle);
}

/// An up vector for lookAt that is not parallel to `forward`.
glm::vec3 upFor(const glm::vec3& forward) {
    return std::fabs(forward.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
}

/// Distance from p to the farthest corner of the bounds, with a margin so that the farthest
/// geometry is inside the far plane; 1 m for empty bounds.
float farthestCorner(const Bounds3f& bounds, const glm::vec3& p) {
    if (bounds.isEmpty())
        return 1.0f;
    float d = 0.0f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? bounds.max.x : bounds.min.x,
                               (c & 2) ? bounds.max.y : bounds.min.y,
                               (c & 4) ? bounds.max.z : bounds.min.z);
        d = std::max(d, glm::length(corner - p));
    }
    // Relative margin only: an absolute one (it was 1 mm) outgrows a scene 1e-4 m across.
    return d > 0.0f ? d * 1.01f : 1.0f;
}

/// Restores the GL state the pass changes, whatever way it is left.
class RasterStateGuard {
  public:
    RasterStateGuard() {
        glGetIntegerv(GL_VIEWPORT, m_viewport);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_framebuffer);
        glGetIntegerv(GL_DEPTH_FUNC, &m_depthFunc);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &m_depthMask);
        for (std::size_t i = 0; i < kCaps.size(); ++i)
            m_enabled[i] = glIsEnabled(kCaps[i]);
    }
    ~RasterStateGuard() {
        glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_framebuffer));
        glDepthFunc(static_cast<GLenum>(m_depthFunc));
        glDepthMask(m_depthMask);
        for (std::size_t i = 0; i < kCaps.size(); ++i)
            m_enabled[i] == GL_TRUE ? glEnable(kCaps[i]) : glDisable(kCaps[i]);
    }
    RasterStateGuard(const RasterStateGuard&) = delete;
    RasterStateGuard& operator=(const RasterStateGuard&) = delete;

  private:
    static constexpr std::array<GLenum, 5> kCaps = {GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST,
                                                    GL_POLYGON_OFFSET_FILL, GL_DEPTH_CLAMP};
    GLint m_viewport[4] = {0, 0, 0, 0};
    GLint m_framebuffer = 0;
    GLint m_depthFunc = GL_LESS;
    GLboolean m_depthMask = GL_TRUE;
    std::array<GLboolean, kCaps.size()> m_enabled{};
};

/// A depth texture that compares in the sampler: sampled through sampler*Shadow it returns the
/// bilinear (2x2 PCF) fraction of texels with reference <= stored.
GlTexture makeDepthTexture(const std::string& label, GLenum target, int resolution, int layers) {
    GlTexture texture(GlTextureDesc{.label = label,
                                    .target = target,
                                    .format = GL_DEPTH_COMPONENT32F,
                                    .width = resolution,
                                    .height = resolution,
                                    .depth = layers,
                                    .levels = 1,
                                    .minFilter = GL_LINEAR,
                                    .magFilter = GL_LINEAR,
                                    .wrap = GL_CLAMP_TO_EDGE});
    glTextureParameteri(texture.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(texture.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    const float far = 1.0f;
    texture.clear(0, GL_DEPTH_COMPONENT, GL_FLOAT, &far);
    return texture;
}

}  // namespace

std::vector<GpuLight> toGpuLights(std::span<const Light> lights) {
    std::vector<GpuLight> out;
    out.reserve(lights.size());
    for (const Light& l : lights) {
        glm::vec3 direction = l.direction;
        const float length = glm::length(direction);
        if (l.type != LightType::Point) {
            SVOGI_CHECK(std::isfinite(length) && length > 0.0f, "light '{}' ({}) has no direction",
                        l.name, toString(l.type));
        }
        direction = std::isfinite(length) && length > 0.0f ? direction / length
                                                           : glm::vec3(0.0f, -1.0f, 0.0f);
        out.push_back(GpuLight{.positionRadius = glm::vec4(l.position, l.radius),
                               .directionRange = glm::vec4(direction, l.range),
                               .radiantIntensity = glm::vec4(l.color * l.intensity, 0.0f),
                               .cone = glm::vec4(std::cos(l.innerConeAngle),
                                                 std::cos(l.outerConeAngle), l.spotExponent, 0.0f),
                               .shadowViewProj = glm::mat4(1.0f),
                               .shadowTexel = glm::vec4(0.0f),
                               .lightType = static_cast<std::uint32_t>(l.type),
                               .cubeShadow = -1,
                               .planarShadowLayer = -1,
                               .pad0 = 0});
    }
    return out;
}

std::vector<GpuLight> toGpuLights(const Scene& scene) {
    return toGpuLights(std::span<const Light>(scene.lights));
}

nlohmann::json ShadowMapOptions::toJson() const {
    return {{"resolution", resolution}};
}

namespace {

// ShadowMapParams in std140: the mat4, the vec3 with a float in its fourth word, 4 scalars.
static_assert(offsetof(ShadowMapParams, lightPosition) == 64);
static_assert(offsetof(ShadowMapParams, depthPerMetre) == 76);
static_assert(sizeof(ShadowMapParams) == 96);
#define SVOGI_SHADOW_MAP_MEMBER(m) SVOGI_UNIFORM_MEMBER(ShadowMapParams, "uShadowMap", m)
constexpr UniformBlockMember kShadowMapParamsMembers[] = {
    SVOGI_SHADOW_MAP_MEMBER(viewProjection), SVOGI_SHADOW_MAP_MEMBER(lightPosition),
    SVOGI_SHADOW_MAP_MEMBER(depthPerMetre),  SVOGI_SHADOW_MAP_MEMBER(radial),
    SVOGI_SHADOW_MAP_MEMBER(pad0),           SVOGI_SHADOW_MAP_MEMBER(pad1),
    SVOGI_SHADOW_MAP_MEMBER(pad2),
};
#undef SVOGI_SHADOW_MAP_MEMBER

}  // namespace

ShadowMapStage::ShadowMapStage(const ShadowMapOptions& options)
    : m_options(options),
      m_params("shadow_maps.params", SVOGI_SHADOW_MAP_PARAMS_BINDING, "ShadowMapBlock",
               kShadowMapParamsMembers) {
    // A map is a texture (2D array layer or cube face) drawn through a framebuffer: its side is
    // bounded by the smallest of these limits.
    const std::pair<GLenum, const char*> limits[] = {
        {GL_MAX_TEXTURE_SIZE, "GL_MAX_TEXTURE_SIZE"},
        {GL_MAX_CUBE_MAP_TEXTURE_SIZE, "GL_MAX_CUBE_MAP_TEXTURE_SIZE"},
        {GL_MAX_FRAMEBUFFER_WIDTH, "GL_MAX_FRAMEBUFFER_WIDTH"},
        {GL_MAX_FRAMEBUFFER_HEIGHT, "GL_MAX_FRAMEBUFFER_HEIGHT"}};
    GLint maxSize = 0;
    const char* maxName = "";
    for (const auto& [limit, name] : limits) {
        GLint value = 0;
        glGetIntegerv(limit, &value);
        if (maxName[0] == '\0' || value < maxSize) {
            maxSize = value;
            maxName = name;
        }
    }
    SVOGI_CHECK(options.resolution >= 1 && options.resolution <= maxSize,
                "{}: a shadow map has 1 to {} texels per side on this device ({})",
                settingName("shadow-res", std::to_string(options.resolution)), maxSize, maxName);
    m_depthProgram =
        ShaderProgram::fromFiles("shadow_maps", {"shadow_map.vert.glsl", "shadow_map.frag.glsl"});
    m_params.check(m_depthProgram);
    m_framebuffer = GlFramebuffer(GlFramebufferDesc{"shadow_maps"});
    // Depth only: no colour buffer to draw to or read from.
    glNamedFramebufferDrawBuffer(m_framebuffer.id(), GL_NONE);
    glNamedFramebufferReadBuffer(m_framebuffer.id(), GL_NONE);
    m_unusedCube = makeDepthTexture("shadow_maps.cube_unused", GL_TEXTURE_CUBE_MAP, 1, 1);
    m_depthSampler = GlSampler(GlSamplerDesc{.label = "shadow_maps.depth_sampler",
                                             .minFilter = GL_NEAREST,
                                             .magFilter = GL_NEAREST,
                                             .compareMode = GL_NONE});
}

const GlTexture& ShadowMapStage::cubeMap(int index) const {
    SVOGI_CHECK(index >= 0 && index < cubeMapCount(), "shadow maps: no cube map {} (there are {})",
                index, cubeMapCount());
    return m_cubes[static_cast<std::size_t>(index)];
}

std::array<glm::mat4, 6> ShadowMapStage::cubeFaceViewProjections(const glm::vec3& position,
                                                                 float nearDistance,
                                                                 float farDistance) {
    // GL's cube map faces (spec table 8.19) address +x as s = -z, t = -y, and so on; a lookAt
    // with these forward and up vectors makes window x, y of the face's image equal s, t.
    static const glm::vec3 kForward[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const glm::vec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                     {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    const glm::mat4 projection =
        glm::perspective(glm::radians(90.0f), 1.0f, nearDistance, farDistance);
    std::array<glm::mat4, 6> out;
    for (int face = 0; face < 6; ++face)
        out[static_cast<std::size_t>(face)] =
            projection * glm::lookAt(position, position + kForward[face], kUp[face]);
    return out;
}

std::size_t ShadowMapStage::bytesFor(std::span<const Light> lights,
                                     const ShadowMapOptions& options) {
    std::size_t planar = 0;
    std::size_t cubes = 0;
    for (const Light& light : lights)
        if (addsLight(light))
            ++(needsCubeMap(light) ? cubes : planar);
    const auto r = static_cast<std::size_t>(options.resolution);
    return (std::max<std::size_t>(planar, 1) + 6 * cubes) * r * r * sizeof(float);
}

void ShadowMapStage::allocate(int planarLayers, int cubeMaps) {
    const int r = m_options.resolution;
    if (!m_planar || m_planar.levelSize(0).z != planarLayers)
        m_planar = makeDepthTexture("shadow_maps.planar", GL_TEXTURE_2D_ARRAY, r, planarLayers);
    if (m_cubes.size() > static_cast<std::size_t>(cubeMaps))
        m_cubes.resize(static_cast<std::size_t>(cubeMaps));
    while (m_cubes.size() < static_cast<std::size_t>(cubeMaps))
        m_cubes.push_back(makeDepthTexture(fmt::format("shadow_maps.cube[{}]", m_cubes.size()),
                                           GL_TEXTURE_CUBE_MAP, r, 1));
}

void ShadowMapStage::checkBudget(int planarLayers, int cubeMaps) const {
    if (m_options.memoryBudgetBytes == 0)
        return;
    const auto layers = static_cast<std::size_t>(planarLayers + 6 * cubeMaps);
    const auto r = static_cast<std::size_t>(m_options.resolution);
    const std::size_t bytes = layers * r * r * sizeof(float);
    if (bytes <= m_options.memoryBudgetBytes)
        return;
    const auto fits = static_cast<int>(
        std::sqrt(static_cast<double>(m_options.memoryBudgetBytes / (layers * sizeof(float)))));
    throw Error(fmt::format(
        "{}: the shadow maps ({} planar layers and {} cube maps of 6 faces) need {:.1f} MiB, "
        "over the memory budget of {:.1f} MiB ({}): use {} or less",
        settingName("shadow-res", std::to_string(m_options.resolution)), planarLayers, cubeMaps,
        static_cast<double>(bytes) / 1048576.0,
        static_cast<double>(m_options.memoryBudgetBytes) / 1048576.0, settingName("memory-budget"),
        settingName("shadow-res", std::to_string(fits))));
}

const ShaderProgram& ShadowMapStage::programFor(const GpuScene& gpuScene) {
    if (!gpuScene.hasAlphaMaskedMaterial())
        return m_depthProgram;
    // Compiled at the first scene that needs it: most scenes never do.
    if (!m_alphaMaskProgram) {
        m_alphaMaskProgram = ShaderProgram::fromFiles(
            "shadow_maps.alpha_mask", {"shadow_map.vert.glsl", "shadow_map.frag.glsl"},
            {{"SVOGI_SHADOW_ALPHA_MASK", "1"}});
        m_params.check(m_alphaMaskProgram);
    }
    return m_alphaMaskProgram;
}

void ShadowMapStage::renderLayer(const GlTexture& texture, int layer, const glm::mat4& viewProj,
                                 const glm::vec3& lightPosition, float depthPerMetre, bool radial,
                                 const GpuScene& gpuScene) {
    m_framebuffer.attachDepth(texture, 0, layer);
    // Within the limits and the budget, an incomplete framebuffer means the driver could not
    // allocate the map's storage: say so in the option's words, not GL's.
    if (glCheckNamedFramebufferStatus(m_framebuffer.id(), GL_FRAMEBUFFER) !=
        GL_FRAMEBUFFER_COMPLETE) {
        throw Error(
            fmt::format("{}: the device could not allocate the shadow maps ({:.1f} MiB; "
                        "out of GPU memory?): use a lower {}",
                        settingName("shadow-res", std::to_string(m_options.resolution)),
                        static_cast<double>(bytes()) / 1048576.0, settingName("shadow-res")));
    }
    m_framebuffer.checkComplete();
    m_framebuffer.bind();
    m_framebuffer.clearDepth(1.0f);
    ShadowMapParams params{};
    params.viewProjection = viewProj;
    params.lightPosition = lightPosition;
    params.depthPerMetre = depthPerMetre;
    params.radial = radial ? 1 : 0;
    m_params.set(params);
    programFor(gpuScene).use();
    gpuScene.draw();
}

void ShadowMapStage::run(const Scene& scene, const GpuScene& gpuScene, GpuTimer* timer) {
    run(std::span<const Light>(scene.lights), scene.bounds(), gpuScene, timer);
}

void ShadowMapStage::run(std::span<const Light> lights, const Bounds3f& bounds,
                         const GpuScene& gpuScene, GpuTimer* timer,
                         std::span<const Light> previous) {
    std::optional<GpuTimer::Scope> scope;
    if (timer != nullptr)
        scope.emplace(*timer, stage::kShadowMaps);

    // Assign maps on a copy first, so that a refusal leaves the last run's state intact.
    std::vector<GpuLight> gpuLights = toGpuLights(lights);
    std::vector<std::string> names;
    int planar = 0;
    int cubes = 0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& light = lights[i];
        names.push_back(light.name);
        if (!addsLight(light)) {
            spdlog::info("shadow_maps: light {} '{}' has zero intensity or colour: no shadow map",
                         i, light.name);
            continue;
        }
        if (needsCubeMap(light))
            gpuLights[i].cubeShadow = cubes++;
        else
            gpuLights[i].planarShadowLayer = planar++;
    }
    SVOGI_CHECK(cubes <= SVOGI_MAX_CUBE_SHADOW_MAPS,
                "{} lights need a shadow cube map (point lights and spots wider than {:.0f} deg); "
                "at most {} are supported (SVOGI_MAX_CUBE_SHADOW_MAPS)",
                cubes, glm::degrees(kMaxPlanarSpotAngle), SVOGI_MAX_CUBE_SHADOW_MAPS);
    // The maps kept are valid only where every light keeps the map it had.
    bool sameLayout = previous.size() == lights.size() && m_lights.size() == lights.size() &&
                      m_planar && m_planar.levelSize(0).z == std::max(planar, 1) &&
                      m_cubes.size() == static_cast<std::size_t>(cubes);
    for (std::size_t i = 0; sameLayout && i < lights.size(); ++i)
        sameLayout = m_lights[i].cubeShadow == gpuLights[i].cubeShadow &&
                     m_lights[i].planarShadowLayer == gpuLights[i].planarShadowLayer;
    checkBudget(std::max(planar, 1), cubes);
    m_lights = std::move(gpuLights);
    m_names = std::move(names);
    m_planarCount = planar;
    allocate(std::max(planar, 1), cubes);
    m_rendered = 0;
    if (planar == 0 && cubes == 0)
        return;

    const RasterStateGuard guard;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);  // Both sides of every triangle cast shadows.
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);  // Bias is applied at lookup.
    glDisable(GL_DEPTH_CLAMP);

    const float resolution = static_cast<float>(m_options.resolution);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& light = lights[i];
        GpuLight& g = m_lights[i];
        const glm::vec3 direction(g.directionRange);
        // The matrices are set for every light; the depth is drawn only where it changed.
        const bool draw = !(sameLayout && previous[i] == light);
        m_rendered += draw && (g.cubeShadow >= 0 || g.planarShadowLayer >= 0) ? 1 : 0;
        if (g.cubeShadow >= 0) {
            const float far = farthestCorner(bounds, light.position);
            const auto faces = cubeFaceViewProjections(light.position, far * kNearFraction, far);
            // A 90 deg face: texels are 2 d / resolution wide at distance d along its axis.
            g.shadowTexel = glm::vec4(0.0f, 2.0f / resolution, 1.0f / far, 0.0f);
            for (int face = 0; draw && face < 6; ++face)
                renderLayer(m_cubes[static_cast<std::size_t>(g.cubeShadow)], face,
                            faces[static_cast<std::size_t>(face)], light.position, 1.0f / far, true,
                            gpuScene);
        } else if (g.planarShadowLayer >= 0 && light.type == LightType::Spot) {
            const float far = farthestCorner(bounds, light.position);
            const glm::mat4 view =
                glm::lookAt(light.position, light.position + direction, upFor(direction));
            const glm::mat4 projection =
                glm::perspective(2.0f * light.outerConeAngle, 1.0f, far * kNearFraction, far);
            g.shadowViewProj = projection * view;
            g.shadowTexel = glm::vec4(0.0f, 2.0f * std::tan(light.outerConeAngle) / resolution,
                                      1.0f / far, 0.0f);
            if (draw)
                renderLayer(m_planar, g.planarShadowLayer, g.shadowViewProj, light.position,
                            1.0f / far, true, gpuScene);
        } else if (g.planarShadowLayer >= 0) {
            // Directional: an orthographic box around the bounds' sphere, so that every
            // direction fits the same way and nothing in the scene is clipped.
            const glm::vec3 centre = bounds.isEmpty() ? glm::vec3(0.0f) : bounds.center();
            // Relative margin only: an absolute one (it was 1 mm) made the map of a scene 1e-4
            // m across seven times too coarse.
            const float sceneRadius = bounds.isEmpty() ? 0.0f : 0.5f * glm::length(bounds.extent());
            const float radius = sceneRadius > 0.0f ? sceneRadius * 1.01f : 1.0f;
            const glm::mat4 view =
                glm::lookAt(centre - direction * radius, centre, upFor(direction));
            const glm::mat4 projection =
                glm::ortho(-radius, radius, -radius, radius, 0.0f, 2.0f * radius);
            g.shadowViewProj = projection * view;
            g.shadowTexel = glm::vec4(2.0f * radius / resolution, 0.0f, 0.5f / radius, 0.0f);
            if (draw)
                renderLayer(m_planar, g.planarShadowLayer, g.shadowViewProj, light.position, 1.0f,
                            false, gpuScene);
        }
    }
}

void ShadowMapStage::bindForSampling() const {
    m_planar.bindUnit(SVOGI_PLANAR_SHADOW_UNIT);
    for (std::size_t i = 0; i < SVOGI_MAX_CUBE_SHADOW_MAPS; ++i)
        (i < m_cubes.size() ? m_cubes[i] : m_unusedCube)
            .bindUnit(SVOGI_CUBE_SHADOW_UNIT + static_cast<GLuint>(i));
}

void ShadowMapStage::bindDepthForSampling() const {
    m_planar.bindUnit(SVOGI_PLANAR_DEPTH_UNIT);
    m_depthSampler.bindUnit(SVOGI_PLANAR_DEPTH_UNIT);
    for (std::size_t i = 0; i < SVOGI_MAX_CUBE_SHADOW_MAPS; ++i) {
        const auto unit = SVOGI_CUBE_DEPTH_UNIT + static_cast<GLuint>(i);
        (i < m_cubes.size() ? m_cubes[i] : m_unusedCube).bindUnit(unit);
        m_depthSampler.bindUnit(unit);
    }
}

void ShadowMapStage::releaseDepthSampling() {
    glBindSampler(SVOGI_PLANAR_DEPTH_UNIT, 0);
    for (GLuint i = 0; i < SVOGI_MAX_CUBE_SHADOW_MAPS; ++i)
        glBindSampler(SVOGI_CUBE_DEPTH_UNIT + i, 0);
}

std::size_t ShadowMapStage::bytes() const {
    std::size_t total = m_planar.bytes() + m_unusedCube.bytes();
    for (const GlTexture& cube : m_cubes)
        total += cube.bytes();
    return total;
}

nlohmann::json ShadowMapStage::report() const {
    nlohmann::json lights = nlohmann::json::array();
    for (std::size_t i = 0; i < m_lights.size(); ++i) {
        const GpuLight& g = m_lights[i];
        const char* kind = g.cubeShadow >= 0          ? "cube"
                           : g.planarShadowLayer >= 0 ? "planar"
                                                      : "none";
        lights.push_back({{"name", m_names[i]},
                          {"map", kind},
                          {"index", g.cubeShadow >= 0 ? g.cubeShadow : g.planarShadowLayer}});
    }
    return {{"options", m_options.toJson()}, {"bytes", bytes()}, {"lights", lights}};
}

}  // namespace svogi
