#include "gpu/octree/voxel_fragment_list.hpp"
#include "core/byte_units.hpp"

#include "core/error.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/reference/voxel_fragments.hpp"
#include "core/setting_names.hpp"
#include "gpu/platform/storage_reach.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "shaders/shared/bindings.h"
#include "shaders/shared/octree_types.h"

namespace svogi {

namespace {

constexpr char kStage[] = "voxelize_fragments";
// N <= 2048: a record has 11 bits per axis.
constexpr int kMaxResolution = SVOGI_FRAGMENT_MAX_RESOLUTION;

std::vector<ShaderDefine> stageDefines(bool withEmission) {
    return {{"SVOGI_VOXEL_OUTPUT", "SVOGI_VOXEL_OUTPUT_FRAGMENTS"},
            {"SVOGI_VOXEL_EMISSION", withEmission ? "1" : "0"},
            {"SVOGI_VOXEL_ALBEDO_SCALE", std::to_string(kVoxelAlbedoScale)},
            {"SVOGI_VOXEL_NORMAL_SCALE", std::to_string(kVoxelNormalScale)}};
}

std::uint64_t recordBytes(std::uint32_t words) {
    return std::uint64_t{words} * sizeof(std::uint32_t);
}

}  // namespace

nlohmann::json VoxelFragmentListOptions::toJson() const {
    nlohmann::json json = {{"initial_capacity", initialCapacity},
                           {"memory_budget_bytes", memoryBudgetBytes}};
    if (mode != VoxelizeMode::Thin)
        json["mode"] = voxelizeModeName(mode);
    if (method != VoxelizeMethod::Raster) {
        json["method"] = voxelizeMethodName(method);
        json["large_triangle_columns"] = largeTriangleColumns;
    }
    return json;
}

VoxelFragmentListStage::VoxelFragmentListStage(const VoxelFragmentListOptions& options)
    : m_options(options), m_drawPass(options.mode, options.method, options.largeTriangleColumns) {
    const std::string suffix = options.mode == VoxelizeMode::Conservative ? " (conservative)" : "";
    for (int e = 0; e < 2; ++e)
        m_draw[e] = VoxelizeDraw::compile(
            (e == 1 ? "voxelize_fragments (emission)" : "voxelize_fragments") + suffix,
            stageDefines(e == 1), options.mode, options.method);
    m_counter = GlBuffer(GlBufferDesc{"voxelize_fragments.counter", 2 * sizeof(std::uint32_t)});
}

std::uint64_t VoxelFragmentListStage::maxCapacity(bool withEmission) const {
    const std::uint32_t words = voxelFragmentWords(withEmission);
    const std::uint64_t bytes =
        std::min<std::uint64_t>(m_options.memoryBudgetBytes, advertisedStorageBlockBytes());
    // Word indices are uints in the shader, and so is the count.
    return std::min<std::uint64_t>({bytes / recordBytes(words), 0xFFFFFFFFull / words});
}

void VoxelFragmentListStage::release() {
    m_fragments = GlBuffer();
}

std::string VoxelFragmentListStage::fewerFragments() const {
    // A fragment is one triangle covering one voxel: the count grows with the triangles that
    // cover each voxel (overlapping and repeated ones count again) and with N^2 per area.
    // Both voxelizers (raster, compute) write the same list; the dense volume sums fragments
    // into its voxels as they come and keeps no list.
    return fmt::format(
        "to need fewer: remove overlapping or repeated triangles, use a coarser grid ({}){}, "
        "or use the dense volume ({}), which keeps no fragment list",
        settingName("res"),
        m_options.mode == VoxelizeMode::Conservative
            ? fmt::format(", thin coverage ({}, fewer voxels per triangle)",
                          settingName("voxelize", "thin"))
            : std::string(),
        settingName("volume", "dense"));
}

void VoxelFragmentListStage::allocate(std::uint64_t capacity, std::uint32_t words,
                                      std::uint32_t keep) {
    const std::uint64_t bytes = capacity * recordBytes(words);
    SVOGI_CHECK(bytes <= m_options.memoryBudgetBytes,
                "{}: {} voxel fragments need {} bytes ({:.1f} MiB), over the memory budget of {} "
                "bytes ({:.1f} MiB, {}); raise {}, or {}",
                kStage, capacity, bytes, mebibytes(bytes), m_options.memoryBudgetBytes,
                mebibytes(m_options.memoryBudgetBytes), settingName("memory-budget"),
                settingName("memory-budget"), fewerFragments());
    // The list is bound whole: past the advertised block limit only where the device reaches.
    requireStorageReach(bytes, fmt::format("{}: {} voxel fragments", kStage, capacity),
                        fewerFragments());
    SVOGI_CHECK(capacity * words <= 0xFFFFFFFFull,
                "{}: {} voxel fragments of {} words exceed 32-bit word indices", kStage, capacity,
                words);
    if (keep > 0) {
        // The kept (static) records move into the new list.
        GlBuffer grown(GlBufferDesc{"voxelize_fragments.list", bytes, 0});
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glCopyNamedBufferSubData(m_fragments.id(), grown.id(), 0, 0,
                                 static_cast<GLsizeiptr>(std::uint64_t(keep) * recordBytes(words)));
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        m_fragments = std::move(grown);
        m_capacity = static_cast<std::uint32_t>(capacity);
        m_wordsPerFragment = words;
        return;
    }
    // Free the old list first, so the old and the new never count together against memory.
    m_fragments = GlBuffer();
    m_capacity = 0;
    m_fragments = GlBuffer(GlBufferDesc{"voxelize_fragments.list", bytes, 0});
    m_capacity = static_cast<std::uint32_t>(capacity);
    m_wordsPerFragment = words;
}

std::uint32_t VoxelFragmentListStage::drawPass(const GpuScene& scene, const VoxelGridMap& grid,
                                               int variant, ScenePart part, std::uint32_t first) {
    const std::array<std::uint32_t, 2> counter0{first, 0u};
    m_counter.uploadValues(std::span<const std::uint32_t>(counter0));
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    ShaderProgram& program = m_draw[variant];
    VoxelizeParams output{};
    output.fragmentCapacity = m_capacity;
    m_fragments.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_FRAGMENT_LIST_BINDING);
    m_counter.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_FRAGMENT_COUNTER_BINDING);
    m_drawPass.draw(scene, grid, program, m_emissionUnit, output, part);
    // Later passes read the records; the read-back below sees the counter.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    const std::vector<std::uint32_t> counter = m_counter.downloadValues<std::uint32_t>();
    SVOGI_CHECK(counter.at(1) == 0,
                "{}: more than 2^32 voxel fragments at {}^3 (the counter wrapped); use a coarser "
                "grid",
                kStage, grid.resolution());
    return counter.at(0);
}

