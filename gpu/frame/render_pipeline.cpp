#include "gpu/frame/render_pipeline.hpp"
#include "core/stage_names.hpp"

#include "core/dynamic_objects.hpp"
#include "core/error.hpp"
#include "core/scene_lighting.hpp"
#include "core/scene_report.hpp"
#include "gpu/dense/dense_frame_volume.hpp"
#include "gpu/frame/volume_registry.hpp"
#include "gpu/octree/octree_frame_volume.hpp"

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
    : m_scene(validated(scene)),
      m_options(validated(options)),
      m_viewCamera(selectCamera(scene, options.camera)),
      m_camera(makeCameraMatrices(m_viewCamera, options.width, options.height)),
      m_gpuScene(scene),
      m_shadowMaps(shadowMapOptions(options)),
      m_gbuffer(options.width, options.height),
      m_coneTrace(options.width, options.height) {
    m_volume = makeFrameVolume(m_scene, m_options);
    m_dynamicOffsets.assign(m_scene.meshes.size(), glm::vec3(0.0f));
}

RenderPipeline::~RenderPipeline() = default;

void RenderPipeline::translateDynamic(std::size_t mesh, const glm::vec3& delta) {
    SVOGI_CHECK(mesh < m_scene.meshes.size(), "mesh {} does not exist (the scene has {})", mesh,
                m_scene.meshes.size());
    Mesh& m = m_scene.meshes[mesh];
    SVOGI_CHECK(m.dynamic, "mesh '{}' is static: only dynamic meshes move (--dynamic {})", m.name,
                m.name);
    SVOGI_CHECK(std::isfinite(delta.x) && std::isfinite(delta.y) && std::isfinite(delta.z),
                "mesh '{}': the move is not finite", m.name);
    // The voxels the mesh leaves and those it enters change.
    m_dynamicRegion.expand(m.bounds());
    translateMesh(m, delta);
    m_dynamicRegion.expand(m.bounds());
    m_dynamicOffsets[mesh] += delta;
    m_gpuScene.updatePositions(m_scene, mesh);
    m_dynamicMoved = true;
    m_radiance.lightsDirty = m_shadowMapsDirty = m_shadowGeometryDirty = true;
}

void RenderPipeline::setDynamicOffset(const glm::vec3& offset) {
    for (const std::size_t mesh : dynamicMeshIndices(m_scene))
        if (offset != m_dynamicOffsets[mesh])
            translateDynamic(mesh, offset - m_dynamicOffsets[mesh]);
}

glm::vec3 RenderPipeline::dynamicOffset(std::size_t mesh) const {
    SVOGI_CHECK(mesh < m_dynamicOffsets.size(), "mesh {} does not exist (the scene has {})", mesh,
                m_dynamicOffsets.size());
    return m_dynamicOffsets[mesh];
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
    const auto* dense = dynamic_cast<const DenseFrameVolume*>(m_volume.get());
    SVOGI_CHECK(dense != nullptr, "the pipeline renders with the octree, not the dense volume");
    return dense->volume();
}

const OctreeVolume& RenderPipeline::octree() const {
    const auto* octree = dynamic_cast<const OctreeFrameVolume*>(m_volume.get());
    SVOGI_CHECK(octree != nullptr, "the pipeline renders with the dense volume, not the octree");
    return octree->octree();
}

// Shadow maps: only when a light's shadows are read (frame_needs.hpp) and a light or the
// geometry changed since they were made.
void RenderPipeline::runShadowMaps(const FrameNeeds& needs) {
    const bool run = needs.shadowMaps && m_shadowMapsDirty;
    std::string reason = "no light moved";
    if (m_scene.lights.empty())
        reason = "the scene has no lights";
    else if (!needs.shadowMaps)
        reason =
            fmt::format("no light's shadows are read: the direct light {}, and the voxels {}",
                        !needs.directLight ? "is not shown"
                        : m_options.cone.mode == ConeTraceMode::Phong
                            ? "is local Phong, unshadowed"
                            : fmt::format("has shadows {}", toString(m_options.cone.directShadows)),
                        !needs.voxels     ? "are not read"
                        : !needs.radiance ? "need only opacity"
                                          : "are lit without shadows");
    if (!run) {
        m_plan.decide(stage::kShadowMaps, false, reason);
        return;
    }
    // Over unchanged geometry, only the lights that differ from those of the maps draw theirs.
    const bool partial = m_options.skipUnneeded && !m_shadowGeometryDirty;
    m_shadowMaps.run(
        m_scene.lights, m_scene.bounds(), m_gpuScene, &m_timer,
        partial ? std::span<const Light>(m_shadowMapLights) : std::span<const Light>());
    const int drawn = m_shadowMaps.renderedLightCount();
    const int total = static_cast<int>(m_scene.lights.size());
    m_plan.decide(stage::kShadowMaps, true, "",
                  drawn < total ? fmt::format("{} of {} lights' maps: the others did not change",
                                              drawn, total)
                                : std::string());
    m_shadowMapLights = m_scene.lights;
    m_shadowMapsDirty = m_shadowGeometryDirty = false;
}

