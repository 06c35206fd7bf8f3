#include "gpu/voxelize/voxelize.hpp"
#include "core/byte_units.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "gpu/platform/draw_state_guard.hpp"
#include "shaders/shared/bindings.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace svogi {

namespace {

std::vector<ShaderDefine> stageDefines(bool withEmission) {
    const std::uint32_t words =
        withEmission ? VoxelizeStage::kWordsPerVoxelWithEmission : VoxelizeStage::kWordsPerVoxel;
    return {{"SVOGI_VOXEL_WORDS", std::to_string(words)},
            {"SVOGI_VOXEL_EMISSION", withEmission ? "1" : "0"},
            {"SVOGI_VOXEL_MAX_FRAGMENTS", std::to_string(kVoxelMaxFragments) + "u"},
            {"SVOGI_VOXEL_ALBEDO_SCALE", std::to_string(kVoxelAlbedoScale)},
            {"SVOGI_VOXEL_NORMAL_SCALE", std::to_string(kVoxelNormalScale)}};
}

// The layout in the header and the quantisation in core/reference/cpu_voxelizer.hpp must agree.
static_assert(VoxelizeStage::kWordEmission + 6 == VoxelizeStage::kWordsPerVoxelWithEmission);
static_assert(VoxelizeStage::kWordNormal + 3 == VoxelizeStage::kWordsPerVoxel);
static_assert(std::uint64_t{kVoxelMaxFragments} * 2 * kVoxelNormalScale <= 0xFFFFFFFFull);

void checkVolumeTexture(const GlTexture& texture, const char* name, GLenum format, int n) {
    SVOGI_CHECK(texture, "voxelize: the dense volume has no {} texture", name);
    SVOGI_CHECK(texture.target() == GL_TEXTURE_3D && texture.format() == format &&
                    texture.levelSize(0) == glm::ivec3(n),
                "voxelize: the volume's {} texture is {} {}x{}x{}, not {} {}^3 as its grid", name,
                formatName(texture.format()), texture.levelSize(0).x, texture.levelSize(0).y,
                texture.levelSize(0).z, formatName(format), n);
}

}  // namespace

const char* voxelizeModeName(VoxelizeMode mode) {
    return mode == VoxelizeMode::Conservative ? "conservative" : "thin";
}

VoxelizeMode parseVoxelizeMode(const nlohmann::json& value, std::string_view what) {
    if (value == "thin")
        return VoxelizeMode::Thin;
    if (value == "conservative")
        return VoxelizeMode::Conservative;
    throw Error(
        fmt::format("{}: mode must be \"thin\" or \"conservative\", got {}", what, value.dump()));
}

const char* voxelizeMethodName(VoxelizeMethod method) {
    return method == VoxelizeMethod::Compute ? "compute" : "raster";
}

VoxelizeMethod parseVoxelizeMethod(const nlohmann::json& value, std::string_view what) {
    if (value == "raster")
        return VoxelizeMethod::Raster;
    if (value == "compute")
        return VoxelizeMethod::Compute;
    throw Error(fmt::format("{}: the voxelizer must be \"raster\" or \"compute\", got {}", what,
                            value.dump()));
}

