#include "gpu/voxelize/voxelize_compute.hpp"

#include "core/error.hpp"
#include "core/reference/conservative_voxelizer.hpp"
#include "core/reference/cpu_voxelizer.hpp"
#include "core/setting_names.hpp"
#include "gpu/platform/dispatch.hpp"
#include "gpu/voxelize/voxelize.hpp"
#include "shaders/shared/bindings.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <utility>

namespace svogi {

namespace {
// The list's header: the indirect dispatch's (x, y, z) group counts and the append counter.
constexpr std::size_t kHeaderWords = 4;
// GL's minimum for GL_MAX_COMPUTE_WORK_GROUP_COUNT[0], so results do not depend on the device.
constexpr std::uint32_t kMaxGroups = 65535;
}  // namespace

VoxelizeCompute::VoxelizeCompute(std::uint32_t largeTriangleColumns)
    : m_largeTriangleColumns(largeTriangleColumns) {}

ShaderProgram VoxelizeCompute::compile(const std::string& label, std::vector<ShaderDefine> defines,
                                       VoxelizeMode mode) {
    if (mode == VoxelizeMode::Conservative) {
        defines.push_back({"SVOGI_VOXELIZE_CONSERVATIVE", "1"});
        defines.push_back(
            {"SVOGI_CONSERVATIVE_TOLERANCE", fmt::format("{:.9e}", kConservativeTieBracket)});
    }
    return ShaderProgram::fromFiles(label, {"voxelize_compute.comp.glsl"}, std::move(defines));
}

void VoxelizeCompute::checkDevice(std::string_view stage) {
    GLint blocks = 0;
    glGetIntegerv(GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS, &blocks);
    SVOGI_CHECK(
        blocks >= kStorageBlocks,
        "{}: the compute voxelizer needs {} shader storage blocks in a compute shader, this "
        "device has {} (GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS); use the rasterizer ({})",
        stage, kStorageBlocks, blocks, settingName("voxelizer", "raster"));
}

void VoxelizeCompute::run(const GpuScene& scene, ShaderProgram& program, VoxelizeParams params,
                          UniformBlock<VoxelizeParams>& block, ScenePart part) {
    const GpuScene::TriangleRange range = scene.triangles(part);
    const std::uint32_t triangles = range.count;
    const std::uint32_t capacity = std::max<std::uint32_t>(std::min(triangles, kMaxGroups), 1);
    if (m_capacity != capacity) {
        m_largeTriangles = GlBuffer(GlBufferDesc{
            "voxelize_compute.large_triangles", (kHeaderWords + capacity) * sizeof(std::uint32_t)});
        m_capacity = capacity;
    }
    const std::array<std::uint32_t, kHeaderWords> header = {0, 1, 1, 0};
    m_largeTriangles.uploadValues(std::span<const std::uint32_t>(header));

    params.triangleCount = triangles;
    params.firstTriangle = range.first;
    params.largeColumns = m_largeTriangleColumns;
    params.largeCapacity = m_capacity;
    scene.bindMaterials();
    scene.bindTrianglesForCompute();
    m_largeTriangles.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_LARGE_TRIANGLE_BINDING);

    params.pass = 0;
    block.set(params);
    dispatch1d(program, triangles);
    // Pass 1 reads the list and takes its group count from the header.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    params.pass = 1;
    block.set(params);
    program.use();
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, m_largeTriangles.id());
    glDispatchComputeIndirect(0);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

std::uint32_t VoxelizeCompute::lastLargeTriangles() const {
    if (!m_largeTriangles)
        return 0;
    return m_largeTriangles.downloadValues<std::uint32_t>(0, 1).at(0);
}

}  // namespace svogi