void VoxelFragmentListStage::run(const GpuScene& scene, const VoxelGridMap& grid, GpuTimer* timer,
                                 ScenePart part, std::uint32_t keepFirst) {
    const int n = grid.resolution();
    VoxelizeDraw::checkResolution(n, kStage);
    SVOGI_CHECK(n <= kMaxResolution,
                "{}: resolution {} is over {}, the most a fragment record's 11 bits per axis hold",
                kStage, n, kMaxResolution);
    const bool withEmission = scene.hasEmissiveMaterial();
    const std::uint32_t words = voxelFragmentWords(withEmission);

    // The first list: the caller's size (checked: asking for more than fits is an error), or
    // an estimate cut to what fits (the count decides whether that was enough). Later runs keep
    // the list, which holds at least the last count (after release(), its capacity).
    SVOGI_CHECK(keepFirst == 0 || (m_fragments && words == m_wordsPerFragment &&
                                   keepFirst <= m_count && grid.resolution() == m_resolution),
                "{}: cannot keep {} records of the last run (it held {} at {}^3; a list freed or "
                "of another layout or grid keeps none)",
                kStage, keepFirst, m_fragments ? m_count : 0, m_resolution);
    m_resolution = grid.resolution();
    if (!m_fragments || words != m_wordsPerFragment) {
        std::uint64_t capacity = m_capacity;
        if (m_capacity == 0) {
            const std::uint64_t estimate =
                6 * std::uint64_t(n) * std::uint64_t(n) + scene.triangleCount();
            capacity = m_options.initialCapacity > 0
                           ? m_options.initialCapacity
                           : std::min(estimate, maxCapacity(withEmission));
        } else {
            capacity = std::min<std::uint64_t>(capacity, maxCapacity(withEmission));
        }
        allocate(std::max<std::uint64_t>(capacity, 1), words);
    }
    m_hasEmission = withEmission;
    m_emissionUnit = withEmission ? voxelEmissionUnit(scene.maxEmission()) : 0.0;
    const int variant = withEmission ? 1 : 0;

    const GpuTimer::Scope scope(timer, kStage);
    m_passes = 1;
    m_count = drawPass(scene, grid, variant, part, keepFirst);
    if (m_count > m_capacity) {
        // Never silent: the records beyond the capacity were counted, not written; a list of
        // the counted size holds them all on the second draw (rasterization is deterministic).
        allocate(m_count, words, keepFirst);
        m_passes = 2;
        const std::uint32_t first = m_count;
        m_count = drawPass(scene, grid, variant, part, keepFirst);
        SVOGI_CHECK(m_count <= m_capacity,
                    "{}: the second pass counted {} voxel fragments, the first {} (the list was "
                    "grown to {})",
                    kStage, m_count, first, m_capacity);
    }
}

}  // namespace svogi