// What a dynamic update voxelizes, for the stage plan.
std::string RenderPipeline::dynamicDetail() const {
    const std::size_t dynamic = dynamicTriangleCount(m_scene);
    return fmt::format("the dynamic meshes only: {} of {} triangles (the static part is kept)",
                       dynamic, m_scene.triangleCount());
}

// The volume's voxel stages, the shadow maps they may need, then its light stages.
void RenderPipeline::runVolumeStages(const FrameNeeds& needs, Revoxelize revoxelize,
                                     const RelightPlan& relight) {
    VoxelUpdate update;
    update.what = revoxelize;
    update.dynamicRegion = m_dynamicRegion;
    update.dynamicMoved = m_dynamicMoved;
    if (revoxelize == Revoxelize::Dynamic)
        update.dynamicDetail = dynamicDetail();
    update.unchangedReason =
        needs.voxels ? "nothing moved since the last voxelization" : noVoxelsReason(m_options.cone);
    m_volume->updateVoxels(m_gpuScene, update, m_plan, &m_timer);
    runShadowMaps(needs);
    RelightLights lights;
    lights.lit = relight.inject && !relight.opacityOnly && !m_scene.lights.empty();
    std::vector<GpuLight> unshadowed;
    if (lights.lit && !m_shadowMapsDirty)
        lights.shadowMaps = &m_shadowMaps;
    else if (lights.lit)
        unshadowed = toGpuLights(m_scene);
    lights.unshadowed = unshadowed;
    m_volume->relight(relight, lights, m_options.cone, m_options.bounces, m_plan, &m_timer);
}

// The structures no stage of this frame read, and what they would take.
void RenderPipeline::noteMemoryLeftOut(const FrameNeeds& needs) {
    m_leftOut.clear();
    m_volume->noteMemoryLeftOut(m_leftOut, noVoxelsReason(m_options.cone),
                                hasVoxelEmission(m_scene));
    if (!m_scene.lights.empty() && !m_shadowMaps.allocated() && !needs.shadowMaps)
        m_leftOut.push_back({"shadow_maps",
                             ShadowMapStage::bytesFor(m_scene.lights, m_options.shadow),
                             m_plan.decision(stage::kShadowMaps).reason});
}

