#include "gpu/voxelize/solid_voxelize.hpp"
#include "core/byte_units.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "gpu/platform/dispatch.hpp"
#include "gpu/platform/draw_state_guard.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "shaders/shared/bindings.h"

#include <fmt/format.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace svogi {

namespace {

// SolidVoxelizeParams in std140: the vec3 with a float in its fourth word, then 4 scalars.
static_assert(offsetof(SolidVoxelizeParams, inverseVoxelSize) == 12);
static_assert(sizeof(SolidVoxelizeParams) == 32);
#define SVOGI_SOLID_MEMBER(m) SVOGI_UNIFORM_MEMBER(SolidVoxelizeParams, "uSolid", m)
constexpr UniformBlockMember kSolidVoxelizeParamsMembers[] = {
    SVOGI_SOLID_MEMBER(gridOrigin), SVOGI_SOLID_MEMBER(inverseVoxelSize),
    SVOGI_SOLID_MEMBER(resolution), SVOGI_SOLID_MEMBER(wordsPerColumn),
    SVOGI_SOLID_MEMBER(wordCount),  SVOGI_SOLID_MEMBER(pad0),
};
#undef SVOGI_SOLID_MEMBER

}  // namespace

SolidVoxelizeStage::SolidVoxelizeStage(const SolidVoxelizeOptions& options)
    : m_options(options),
      m_params("solid_voxelize.params", SVOGI_SOLID_VOXELIZE_PARAMS_BINDING, "SolidVoxelizeBlock",
               kSolidVoxelizeParamsMembers) {
    m_fill = ShaderProgram::fromFiles(
        "solid_voxelize",
        {"solid_voxelize.vert.glsl", "solid_voxelize.geom.glsl", "solid_voxelize.frag.glsl"});
    m_merge = ShaderProgram::fromFiles("solid_voxelize_merge", {"solid_voxelize_merge.comp.glsl"});
    m_params.check(m_fill);
    m_params.check(m_merge);
    m_framebuffer = GlFramebuffer(GlFramebufferDesc{"solid_voxelize.framebuffer"});
}

std::uint32_t SolidVoxelizeStage::wordsPerColumn(int resolution) {
    return resolution <= 32 ? 1u : static_cast<std::uint32_t>(resolution) / 32u;
}

std::size_t SolidVoxelizeStage::bitBufferBytes(int resolution) {
    const auto n = static_cast<std::size_t>(resolution);
    return n * n * wordsPerColumn(resolution) * sizeof(std::uint32_t);
}

void SolidVoxelizeStage::checkSettings(int resolution, std::size_t meshCount) const {
    const int n = resolution;
    VoxelizeDraw::checkResolution(n, "solid_voxelize");
    const std::size_t one = bitBufferBytes(n);
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    SVOGI_CHECK(
        one <= static_cast<std::size_t>(maxBlock),
        "solid_voxelize: the bit buffer for resolution {} needs {} bytes ({:.1f} MiB), over "
        "this device's shader storage block limit of {} bytes "
        "(GL_MAX_SHADER_STORAGE_BLOCK_SIZE)",
        n, one, mebibytes(one), maxBlock);
    SVOGI_CHECK(one / sizeof(std::uint32_t) <= 0xFFFFFFFFull,
                "solid_voxelize: the bit buffer for resolution {} has more words than 32-bit "
                "indices reach",
                n);
    const std::size_t buffers = meshCount > 1 ? 2 : 1;
    const std::size_t need = one * buffers;
    SVOGI_CHECK(need <= m_options.memoryBudgetBytes,
                "solid_voxelize: {} bit buffer{} for resolution {} need{} {} bytes ({:.1f} MiB), "
                "over the memory budget of {} bytes (memory_budget_bytes)",
                buffers, buffers > 1 ? "s" : "", n, buffers > 1 ? "" : "s", need, mebibytes(need),
                m_options.memoryBudgetBytes);
}

void SolidVoxelizeStage::run(const GpuScene& scene, const VoxelGridMap& grid, GpuTimer* timer) {
    const int n = grid.resolution();
    const std::size_t meshes = scene.meshCount();
    checkSettings(n, meshes);
    const std::size_t bytes = bitBufferBytes(n);
    if (m_result.size() != bytes)
        m_result = GlBuffer(GlBufferDesc{"solid_voxelize.result", bytes, 0});
    // One mesh is filled straight into the result; the scratch buffer is only for unions.
    if (meshes > 1 && m_scratch.size() != bytes)
        m_scratch = GlBuffer(GlBufferDesc{"solid_voxelize.scratch", bytes, 0});
    else if (meshes <= 1)
        m_scratch = GlBuffer();
    m_resolution = n;

    std::optional<GpuTimer::Scope> scope;
    if (timer != nullptr)
        scope.emplace(*timer, stage::kSolidVoxelize);
    if (m_framebufferSize != n) {
        glNamedFramebufferParameteri(m_framebuffer.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, n);
        glNamedFramebufferParameteri(m_framebuffer.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, n);
        m_framebufferSize = n;
    }
    const FloatGridTransform transform = floatGridTransform(grid);
    const auto wordCount = static_cast<std::uint32_t>(bytes / sizeof(std::uint32_t));
    SolidVoxelizeParams params{};
    params.gridOrigin = transform.origin;
    params.inverseVoxelSize = transform.inverseVoxelSize;
    params.resolution = n;
    params.wordsPerColumn = wordsPerColumn(n);
    params.wordCount = wordCount;
    m_params.set(params);  // the fill and the merge read it; no pass changes it

    m_result.clearToZero();
    const DrawStateGuard guard;
    // Every triangle, both windings, no depth test: each crossing must flip its column.
    setVoxelizationDrawState(m_framebuffer.id(), n);
    for (std::size_t mesh = 0; mesh < meshes; ++mesh) {
        if (scene.meshTriangleCount(mesh) == 0)
            continue;
        GlBuffer& target = meshes > 1 ? m_scratch : m_result;
        if (meshes > 1) {
            m_scratch.clearToZero();
            // The previous merge read the scratch buffer; the clear must not overtake it.
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
        target.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SOLID_TARGET_BINDING);
        m_fill.use();
        scene.drawMesh(mesh);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        if (meshes > 1) {
            m_scratch.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SOLID_TARGET_BINDING);
            m_result.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SOLID_RESULT_BINDING);
            dispatch1d(m_merge, wordCount);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        }
    }
}

std::vector<std::uint64_t> SolidVoxelizeStage::downloadVoxels() const {
    std::vector<std::uint64_t> out;
    if (!m_result)
        return out;
    const std::vector<std::uint32_t> bits = m_result.downloadValues<std::uint32_t>();
    const auto n = static_cast<std::uint64_t>(m_resolution);
    const std::uint64_t words = wordsPerColumn(m_resolution);
    // k outermost, so the indices come out in linearIndex order without a sort.
    for (std::uint64_t k = 0; k < n; ++k) {
        const std::uint64_t word = k / 32, bit = k % 32;
        for (std::uint64_t j = 0; j < n; ++j)
            for (std::uint64_t i = 0; i < n; ++i)
                if (((bits[(i + n * j) * words + word] >> bit) & 1u) != 0)
                    out.push_back(i + n * (j + n * k));
    }
    return out;
}

}  // namespace svogi