namespace {

// VoxelizeParams in std140: the vec3 with a float in its fourth word, then 12 scalars.
static_assert(offsetof(VoxelizeParams, inverseVoxelSize) == 12);
static_assert(offsetof(VoxelizeParams, triangleCount) == 40);
static_assert(sizeof(VoxelizeParams) == 64);
#define SVOGI_VOXELIZE_MEMBER(m) SVOGI_UNIFORM_MEMBER(VoxelizeParams, "uVoxelize", m)
constexpr UniformBlockMember kVoxelizeParamsMembers[] = {
    SVOGI_VOXELIZE_MEMBER(gridOrigin),    SVOGI_VOXELIZE_MEMBER(inverseVoxelSize),
    SVOGI_VOXELIZE_MEMBER(resolution),    SVOGI_VOXELIZE_MEMBER(hardwareConservative),
    SVOGI_VOXELIZE_MEMBER(emissionScale), SVOGI_VOXELIZE_MEMBER(fragmentCapacity),
    SVOGI_VOXELIZE_MEMBER(slabZ0),        SVOGI_VOXELIZE_MEMBER(slabDepth),
    SVOGI_VOXELIZE_MEMBER(triangleCount), SVOGI_VOXELIZE_MEMBER(firstTriangle),
    SVOGI_VOXELIZE_MEMBER(pass),          SVOGI_VOXELIZE_MEMBER(largeColumns),
    SVOGI_VOXELIZE_MEMBER(largeCapacity), SVOGI_VOXELIZE_MEMBER(pad0),
};
#undef SVOGI_VOXELIZE_MEMBER
constexpr UniformBlockLayout kVoxelizeParamsLayout{"VoxelizeBlock", sizeof(VoxelizeParams),
                                                   kVoxelizeParamsMembers};

// VoxelizeResolveParams in std140: each ivec3 with an int in its fourth word, then 4 scalars.
static_assert(offsetof(VoxelizeResolveParams, resolution) == 12);
static_assert(offsetof(VoxelizeResolveParams, slabZ0) == 28);
static_assert(sizeof(VoxelizeResolveParams) == 48);
#define SVOGI_RESOLVE_MEMBER(m) SVOGI_UNIFORM_MEMBER(VoxelizeResolveParams, "uResolve", m)
constexpr UniformBlockMember kVoxelizeResolveParamsMembers[] = {
    SVOGI_RESOLVE_MEMBER(resolveOrigin), SVOGI_RESOLVE_MEMBER(resolution),
    SVOGI_RESOLVE_MEMBER(resolveEnd),    SVOGI_RESOLVE_MEMBER(slabZ0),
    SVOGI_RESOLVE_MEMBER(slabDepth),     SVOGI_RESOLVE_MEMBER(emissionUnit),
    SVOGI_RESOLVE_MEMBER(pad0),          SVOGI_RESOLVE_MEMBER(pad1),
};
#undef SVOGI_RESOLVE_MEMBER

}  // namespace

VoxelizeDraw::VoxelizeDraw(VoxelizeMode mode, VoxelizeMethod method,
                           std::uint32_t largeTriangleColumns)
    : m_mode(mode),
      m_method(method),
      m_compute(largeTriangleColumns),
      m_params("voxelize.params", SVOGI_VOXELIZE_PARAMS_BINDING, kVoxelizeParamsLayout.block,
               kVoxelizeParamsMembers) {
    if (method == VoxelizeMethod::Raster)
        m_framebuffer = GlFramebuffer(GlFramebufferDesc{"voxelize.framebuffer"});
}

bool VoxelizeDraw::hasHardwareConservativeRaster() {
    return epoxy_has_gl_extension("GL_NV_conservative_raster");
}

ShaderProgram VoxelizeDraw::compile(const std::string& label, std::vector<ShaderDefine> defines,
                                    VoxelizeMode mode, VoxelizeMethod method) {
    if (method == VoxelizeMethod::Compute) {
        VoxelizeCompute::checkDevice(label);
        ShaderProgram program =
            VoxelizeCompute::compile(label + " (compute)", std::move(defines), mode);
        program.checkUniformBlock(kVoxelizeParamsLayout);
        return program;
    }
    if (mode == VoxelizeMode::Conservative) {
        defines.push_back({"SVOGI_VOXELIZE_CONSERVATIVE", "1"});
        defines.push_back(
            {"SVOGI_CONSERVATIVE_TOLERANCE", fmt::format("{:.9e}", kConservativeTieBracket)});
    }
    ShaderProgram program = ShaderProgram::fromFiles(
        label, {"voxelize.vert.glsl", "voxelize.geom.glsl", "voxelize.frag.glsl"},
        std::move(defines));
    program.checkUniformBlock(kVoxelizeParamsLayout);
    return program;
}

