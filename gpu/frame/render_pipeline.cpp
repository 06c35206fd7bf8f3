#include "gpu/frame/render_pipeline.hpp"

#include "core/error.hpp"
#include "core/position_precision.hpp"
#include "core/scene_lighting.hpp"
#include "core/scene_report.hpp"
#include "core/voxel_grid_map.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <bit>
#include <cstring>

namespace svogi {

namespace {

constexpr const char* kNoVoxels = "mode phong uses no voxels";

constexpr std::size_t kDefaultMemoryBudget = std::size_t{4} << 30;

std::size_t budgetOf(const RenderOptions& o) {
    return o.memoryBudgetBytes > 0 ? o.memoryBudgetBytes : kDefaultMemoryBudget;
}

bool hasGlossyMaterial(const Scene& scene) {
    for (const Material& m : scene.materials)
        if (m.isGlossy())
            return true;
    return false;
}

VoxelizeOptions voxelizeOptions(const RenderOptions& o) {
    VoxelizeOptions v;
    v.memoryBudgetBytes = budgetOf(o);
    v.mode = o.voxelize;
    return v;
}

// The grid around the scene, for a scene that float positions can hold at this resolution and
// shadow-map size (core/position_precision.hpp). A scene it cannot be placed around is its
// file's problem, so the error names the file.
VoxelGridMap gridAround(const Scene& scene, const RenderOptions& o) {
    try {
        const VoxelGridMap grid = VoxelGridMap::around(scene.bounds(), o.resolution);
        // A shadow-map texel across the scene: the directional map's box is the bounds' sphere.
        const double texel = 1.01 * static_cast<double>(glm::length(scene.bounds().extent())) /
                             static_cast<double>(o.shadow.resolution);
        const bool voxelIsFiner = grid.voxelSize() <= texel;
        checkPositionPrecision(
            scene.bounds(),
            {voxelIsFiner ? grid.voxelSize() : texel,
             voxelIsFiner ? fmt::format("a voxel at {}^3", o.resolution)
                          : fmt::format("a shadow-map texel at {}^2", o.shadow.resolution)});
        return grid;
    } catch (const Error& e) {
        if (scene.source.empty() || e.input() || !e.failedCheck().empty())
            throw;
        throw Error(FileLoc{scene.source.string()}, e.message());
    }
}

// The dense grid, checked before anything is allocated: a bad resolution fails here, with the
// voxelizer's and the volume's limits, rather than halfway through the set-up.
VoxelGridMap checkedDenseGrid(const Scene& scene, const RenderOptions& o,
                              const VoxelizeStage& vox) {
    vox.checkSettings(o.resolution, hasVoxelEmission(scene));
    const std::size_t need =
        denseVolumeBytes(o.resolution, hasVoxelEmission(scene), o.mip.anisotropic) +
        vox.accumulatorBytesFor(o.resolution, hasVoxelEmission(scene));
    SVOGI_CHECK(need <= budgetOf(o),
                "--res {}: the dense volume and its voxelization need {:.1f} MiB, over the memory "
                "budget of {:.1f} MiB",
                o.resolution, static_cast<double>(need) / 1048576.0,
                static_cast<double>(budgetOf(o)) / 1048576.0);
    return gridAround(scene, o);
}

// The octree's size is known only once it is built, so before allocation only the
// resolution can be checked (10 bits per axis in a fragment record); each structure then
// checks the budget when it allocates.
VoxelGridMap checkedOctreeGrid(const Scene& scene, const RenderOptions& o) {
    SVOGI_CHECK(o.resolution <= 1024,
                "--res {}: the octree holds at most 1024 voxels per side (10 bits per axis)",
                o.resolution);
    return gridAround(scene, o);
}

// Bad settings and scenes fail before anything is uploaded or allocated.
const Scene& validated(const Scene& scene) {
    scene.validate();
    for (const Material& m : scene.materials) {
        const glm::vec3 e = m.voxelEmission();
        const float peak = std::max(e.r, std::max(e.g, e.b));
        if (peak > kLargestVoxelRadiance)
            throw Error(FileLoc{scene.source.empty() ? scene.name : scene.source.string()},
                        fmt::format("material '{}' emits {:.6g} W/(m^2 sr), over {:.0f}, the "
                                    "largest radiance the voxels' fp16 values hold: scale the "
                                    "scene's emission down",
                                    m.name, peak, kLargestVoxelRadiance));
    }
    return scene;
}

const RenderOptions& validated(const RenderOptions& options) {
    options.validate();
    return options;
}

OctreeVolumeOptions octreeOptions(const RenderOptions& o) {
    OctreeVolumeOptions v;
    v.memoryBudgetBytes = budgetOf(o);
    v.voxelize = o.voxelize;
    v.anisotropic = o.mip.anisotropic;
    return v;
}

}  // namespace

const char* toString(VolumeKind kind) {
    return kind == VolumeKind::Dense ? "dense" : "octree";
}

VolumeKind parseVolumeKind(const std::string& name) {
    if (name == "dense")
        return VolumeKind::Dense;
    if (name == "octree")
        return VolumeKind::Octree;
    throw Error(fmt::format("--volume {}: unknown volume (expected octree or dense)", name));
}

void RenderOptions::validate() const {
    SVOGI_CHECK(resolution >= 4 && std::has_single_bit(static_cast<unsigned>(resolution)),
                "--res {}: the voxel resolution must be a power of two of at least 4 (the grid "
                "keeps one empty voxel on each side)",
                resolution);
    SVOGI_CHECK(width >= 1 && height >= 1, "image size {}x{} is not positive", width, height);
    SVOGI_CHECK(shadow.resolution >= 1, "shadow map resolution {} is not positive",
                shadow.resolution);
    cone.validate();
}

nlohmann::json RenderOptions::toJson() const {
    return {{"volume", toString(volume)},
            {"resolution", resolution},
            {"width", width},
            {"height", height},
            {"camera", camera},
            {"memory_budget_bytes", budgetOf(*this)},
            {"voxelize", voxelizeModeName(voxelize)},
            {"cone_trace", cone.toJson()},
            {"shadow_maps", shadow.toJson()},
            {"inject_light", inject.toJson()},
            {"mip_filter", mip.toJson()}};
}

RenderPipeline::DensePath::DensePath(const Scene& scene, const RenderOptions& o)
    : voxelize(voxelizeOptions(o)),
      volume(DenseVolume::allocate(checkedDenseGrid(scene, o, voxelize), hasVoxelEmission(scene),
                                   budgetOf(o), o.mip.anisotropic)),
      inject(o.inject),
      mipFilter(o.mip) {}

RenderPipeline::OctreePath::OctreePath(const Scene& scene, const RenderOptions& o)
    : volume(checkedOctreeGrid(scene, o), octreeOptions(o)), inject(o.inject) {}

RenderPipeline::RenderPipeline(const Scene& scene, const RenderOptions& options)
    : m_scene(validated(scene)),
      m_options(validated(options)),
      m_viewCamera(selectCamera(scene, options.camera)),
      m_camera(makeCameraMatrices(m_viewCamera, options.width, options.height)),
      m_gpuScene(scene),
      m_shadowMaps(options.shadow),
      m_gbuffer(options.width, options.height),
      m_coneTrace(options.width, options.height) {
    if (options.volume == VolumeKind::Dense)
        m_dense = std::make_unique<DensePath>(m_scene, m_options);
    else
        m_octree = std::make_unique<OctreePath>(m_scene, m_options);
}

void RenderPipeline::markMaterialsChanged() {
    m_gpuScene.updateMaterials(m_scene);
    markGeometryChanged();
}

void RenderPipeline::setCamera(const Camera& camera) {
    m_viewCamera = camera;
    m_camera = makeCameraMatrices(m_viewCamera, m_options.width, m_options.height);
}

void RenderPipeline::setImageSize(int width, int height) {
    SVOGI_CHECK(width >= 1 && height >= 1, "image size {}x{} is not positive", width, height);
    m_options.width = width;
    m_options.height = height;
    m_gbuffer.resize(width, height);
    m_coneTrace.resize(width, height);
    m_camera = makeCameraMatrices(m_viewCamera, width, height);
}

const DenseVolume& RenderPipeline::volume() const {
    SVOGI_CHECK(m_dense != nullptr, "the pipeline renders with the octree, not the dense volume");
    return m_dense->volume;
}

const OctreeVolume& RenderPipeline::octree() const {
    SVOGI_CHECK(m_octree != nullptr, "the pipeline renders with the dense volume, not the octree");
    return m_octree->volume;
}

void RenderPipeline::decide(const std::string& stage, bool run, const std::string& reason) {
    m_plan.push_back({stage, run, run ? std::string() : reason});
    // Progress for the long first frame (voxelizing a large scene takes a while on llvmpipe);
    // later frames stay quiet.
    if (run && m_frames == 0)
        spdlog::info("{}: {}", m_scene.name, stage);
}

// The stages both volumes share when a light changes: shadow maps (only when there are
// lights), then the volume's own injection and filter.
void RenderPipeline::runShadowMaps(bool voxelsNeeded, bool relight) {
    const bool hasLights = !m_scene.lights.empty();
    decide("shadow_maps", relight && hasLights,
           !voxelsNeeded ? kNoVoxels
           : !hasLights  ? "the scene has no lights"
                         : "no light moved");
    if (relight && hasLights)
        m_shadowMaps.run(m_scene, m_gpuScene, &m_timer);
}

void RenderPipeline::decideLightStages(const char* inject, const char* filter, bool voxelsNeeded,
                                       bool relight) {
    decide(inject, relight, voxelsNeeded ? "no light moved" : kNoVoxels);
    decide(filter, relight, voxelsNeeded ? "the radiance did not change" : kNoVoxels);
}

void RenderPipeline::runDenseStages(bool voxelsNeeded, bool revoxelize, bool relight) {
    const bool hasLights = !m_scene.lights.empty();
    decide("voxelize", revoxelize,
           voxelsNeeded ? "nothing moved since the last voxelization" : kNoVoxels);
    if (revoxelize)
        m_dense->voxelize.run(m_gpuScene, m_dense->volume, &m_timer);
    runShadowMaps(voxelsNeeded, relight);
    decideLightStages("inject_light", "mip_filter", voxelsNeeded, relight);
    if (relight) {
        if (hasLights)
            m_dense->inject.run(m_dense->volume, m_shadowMaps, &m_timer);
        else
            m_dense->inject.run(m_dense->volume, std::span<const GpuLight>(), nullptr, &m_timer);
        m_dense->mipFilter.run(m_dense->volume, &m_timer);
    }
}

void RenderPipeline::runOctreeStages(bool voxelsNeeded, bool revoxelize, bool relight) {
    const bool hasLights = !m_scene.lights.empty();
    const std::string unchanged = "nothing moved since the last voxelization";
    for (const char* stage :
         {"voxelize_fragments", "octree_build", "octree_leaves", "octree_neighbours"})
        decide(stage, revoxelize, voxelsNeeded ? unchanged : kNoVoxels);
    OctreeVolume& octree = m_octree->volume;
    if (revoxelize)
        octree.build(m_gpuScene, &m_timer);
    runShadowMaps(voxelsNeeded, relight);
    decideLightStages("octree_inject", "octree_filter", voxelsNeeded, relight);
    if (relight) {
        OctreeInjectStage& inject = m_octree->inject;
        if (hasLights)
            inject.run(octree.octree(), octree.neighbours(), octree.leaves(), octree.grid(),
                       m_shadowMaps, &m_timer);
        else
            inject.run(octree.octree(), octree.neighbours(), octree.leaves(), octree.grid(),
                       std::span<const GpuLight>(), nullptr, &m_timer);
        octree.filter(inject.radiance(), &m_timer);
    }
}

void RenderPipeline::renderFrame() {
    m_plan.clear();
    const bool voxelsNeeded = m_options.cone.mode != ConeTraceMode::Phong;
    const bool hasLights = !m_scene.lights.empty();
    const bool revoxelize = voxelsNeeded && m_geometryDirty;
    const bool relight = voxelsNeeded && (m_lightsDirty || m_geometryDirty);

    if (m_dense)
        runDenseStages(voxelsNeeded, revoxelize, relight);
    else
        runOctreeStages(voxelsNeeded, revoxelize, relight);
    if (revoxelize)
        m_geometryDirty = false;
    if (relight)
        m_lightsDirty = false;

    ConeTraceOptions cone = m_options.cone;
    const bool glossy = hasGlossyMaterial(m_scene);
    const bool emissive = hasEmissiveMaterial(m_scene);
    cone.specular = cone.specular && glossy;
    cone.emission = cone.emission && emissive;
    decide("specular_cone", cone.specular && voxelsNeeded,
           !glossy         ? "no glossy material (all roughness 1, metallic 0)"
           : !voxelsNeeded ? kNoVoxels
                           : "disabled by option");
    decide("emission", cone.emission, emissive ? "disabled by option" : "no emissive material");

    // The light records the shading reads; with shadow maps when they were made.
    const std::vector<GpuLight> lights =
        hasLights && !m_shadowMaps.lights().empty() ? m_shadowMaps.lights() : toGpuLights(m_scene);
    if (!lights.empty())
        m_lights = GlBuffer::fromValues("render.lights", std::span<const GpuLight>(lights), 0);
    const bool gbufferNeeded = m_options.cone.mode != ConeTraceMode::Voxels;
    decide("gbuffer", gbufferNeeded, "mode voxels ray-marches the volume from the camera");
    if (gbufferNeeded)
        m_gbuffer.run(m_gpuScene, m_camera, &m_timer);
    decide("cone_trace", true, "");
    const int lightCount = static_cast<int>(lights.size());
    const ShadowMapStage* shadowMaps =
        hasLights && !m_shadowMaps.lights().empty() ? &m_shadowMaps : nullptr;
    if (m_dense)
        m_coneTrace.run(cone, m_gbuffer, m_dense->volume, m_lights, lightCount, shadowMaps,
                        m_camera, &m_timer);
    else
        m_coneTrace.run(cone, m_gbuffer, m_octree->volume, m_lights, lightCount, shadowMaps,
                        m_camera, &m_timer);
    m_timer.collect(false);
    ++m_frames;
}

nlohmann::json RenderPipeline::memoryBytes() const {
    nlohmann::json memory = {{"scene", m_gpuScene.bytes()}};
    if (m_dense) {
        memory["dense_volume"] = m_dense->volume.bytes();
        memory["voxelize_accumulator"] = m_dense->voxelize.bytes();
    } else {
        memory["octree_volume"] = m_octree->volume.bytes();
        memory["octree_inject"] = m_octree->inject.bytes();
    }
    memory["shadow_maps"] = m_shadowMaps.bytes();
    memory["gbuffer"] = m_gbuffer.bytes();
    return memory;
}

Image RenderPipeline::readImage() const {
    const GlTexture& out = m_coneTrace.output();
    const std::vector<float> texels = out.downloadValues<float>(GL_RGBA, GL_FLOAT);
    Image image(m_options.width, m_options.height);
    std::memcpy(image.data(), texels.data(), texels.size() * sizeof(float));
    image.flipVertically();  // GL's row 0 is the bottom
    return image;
}

nlohmann::json RenderPipeline::report() {
    m_timer.collect(true);
    nlohmann::json plan = nlohmann::json::array();
    for (const StageDecision& d : m_plan)
        plan.push_back({{"stage", d.stage}, {"ran", d.ran}, {"reason", d.reason}});
    const nlohmann::json sceneStats = describeScene(m_scene);
    const nlohmann::json memory = memoryBytes();
    const nlohmann::json volume =
        m_dense ? m_dense->volume.memoryReport() : m_octree->volume.report();
    const VoxelGridMap& grid = m_dense ? m_dense->volume.grid : m_octree->volume.grid();
    return {{"options", m_options.toJson()},
            {"scene",
             {{"name", sceneStats["name"]},
              {"source", sceneStats["source"]},
              {"triangles", sceneStats["triangles"]},
              {"materials", sceneStats["materials"].size()},
              {"lights", sceneStats["lights"].size()}}},
            {"frames", m_frames},
            {"stage_plan", plan},
            {"timings", m_timer.toJson()},
            {"memory_bytes", memory},
            {"volume", volume},
            {"grid",
             {{"resolution", grid.resolution()},
              {"voxel_size", grid.voxelSize()},
              {"origin", {grid.origin().x, grid.origin().y, grid.origin().z}}}}};
}

}  // namespace svogi
