#include "gpu/dense/mip_filter.hpp"
#include "core/stage_names.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>

namespace svogi {

namespace {

// MipFilterParams in std140: each ivec3 with an int in its fourth word.
static_assert(offsetof(MipFilterParams, direction) == 12);
static_assert(offsetof(MipFilterParams, regionHi) == 16);
static_assert(sizeof(MipFilterParams) == 32);
#define SVOGI_MIP_MEMBER(m) SVOGI_UNIFORM_MEMBER(MipFilterParams, "uMip", m)
constexpr UniformBlockMember kMipFilterParamsMembers[] = {
    SVOGI_MIP_MEMBER(regionLo),
    SVOGI_MIP_MEMBER(direction),
    SVOGI_MIP_MEMBER(regionHi),
    SVOGI_MIP_MEMBER(facing),
};
#undef SVOGI_MIP_MEMBER

}  // namespace

nlohmann::json MipFilterOptions::toJson() const {
    return {{"last_level", lastLevel}, {"anisotropic", anisotropic}};
}

MipFilterStage::MipFilterStage(const MipFilterOptions& options)
    : m_options(options),
      m_program(ShaderProgram::fromFiles("mip_filter", {"mip_filter.comp.glsl"})),
      m_directionalProgram(
          ShaderProgram::fromFiles("mip_filter_directional", {"mip_filter_directional.comp.glsl"})),
      m_params("mip_filter.params", SVOGI_MIP_FILTER_PARAMS_BINDING, "MipFilterBlock",
               kMipFilterParamsMembers) {
    m_params.check(m_program);
    m_params.check(m_directionalProgram);
    SVOGI_CHECK(options.lastLevel >= -1, "mip_filter: lastLevel {} (use -1 for all levels)",
                options.lastLevel);
}

// The texels of one destination level a run writes: the parents of the source level's box.
VoxelBox MipFilterStage::dispatchRegion(ShaderProgram& program, const VoxelBox& sourceBox,
                                        int direction, bool facing) {
    const VoxelBox box = sourceBox.parent();
    MipFilterParams params{};
    params.regionLo = box.lo;
    params.regionHi = box.hi;
    params.direction = direction;
    params.facing = facing ? 1 : 0;
    m_params.set(params);
    const glm::uvec3 size(box.size());
    if (size.x > 0 && size.y > 0 && size.z > 0)
        program.dispatchInvocations(size);
    return box;
}

int MipFilterStage::lastLevel(int levels, const MipFilterScope& part) const {
    int last = levels - 1;
    if (m_options.lastLevel >= 0)
        last = std::min(last, m_options.lastLevel);
    if (part.lastLevel >= 0)
        last = std::min(last, part.lastLevel);
    return last;
}

void MipFilterStage::run(DenseVolume& volume, GpuTimer* timer, const MipFilterScope& part) {
    run(volume.radiance, timer, part);
    if (m_options.anisotropic && volume.anisotropic())
        runDirectional(volume.radiance, volume.directional, timer,
                       volume.normal ? &volume.normal : nullptr, part);
}

void MipFilterStage::run(GlTexture& radiance, GpuTimer* timer, const MipFilterScope& part) {
    SVOGI_CHECK(radiance && radiance.target() == GL_TEXTURE_3D && radiance.format() == GL_RGBA16F,
                "mip_filter: '{}' is not a 3D RGBA16F texture", radiance.label());
    const glm::ivec3 size = radiance.levelSize(0);
    SVOGI_CHECK(size.x == size.y && size.y == size.z, "mip_filter: '{}' is {}x{}x{}, not a cube",
                radiance.label(), size.x, size.y, size.z);
    const int last = lastLevel(radiance.levels(), part);
    VoxelBox box = part.region.isEmpty() ? VoxelBox::whole(size.x) : part.region;

    std::optional<GpuTimer::Scope> scope;
    if (timer != nullptr)
        scope.emplace(*timer, stage::kMipFilter);
    // Level 0 may just have been written by light injection's image stores.
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    for (int level = 0; level < last; ++level) {
        radiance.bindImage(0, level, GL_READ_ONLY);
        radiance.bindImage(1, level + 1, GL_WRITE_ONLY);
        box = dispatchRegion(m_program, box, 0, false);
        // The next level reads what this one wrote.
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void MipFilterStage::runDirectional(const GlTexture& radiance,
                                    std::array<GlTexture, 6>& directional, GpuTimer* timer,
                                    const GlTexture* normals, const MipFilterScope& part) {
    SVOGI_CHECK(normals == nullptr || (normals->format() == GL_RGBA16F &&
                                       normals->levelSize(0) == radiance.levelSize(0)),
                "mip_filter: '{}' is not a normal texture of '{}'",
                normals != nullptr ? normals->label() : "", radiance.label());
    const glm::ivec3 size = radiance.levelSize(0);
    for (const GlTexture& d : directional)
        SVOGI_CHECK(d && d.target() == GL_TEXTURE_3D && d.format() == GL_RGBA16F &&
                        d.levelSize(0) == size / 2 && d.levels() == radiance.levels() - 1,
                    "mip_filter: '{}' is not a directional level set of '{}'", d.label(),
                    radiance.label());
    // Volume levels 1 .. last are directional texture levels 0 .. last - 1.
    const int volumeLast = lastLevel(radiance.levels(), part);
    VoxelBox source = part.region.isEmpty() ? VoxelBox::whole(size.x) : part.region;

    GpuTimer::Scope scope(timer, stage::kMipFilterDirectional);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    for (int level = 0; level < volumeLast; ++level) {
        VoxelBox written;
        for (int d = 0; d < 6; ++d) {
            GlTexture& destination = directional[static_cast<std::size_t>(d)];
            // Level 1 from the isotropic level 0, each voxel's radiance as the side the direction
            // meets shows it (with normals); above, each direction from its own level below.
            // Unit 2 always holds an image of the declared format.
            if (level == 0) {
                radiance.bindImage(0, 0, GL_READ_ONLY);
                (normals != nullptr ? *normals : radiance).bindImage(2, 0, GL_READ_ONLY);
            } else {
                destination.bindImage(0, level - 1, GL_READ_ONLY);
                radiance.bindImage(2, 0, GL_READ_ONLY);
            }
            destination.bindImage(1, level, GL_WRITE_ONLY);
            written =
                dispatchRegion(m_directionalProgram, source, d, level == 0 && normals != nullptr);
        }
        source = written;
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace svogi