void VoxelizeDraw::checkResolution(int resolution, std::string_view stage) {
    const int n = resolution;
    SVOGI_CHECK(n >= 2 && std::has_single_bit(static_cast<unsigned>(n)),
                "{}: resolution {} is not a power of two (2, 4, ..., 1024)", stage, n);
    GLint viewport[2] = {0, 0}, fbWidth = 0, fbHeight = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &fbWidth);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &fbHeight);
    const int maxProjection = std::min({viewport[0], viewport[1], fbWidth, fbHeight});
    SVOGI_CHECK(n <= maxProjection,
                "{}: resolution {} exceeds this device's largest {}x{} projection "
                "(GL_MAX_VIEWPORT_DIMS, GL_MAX_FRAMEBUFFER_WIDTH/HEIGHT)",
                stage, n, maxProjection, maxProjection);
}

void VoxelizeDraw::draw(const GpuScene& scene, const VoxelGridMap& grid, ShaderProgram& program,
                        double emissionUnit, VoxelizeParams params, ScenePart part) {
    const FloatGridTransform transform = floatGridTransform(grid);
    params.gridOrigin = transform.origin;
    params.inverseVoxelSize = transform.inverseVoxelSize;
    params.resolution = grid.resolution();
    if (emissionUnit > 0.0)
        params.emissionScale = static_cast<float>(1.0 / emissionUnit);
    if (m_method == VoxelizeMethod::Compute) {
        m_compute.run(scene, program, params, m_params, part);
        return;
    }
    const int n = grid.resolution();
    if (m_framebufferSize != n) {
        glNamedFramebufferParameteri(m_framebuffer.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, n);
        glNamedFramebufferParameteri(m_framebuffer.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, n);
        m_framebufferSize = n;
    }
    const DrawStateGuard guard;
    // Every triangle, both windings, no depth test: all fragments land somewhere.
    setVoxelizationDrawState(m_framebuffer.id(), n);
    // Untested path (llvmpipe lacks the extension): the rasterizer dilates instead of the
    // geometry shader; the fragment shader's triangle-box test is the same.
    const bool hardware = m_mode == VoxelizeMode::Conservative && hasHardwareConservativeRaster();
    params.hardwareConservative = hardware ? 1 : 0;
    m_params.set(params);
    if (hardware)
        glEnable(GL_CONSERVATIVE_RASTERIZATION_NV);
    program.use();
    scene.draw(part);
    if (hardware)
        glDisable(GL_CONSERVATIVE_RASTERIZATION_NV);
}

nlohmann::json VoxelizeOptions::toJson() const {
    nlohmann::json json = {{"memory_budget_bytes", memoryBudgetBytes}};
    // The default mode is left out, so that thin runs write what they wrote before modes.
    if (mode != VoxelizeMode::Thin)
        json["mode"] = voxelizeModeName(mode);
    if (slabDepth > 0)
        json["slab_depth"] = slabDepth;
    if (method != VoxelizeMethod::Raster) {
        json["method"] = voxelizeMethodName(method);
        json["large_triangle_columns"] = largeTriangleColumns;
    }
    return json;
}

VoxelizeOptions VoxelizeOptions::fromJson(const nlohmann::json& json) {
    SVOGI_CHECK(json.is_object(), "voxelize options: expected a JSON object, got {}", json.dump());
    VoxelizeOptions options;
    for (const auto& [key, value] : json.items()) {
        if (key == "memory_budget_bytes") {
            SVOGI_CHECK(value.is_number_unsigned() ||
                            (value.is_number_integer() && value.get<std::int64_t>() >= 0),
                        "voxelize options: memory_budget_bytes must be a byte count, got {}",
                        value.dump());
            options.memoryBudgetBytes = value.get<std::size_t>();
        } else if (key == "mode") {
            options.mode = parseVoxelizeMode(value, "voxelize options");
        } else if (key == "slab_depth") {
            SVOGI_CHECK(value.is_number_integer() && value.get<std::int64_t>() >= 0 &&
                            value.get<std::int64_t>() <= 65536,
                        "voxelize options: slab_depth must be a slice count, got {}", value.dump());
            options.slabDepth = value.get<int>();
        } else if (key == "method") {
            options.method = parseVoxelizeMethod(value, "voxelize options");
        } else if (key == "large_triangle_columns") {
            SVOGI_CHECK(value.is_number_unsigned() && value.get<std::uint64_t>() <= 0xFFFFFFFFull,
                        "voxelize options: large_triangle_columns must be a column count, got {}",
                        value.dump());
            options.largeTriangleColumns = value.get<std::uint32_t>();
        } else {
            throw Error(fmt::format("voxelize options: unknown key '{}'", key));
        }
    }
    return options;
}

