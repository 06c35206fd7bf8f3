#include "gpu/frame/render_pipeline.hpp"

#include "core/error.hpp"
#include "core/scene/scene_lighting.hpp"
#include "core/scene/scene_report.hpp"
#include "core/stage_names.hpp"
#include "gpu/frame/volume_registry.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace svogi {

namespace {

// The shadow maps take the same budget as the voxel structures (each checks it alone).
ShadowMapOptions shadowMapOptions(const RenderOptions& o) {
    ShadowMapOptions s = o.shadow;
    s.memoryBudgetBytes = memoryBudgetOf(o);
    return s;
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

}  // namespace

RenderPipeline::RenderPipeline(const Scene& scene, const RenderOptions& options)
    : RenderPipeline(std::make_shared<Scene>(scene), options) {}

RenderPipeline::RenderPipeline(std::shared_ptr<Scene> scene, const RenderOptions& options)
    : m_scene(std::move(scene)),
      m_options(validated(options)),
      m_viewCamera(selectCamera(validated(*m_scene), options.camera)),
      m_camera(makeCameraMatrices(m_viewCamera, options.width, options.height)),
      m_gpuScene(*m_scene),
      m_shadowMaps(shadowMapOptions(options)),
      m_gbuffer(options.width, options.height),
      m_coneTrace(options.width, options.height),
      m_dynamic(m_scene->meshes.size()) {
    m_volume = makeFrameVolume(*m_scene, m_options);
}

RenderPipeline::~RenderPipeline() = default;

void RenderPipeline::translateDynamic(std::size_t mesh, const glm::vec3& delta) {
    m_dynamic.translate(*m_scene, mesh, delta);
    uploadMovedMesh(mesh);
}

void RenderPipeline::dynamicMeshMoved(std::size_t mesh, const Bounds3f& left,
                                      const glm::vec3& delta) {
    m_dynamic.record(*m_scene, mesh, left, delta);
    uploadMovedMesh(mesh);
}

void RenderPipeline::uploadMovedMesh(std::size_t mesh) {
    m_gpuScene.updatePositions(*m_scene, mesh);
    m_radiance.lightsDirty = true;
    m_shadowMaps.markGeometryChanged();
}

void RenderPipeline::setDynamicOffset(const glm::vec3& offset) {
    for (const std::size_t mesh : dynamicMeshIndices(*m_scene))
        if (offset != m_dynamic.offset(mesh))
            translateDynamic(mesh, offset - m_dynamic.offset(mesh));
}

void RenderPipeline::markMaterialsChanged() {
    m_gpuScene.updateMaterials(*m_scene);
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

// The volume's voxel stages, the shadow maps they may need, then its light stages.
void RenderPipeline::runVolumeStages(const FrameNeeds& needs, Revoxelize revoxelize,
                                     const RelightPlan& relight) {
    VoxelUpdate update;
    update.what = revoxelize;
    update.dynamicRegion = m_dynamic.region();
    update.dynamicMoved = m_dynamic.moved();
    if (revoxelize == Revoxelize::Dynamic)
        update.dynamicDetail =
            fmt::format("the dynamic meshes only: {} of {} triangles (the static part is kept)",
                        dynamicTriangleCount(*m_scene), m_scene->triangleCount());
    update.unchangedReason = voxelsUnchangedReason(needs, m_options.cone);
    m_volume->updateVoxels(m_gpuScene, update, m_plan, &m_timer);
    m_shadowMaps.run(needs, *m_scene, m_options.cone, m_options.skipUnneeded, m_gpuScene, m_plan,
                     &m_timer);
    // The lights injected: with their shadow maps when those are current.
    const bool lit = relight.inject && !relight.opacityOnly && !m_scene->lights.empty();
    RelightLights lights;
    std::vector<GpuLight> unshadowed;
    if (lit) {
        lights.shadowMaps = m_shadowMaps.currentMaps();
        if (lights.shadowMaps == nullptr)
            unshadowed = toGpuLights(*m_scene);
        lights.lights = lights.shadowMaps != nullptr
                            ? std::span<const GpuLight>(lights.shadowMaps->lights())
                            : std::span<const GpuLight>(unshadowed);
    }
    m_volume->relight(relight, lights, m_options.cone, m_options.bounces, m_plan, &m_timer);
}

// The structures no stage of this frame read, and what they would take.
void RenderPipeline::noteMemoryLeftOut(const FrameNeeds& needs) {
    m_leftOut.clear();
    m_volume->noteMemoryLeftOut(m_leftOut, noVoxelsReason(m_options.cone),
                                hasVoxelEmission(*m_scene));
    if (!m_scene->lights.empty() && !m_shadowMaps.maps().allocated() && !needs.shadowMaps)
        m_leftOut.push_back({"shadow_maps",
                             ShadowMapStage::bytesFor(m_scene->lights, m_options.shadow),
                             m_plan.decision(stage::kShadowMaps).reason, ""});
}

void RenderPipeline::runConeTrace(const FrameNeeds& needs) {
    const ConeTraceOptions cone = traceOptions(needs, m_options.cone);
    const bool filtered = IndirectFilterStage::needed(cone);
    planTraceStages(needs, m_options.cone, cone, *m_scene, filtered, m_plan);
    // The light records the shading reads; with shadow maps when they are current.
    const ShadowMapStage* shadowMaps = m_shadowMaps.currentMaps();
    const std::vector<GpuLight> lights =
        shadowMaps != nullptr ? shadowMaps->lights() : toGpuLights(*m_scene);
    if (!lights.empty())
        m_lights = GlBuffer::fromValues("render.lights", std::span<const GpuLight>(lights), 0);
    if (cone.mode != ConeTraceMode::Voxels)
        m_gbuffer.run(m_gpuScene, m_camera, &m_timer);
    const int lightCount = static_cast<int>(lights.size());
    if (!needs.voxels)
        m_coneTrace.runWithoutVoxels(*m_volume, cone, m_gbuffer, m_lights, lightCount, shadowMaps,
                                     m_camera, &m_timer);
    else
        m_coneTrace.run(cone, m_gbuffer, *m_volume, m_lights, lightCount, shadowMaps, m_camera,
                        &m_timer);
    if (filtered)
        m_indirectFilter.run(cone, m_gbuffer, m_coneTrace, m_camera,
                             static_cast<float>(m_volume->grid().voxelSize()), &m_timer);
    else
        m_indirectFilter.resetHistory();  // a frame without the gather breaks the sequence
}

void RenderPipeline::renderFrame() {
    // Progress for the long first frame only: later frames stay quiet.
    m_plan.begin(m_frames == 0 ? m_scene->name : std::string());
    const VoxelGridMap& grid = m_volume->grid();
    const int levels = std::bit_width(static_cast<unsigned>(grid.resolution()));
    const FrameNeeds needs =
        frameNeeds(*m_scene, m_options.cone, m_options.inject, m_options.skipUnneeded, levels,
                   grid.voxelSize(), grid.extent());
    const Revoxelize revoxelize =
        planRevoxelize(needs, m_geometryDirty, m_dynamic.moved(), m_options.dynamicUpdate);
    const RelightPlan relight = planRelight(needs, revoxelize != Revoxelize::None, m_radiance,
                                            *m_scene, m_options, *m_volume);
    runVolumeStages(needs, revoxelize, relight);
    if (revoxelize != Revoxelize::None) {
        m_geometryDirty = false;
        m_dynamic.clear();
    }
    noteRelight(m_radiance, relight, *m_scene, m_options, *m_volume);
    runConeTrace(needs);
    noteMemoryLeftOut(needs);
    m_timer.collect(false);
    ++m_frames;
}

nlohmann::json RenderPipeline::memoryBytes() const {
    nlohmann::json memory = {{"scene", m_gpuScene.bytes()}};
    m_volume->addMemoryBytes(memory);
    memory["shadow_maps"] = m_shadowMaps.maps().bytes();
    memory["gbuffer"] = m_gbuffer.bytes();
    if (m_indirectFilter.bytes() > 0)
        memory["indirect_filter_history"] = m_indirectFilter.bytes();
    return memory;
}

std::size_t RenderPipeline::memoryTotalBytes() const {
    std::size_t bytes = 0;
    for (const nlohmann::json& value : memoryBytes())
        bytes += value.get<std::size_t>();
    return bytes;
}

Image RenderPipeline::readImage() const {
    const GlTexture& out = m_coneTrace.output();
    const std::vector<float> texels = out.downloadValues<float>(GL_RGBA, GL_FLOAT);
    Image image(m_options.width, m_options.height);
    std::memcpy(image.data(), texels.data(), texels.size() * sizeof(float));
    image.flipVertically();  // GL's row 0 is the bottom
    return image;
}

// The report's layout (docs/schemas/render_report.schema.json): raised when a field changes
// meaning or goes; fields may be added within a version.
// 2: the octree's bytes_per_occupied_voxel counts its injected radiance, as svogi bench's does.
constexpr int kRenderReportSchemaVersion = 2;

nlohmann::json RenderPipeline::report() {
    m_timer.collect(true);
    nlohmann::json plan = nlohmann::json::array();
    for (const StageDecision& d : m_plan.decisions()) {
        nlohmann::json entry = {{"stage", d.stage}, {"ran", d.ran}, {"reason", describe(d.reason)}};
        if (!d.detail.empty())
            entry["detail"] = d.detail;
        plan.push_back(entry);
    }
    nlohmann::json leftOut = nlohmann::json::array();
    for (const MemoryLeftOut& m : m_leftOut)
        leftOut.push_back({{"structure", m.structure},
                           {"bytes", m.bytes ? nlohmann::json(*m.bytes) : nlohmann::json()},
                           {"reason", describe(m)}});
    const nlohmann::json sceneStats = describeScene(*m_scene);
    const nlohmann::json memory = memoryBytes();
    const nlohmann::json volume = m_volume->report();
    const VoxelGridMap& g = m_volume->grid();
    return {{"schema_version", kRenderReportSchemaVersion},
            {"options", m_options.toJson()},
            {"scene",
             {{"name", sceneStats["name"]},
              {"source", sceneStats["source"]},
              {"triangles", sceneStats["triangles"]},
              {"degenerate_triangles", sceneStats["degenerate_triangles"]},
              {"duplicate_triangles", sceneStats["duplicate_triangles"]},
              {"repeated_triangles_not_drawn", m_gpuScene.repeatedTriangles()},
              {"materials", sceneStats["materials"].size()},
              {"lights", sceneStats["lights"].size()}}},
            {"frames", m_frames},
            {"stage_plan", plan},
            {"memory_left_out", leftOut},
            {"timings", m_timer.toJson()},
            {"memory_bytes", memory},
            {"volume", volume},
            {"grid",
             {{"resolution", g.resolution()},
              {"voxel_size", g.voxelSize()},
              {"origin", {g.origin().x, g.origin().y, g.origin().z}}}}};
}

}  // namespace svogi