void RenderPipeline::runConeTrace(const FrameNeeds& needs) {
    ConeTraceOptions cone = m_options.cone;
    cone.specular = needs.glossy;
    cone.emission = needs.emission;
    cone.terms = {needs.directLight, needs.diffuseCones, needs.specularCone};
    const std::string omitted = modeOmits(cone.mode);
    const bool directShown = needs.directLight;
    const bool shadowed = directShown && cone.mode != ConeTraceMode::Phong;
    m_plan.decide(stage::kDirectLight, directShown, omitted);
    const std::string source =
        cone.directShadows == DirectShadows::None
            ? std::string("shadows are off (--shadows none)")
            : fmt::format("the shadows come from {} (--shadows {})",
                          cone.directShadows == DirectShadows::Cones ? "cones" : "the shadow maps",
                          toString(cone.directShadows));
    const std::string unshadowed = !directShown                        ? omitted
                                   : cone.mode == ConeTraceMode::Phong ? "mode phong is unshadowed"
                                                                       : source;
    m_plan.decide(stage::kShadowMapLookups,
                  shadowed && cone.directShadows == DirectShadows::ShadowMaps,
                  shadowed && m_scene.lights.empty() ? "the scene has no lights" : unshadowed);
    m_plan.decide(stage::kShadowCones, needs.shadowCones, unshadowed);
    m_plan.decide(stage::kDiffuseCones, needs.diffuseCones, omitted);
    m_plan.decide(stage::kSpecularCone, needs.specularCone,
                  !needs.glossy ? (m_options.cone.specular
                                       ? "no glossy material (all roughness 1, metallic 0)"
                                       : "disabled by option")
                                : omitted);
    m_plan.decide(stage::kEmission, needs.emission,
                  hasEmissiveMaterial(m_scene) ? "disabled by option" : "no emissive material");

    // The light records the shading reads; with shadow maps when they are current.
    const bool hasLights = !m_scene.lights.empty();
    const bool mapsCurrent = hasLights && !m_shadowMapsDirty && !m_shadowMaps.lights().empty();
    const std::vector<GpuLight> lights = mapsCurrent ? m_shadowMaps.lights() : toGpuLights(m_scene);
    if (!lights.empty())
        m_lights = GlBuffer::fromValues("render.lights", std::span<const GpuLight>(lights), 0);
    const bool gbufferNeeded = cone.mode != ConeTraceMode::Voxels;
    m_plan.decide(stage::kGBuffer, gbufferNeeded,
                  "mode voxels ray-marches the volume from the camera");
    if (gbufferNeeded)
        m_gbuffer.run(m_gpuScene, m_camera, &m_timer);
    m_plan.decide(stage::kConeTrace, true, "");
    const int lightCount = static_cast<int>(lights.size());
    const ShadowMapStage* shadowMaps = mapsCurrent ? &m_shadowMaps : nullptr;
    if (!needs.voxels)
        m_coneTrace.runWithoutVoxels(*m_volume, cone, m_gbuffer, m_lights, lightCount, shadowMaps,
                                     m_camera, &m_timer);
    else
        m_coneTrace.run(cone, m_gbuffer, *m_volume, m_lights, lightCount, shadowMaps, m_camera,
                        &m_timer);
    const bool filtered = IndirectFilterStage::needed(cone);
    m_plan.decide(stage::kIndirectFilter, filtered,
                  !cone.terms.diffuse      ? "no diffuse cones are traced"
                  : !cone.interleavedCones ? "interleaved cones are off (--no-interleaved-cones)"
                                           : "only modes gi, indirect and ao gather diffuse light");
    if (filtered)
        m_indirectFilter.run(cone, m_gbuffer, m_coneTrace, m_camera,
                             static_cast<float>(m_volume->grid().voxelSize()), &m_timer);
    else
        m_indirectFilter.resetHistory();  // a frame without the gather breaks the sequence
}

void RenderPipeline::renderFrame() {
    // Progress for the long first frame only: later frames stay quiet.
    m_plan.begin(m_frames == 0 ? m_scene.name : std::string());
    const VoxelGridMap& grid = m_volume->grid();
    const int levels = std::bit_width(static_cast<unsigned>(grid.resolution()));
    const FrameNeeds needs =
        frameNeeds(m_scene, m_options.cone, m_options.inject, m_options.skipUnneeded, levels,
                   grid.voxelSize(), grid.extent());
    const Revoxelize revoxelize =
        planRevoxelize(needs, m_geometryDirty, m_dynamicMoved, m_options.dynamicUpdate);
    const RelightPlan relight = planRelight(needs, revoxelize != Revoxelize::None, m_radiance,
                                            m_scene, m_options, *m_volume);
    runVolumeStages(needs, revoxelize, relight);
    if (revoxelize != Revoxelize::None) {
        m_geometryDirty = m_dynamicMoved = false;
        m_dynamicRegion = Bounds3f();
    }
    noteRelight(m_radiance, relight, m_scene, m_options, *m_volume);
    runConeTrace(needs);
    noteMemoryLeftOut(needs);
    m_timer.collect(false);
    ++m_frames;
}

nlohmann::json RenderPipeline::memoryBytes() const {
    nlohmann::json memory = {{"scene", m_gpuScene.bytes()}};
    m_volume->addMemoryBytes(memory);
    memory["shadow_maps"] = m_shadowMaps.bytes();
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

nlohmann::json RenderPipeline::report() {
    m_timer.collect(true);
    nlohmann::json plan = nlohmann::json::array();
    for (const StageDecision& d : m_plan.decisions()) {
        nlohmann::json entry = {{"stage", d.stage}, {"ran", d.ran}, {"reason", d.reason}};
        if (!d.detail.empty())
            entry["detail"] = d.detail;
        plan.push_back(entry);
    }
    nlohmann::json leftOut = nlohmann::json::array();
    for (const MemoryLeftOut& m : m_leftOut)
        leftOut.push_back({{"structure", m.structure},
                           {"bytes", m.bytes ? nlohmann::json(*m.bytes) : nlohmann::json()},
                           {"reason", m.reason}});
    const nlohmann::json sceneStats = describeScene(m_scene);
    const nlohmann::json memory = memoryBytes();
    const nlohmann::json volume = m_volume->report();
    const VoxelGridMap& g = m_volume->grid();
    return {{"options", m_options.toJson()},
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