VoxelizeStage::VoxelizeStage(const VoxelizeOptions& options)
    : m_options(options),
      m_resolveParams("voxelize_resolve.params", SVOGI_VOXELIZE_RESOLVE_PARAMS_BINDING,
                      "VoxelizeResolveBlock", kVoxelizeResolveParamsMembers),
      m_drawPass(options.mode, options.method, options.largeTriangleColumns) {
    for (int e = 0; e < 2; ++e) {
        const bool withEmission = e == 1;
        const std::string suffix =
            std::string(withEmission ? " (emission)" : "") +
            (options.mode == VoxelizeMode::Conservative ? " (conservative)" : "");
        m_draw[e] = VoxelizeDraw::compile("voxelize" + suffix, stageDefines(withEmission),
                                          options.mode, options.method);
        m_resolve[e] =
            ShaderProgram::fromFiles("voxelize_resolve" + suffix, {"voxelize_resolve.comp.glsl"},
                                     stageDefines(withEmission));
        m_resolveParams.check(m_resolve[e]);
    }
    m_status = GlBuffer(GlBufferDesc{"voxelize.status", sizeof(std::uint32_t), 0});
}

std::size_t VoxelizeStage::accumulatorBytes(int resolution, bool withEmission, int slabDepth) {
    const auto n = static_cast<std::size_t>(resolution);
    const auto depth = static_cast<std::size_t>(std::clamp(slabDepth, 1, resolution));
    return n * n * depth * (withEmission ? kWordsPerVoxelWithEmission : kWordsPerVoxel) *
           sizeof(std::uint32_t);
}

namespace {
std::size_t maxStorageBlockBytes() {
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    return static_cast<std::size_t>(maxBlock);
}
}  // namespace

int VoxelizeStage::slabDepth(int resolution, bool withEmission) const {
    const int n = resolution;
    if (m_options.slabDepth > 0)
        return std::min(m_options.slabDepth, n);
    // 32-bit word indices into the buffer bound the slab too.
    const std::size_t limit = std::min({maxStorageBlockBytes(), m_options.memoryBudgetBytes,
                                        std::size_t{0xFFFFFFFFull} * sizeof(std::uint32_t)});
    int depth = n;
    while (depth > 1 && accumulatorBytes(n, withEmission, depth) > limit)
        depth /= 2;
    return depth;
}

void VoxelizeStage::checkSettings(int resolution, bool withEmission) const {
    const int n = resolution;
    VoxelizeDraw::checkResolution(n, "voxelize");
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    SVOGI_CHECK(n <= max3d, "voxelize: resolution {} exceeds this device's 3D texture limit {}", n,
                max3d);
    SVOGI_CHECK(m_options.slabDepth >= 0 &&
                    (m_options.slabDepth == 0 ||
                     std::has_single_bit(static_cast<unsigned>(m_options.slabDepth))),
                "voxelize: slab_depth {} is not a power of two (0 chooses one)",
                m_options.slabDepth);
    const int depth = slabDepth(n, withEmission);
    const std::size_t need = accumulatorBytes(n, withEmission, depth);
    const std::size_t maxBlock = maxStorageBlockBytes();
    SVOGI_CHECK(need <= maxBlock,
                "voxelize: accumulation buffer for {} z-slice(s) of {}^3{} needs {:.0f} MiB, over "
                "this device's {:.0f} MiB shader storage block limit "
                "(GL_MAX_SHADER_STORAGE_BLOCK_SIZE)",
                depth, n, withEmission ? " with emission" : "", mebibytes(need),
                mebibytes(maxBlock));
    SVOGI_CHECK(need / sizeof(std::uint32_t) <= 0xFFFFFFFFull,
                "voxelize: accumulation buffer for {}^3 has more words than 32-bit indices reach",
                n);
    SVOGI_CHECK(need <= m_options.memoryBudgetBytes,
                "voxelize: accumulation buffer for {} z-slice(s) of {}^3{} needs {:.1f} MiB, over "
                "the memory budget of {:.1f} MiB (memory_budget_bytes)",
                depth, n, withEmission ? " with emission" : "", mebibytes(need),
                mebibytes(m_options.memoryBudgetBytes));
}

void VoxelizeStage::releaseAccumulator() {
    m_accumulator = GlBuffer();
    m_staticSums = GlBuffer();
    m_wordsPerVoxel = 0;
}

void VoxelizeStage::run(const GpuScene& scene, DenseVolume& volume, GpuTimer* timer,
                        VoxelizeUpdate update, const VoxelBox& dynamicBox) {
    const int n = volume.grid.resolution();
    const bool withEmission = scene.hasEmissiveMaterial();
    checkSettings(n, withEmission);
    checkVolumeTexture(volume.albedo, "albedo", GL_RGBA8, n);
    checkVolumeTexture(volume.normal, "normal", GL_RGBA16F, n);
    SVOGI_CHECK(!withEmission || volume.emission,
                "voxelize: the scene has emissive materials but the dense volume has no emission "
                "texture (allocate it with emission)");
    if (volume.emission)
        checkVolumeTexture(volume.emission, "emission", GL_RGBA16F, n);

    m_emissionUnit = withEmission ? voxelEmissionUnit(scene.maxEmission()) : 0.0;
    m_wordsPerVoxel = withEmission ? kWordsPerVoxelWithEmission : kWordsPerVoxel;
    const int depth = slabDepth(n, withEmission);
    const std::size_t bytes = accumulatorBytes(n, withEmission, depth);
    if (m_accumulator.size() != bytes)
        m_accumulator = GlBuffer(GlBufferDesc{"voxelize.accumulator", bytes, 0});
    const int variant = withEmission ? 1 : 0;
    ShaderProgram& draw = m_draw[variant];
    ShaderProgram& resolve = m_resolve[variant];
    m_status.clearToZero();

    // Dynamic objects: the static meshes' sums of the whole grid are kept (a plain buffer, only
    // copied, so the storage-block limit does not bound it) and copied back under each slab
    // that the dynamic meshes reach before they add theirs: integer sums, so the volume is
    // bit-identical to a full run over the moved scene.
    const std::size_t wholeBytes = accumulatorBytes(n, withEmission, n);
    if (update == VoxelizeUpdate::KeepStatic) {
        SVOGI_CHECK(bytes + wholeBytes <= m_options.memoryBudgetBytes,
                    "voxelize: keeping the static meshes' sums of {}^3 for the dynamic objects "
                    "needs {:.1f} MiB beside the {:.1f} MiB accumulation buffer, over the memory "
                    "budget of {:.1f} MiB (memory_budget_bytes)",
                    n, mebibytes(wholeBytes), mebibytes(bytes),
                    mebibytes(m_options.memoryBudgetBytes));
        if (m_staticSums.size() != wholeBytes)
            m_staticSums = GlBuffer(GlBufferDesc{"voxelize.static_sums", wholeBytes, 0});
    }
    SVOGI_CHECK(update != VoxelizeUpdate::Dynamic || m_staticSums.size() == wholeBytes,
                "voxelize: a dynamic update needs the static sums of a KeepStatic run at {}^3", n);
    const std::size_t slabBytes = bytes;
    const std::size_t sliceBytes = wholeBytes / std::size_t(n);
    m_lastSlabs = 0;
    m_lastResolved = 0;
    const VoxelBox whole = VoxelBox::whole(n);
    const VoxelBox box =
        update == VoxelizeUpdate::Dynamic
            ? VoxelBox{glm::max(dynamicBox.lo, whole.lo), glm::min(dynamicBox.hi, whole.hi)}
            : whole;

    for (int z0 = 0; z0 < n; z0 += depth) {
        // The slab's part of the box: all of it, or the voxels the dynamic meshes reach.
        const int zBegin = std::max(z0, box.lo.z), zEnd = std::min(z0 + depth, box.hi.z);
        if (box.isEmpty() || zBegin >= zEnd)
            continue;  // no dynamic voxel in this slab, before or after the move
        ++m_lastSlabs;
        const std::size_t slabOffset = std::size_t(z0) * sliceBytes;
        {
            std::optional<GpuTimer::Scope> scope;
            if (timer != nullptr)
                scope.emplace(*timer, stage::kVoxelize);
            if (update == VoxelizeUpdate::Dynamic) {
                // Only the box's slices are resolved, so only they need the static sums.
                const std::size_t slices = std::size_t(zEnd - zBegin);
                const std::size_t into = std::size_t(zBegin - z0) * sliceBytes;
                glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
                glCopyNamedBufferSubData(
                    m_staticSums.id(), m_accumulator.id(), static_cast<GLintptr>(slabOffset + into),
                    static_cast<GLintptr>(into), static_cast<GLsizeiptr>(slices * sliceBytes));
                glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
            } else {
                m_accumulator.clearToZero();
            }
            m_accumulator.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_VOXEL_ACCUMULATOR_BINDING);
            VoxelizeParams output{};
            output.slabZ0 = z0;
            output.slabDepth = depth;
            if (update == VoxelizeUpdate::KeepStatic) {
                m_drawPass.draw(scene, volume.grid, draw, m_emissionUnit, output,
                                ScenePart::Static);
                glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
                glCopyNamedBufferSubData(m_accumulator.id(), m_staticSums.id(), 0,
                                         static_cast<GLintptr>(slabOffset),
                                         static_cast<GLsizeiptr>(slabBytes));
                glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
                m_accumulator.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_VOXEL_ACCUMULATOR_BINDING);
            }
            m_drawPass.draw(scene, volume.grid, draw, m_emissionUnit, output,
                            update == VoxelizeUpdate::Full ? ScenePart::All : ScenePart::Dynamic);
            // The resolve reads the sums; the next slab's clear overwrites them.
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        {
            std::optional<GpuTimer::Scope> scope;
            if (timer != nullptr)
                scope.emplace(*timer, stage::kVoxelizeResolve);
            VoxelizeResolveParams params{};
            params.resolution = n;
            params.slabZ0 = z0;
            params.slabDepth = depth;
            if (withEmission)
                params.emissionUnit = static_cast<float>(m_emissionUnit);
            m_accumulator.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_VOXEL_ACCUMULATOR_BINDING);
            m_status.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_VOXEL_STATUS_BINDING);
            volume.albedo.bindImage(0, 0, GL_WRITE_ONLY);
            volume.normal.bindImage(1, 0, GL_WRITE_ONLY);
            if (withEmission)
                volume.emission.bindImage(2, 0, GL_WRITE_ONLY);
            const glm::ivec3 origin(box.lo.x, box.lo.y, zBegin - z0);
            const glm::ivec3 extent(box.hi.x - box.lo.x, box.hi.y - box.lo.y, zEnd - zBegin);
            params.resolveOrigin = origin;
            params.resolveEnd = origin + extent;
            m_resolveParams.set(params);
            resolve.dispatchInvocations(glm::uvec3(extent));
            m_lastResolved +=
                std::uint64_t(extent.x) * std::uint64_t(extent.y) * std::uint64_t(extent.z);
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                            GL_TEXTURE_UPDATE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                            GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        }
    }
    // A volume with an emission texture for a scene without emission: no stale values.
    if (!withEmission && volume.emission)
        volume.emission.clear(0, GL_RGBA, GL_FLOAT);

    // Each triangle adds at most one fragment to a voxel, so only scenes with more triangles
    // than a voxel's sums hold can overflow; only they pay for the read-back.
    if (scene.triangleCount() > kVoxelMaxFragments) {
        const std::uint32_t overflowed = m_status.downloadValues<std::uint32_t>().at(0);
        SVOGI_CHECK(overflowed == 0,
                    "voxelize: {} voxels received more than {} fragments, beyond their 32-bit "
                    "sums; use a finer grid",
                    overflowed, kVoxelMaxFragments);
    }
}

}  // namespace svogi
