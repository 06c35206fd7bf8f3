#include "gpu/frame/render_pipeline.hpp"

#include "core/dynamic_objects.hpp"
#include "core/error.hpp"
#include "core/light_reach.hpp"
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

// Why a frame reads no voxel (frame_needs.hpp), for the stage plan.
std::string noVoxelsReason(const ConeTraceOptions& cone) {
    if (cone.mode == ConeTraceMode::Phong)
        return "mode phong reads no voxel";
    return fmt::format("mode {} with shadows {} reads no voxel", toString(cone.mode),
                       toString(cone.directShadows));
}

constexpr std::size_t kDefaultMemoryBudget = std::size_t{4} << 30;

std::size_t budgetOf(const RenderOptions& o) {
    return o.memoryBudgetBytes > 0 ? o.memoryBudgetBytes : kDefaultMemoryBudget;
}

// The shadow maps take the same budget as the voxel structures (each checks it alone).
ShadowMapOptions shadowMapOptions(const RenderOptions& o) {
    ShadowMapOptions s = o.shadow;
    s.memoryBudgetBytes = budgetOf(o);
    return s;
}

VoxelizeOptions voxelizeOptions(const RenderOptions& o) {
    VoxelizeOptions v;
    v.memoryBudgetBytes = budgetOf(o);
    v.mode = o.voxelize;
    v.method = o.voxelizer;
    return v;
}

// The grid around the scene, for a scene that float positions can hold at this resolution and
// shadow-map size (core/position_precision.hpp). A scene it cannot be placed around is its
// file's problem, so the error names the file.
VoxelGridMap gridAround(const Scene& scene, const RenderOptions& o) {
    try {
        // A dynamic object's sweep widens the grid (RenderOptions::gridBounds).
        Bounds3f bounds = scene.bounds();
        bounds.expand(o.gridBounds);
        const VoxelGridMap grid = VoxelGridMap::around(bounds, o.resolution);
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
    // Dynamic objects updated in part keep the static meshes' sums of the whole grid.
    const bool keepsStatic = hasDynamicMeshes(scene) && o.dynamicUpdate == DynamicUpdate::Partial;
    const std::size_t need =
        denseVolumeBytes(o.resolution, hasVoxelEmission(scene), o.mip.anisotropic) +
        vox.accumulatorBytesFor(o.resolution, hasVoxelEmission(scene)) +
        (keepsStatic
             ? VoxelizeStage::accumulatorBytes(o.resolution, hasVoxelEmission(scene), o.resolution)
             : 0);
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
    v.voxelizer = o.voxelizer;
    v.anisotropic = o.mip.anisotropic;
    v.keepStaticPart = o.dynamicUpdate == DynamicUpdate::Partial;
    return v;
}

}  // namespace

const char* toString(DynamicUpdate update) {
    return update == DynamicUpdate::Partial ? "partial" : "full";
}

DynamicUpdate parseDynamicUpdate(const std::string& name) {
    if (name == "partial")
        return DynamicUpdate::Partial;
    if (name == "full")
        return DynamicUpdate::Full;
    throw Error(
        fmt::format("--dynamic-update {}: unknown update (expected partial or full)", name));
}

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
    // The image's GPU targets: the G-buffer (RGBA32F position, three RGBA16F, DEPTH32F) and
    // the trace and its diffuse gather (RGBA32F each), gpu/frame/gbuffer.cpp and cone_trace.cpp;
    // past the budget the driver's failure would reach the user as an incomplete framebuffer.
    constexpr std::size_t kImageBytesPerPixel = 16 + 3 * 8 + 4 + 2 * 16;
    const std::size_t imageBytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * kImageBytesPerPixel;
    SVOGI_CHECK(imageBytes <= budgetOf(*this),
                "--size {}x{}: the G-buffer and the traced image need {:.1f} MiB of GPU memory, "
                "over the memory budget of {:.1f} MiB (--memory-budget): use a smaller --size",
                width, height, static_cast<double>(imageBytes) / 1048576.0,
                static_cast<double>(budgetOf(*this)) / 1048576.0);
    SVOGI_CHECK(shadow.resolution >= 1,
                "--shadow-res {}: the shadow map resolution must be at least 1 texel per side",
                shadow.resolution);
    cone.validate();
    SVOGI_CHECK(bounces >= 1 && bounces <= VoxelBounceStage::kMaxBounces,
                "--bounces {}: the voxels take 1 to {} bounces of light", bounces,
                VoxelBounceStage::kMaxBounces);
}

nlohmann::json RenderOptions::toJson() const {
    nlohmann::json json = {{"volume", toString(volume)},
                           {"resolution", resolution},
                           {"width", width},
                           {"height", height},
                           {"camera", camera},
                           {"memory_budget_bytes", budgetOf(*this)},
                           {"voxelize", voxelizeModeName(voxelize)},
                           {"voxelizer", voxelizeMethodName(voxelizer)},
                           {"cone_trace", cone.toJson()},
                           {"shadow_maps", shadow.toJson()},
                           {"inject_light", inject.toJson()},
                           {"mip_filter", mip.toJson()},
                           {"skip_unneeded", skipUnneeded},
                           {"bounces", bounces},
                           {"dynamic_update", toString(dynamicUpdate)}};
    if (!gridBounds.isEmpty())
        json["grid_bounds"] = {{"min", {gridBounds.min.x, gridBounds.min.y, gridBounds.min.z}},
                               {"max", {gridBounds.max.x, gridBounds.max.y, gridBounds.max.z}}};
    return json;
}

RenderPipeline::DensePath::DensePath(const Scene& scene, const RenderOptions& o)
    : voxelize(voxelizeOptions(o)),
      grid(checkedDenseGrid(scene, o, voxelize)),
      emission(hasVoxelEmission(scene)),
      budget(budgetOf(o)),
      anisotropic(o.mip.anisotropic),
      inject(o.inject),
      mipFilter(o.mip) {}

DenseVolume& RenderPipeline::DensePath::allocated() {
    if (!volume)
        volume = DenseVolume::allocate(grid, emission, budget, anisotropic);
    return *volume;
}

RenderPipeline::OctreePath::OctreePath(const Scene& scene, const RenderOptions& o)
    : volume(checkedOctreeGrid(scene, o), octreeOptions(o)), inject(o.inject) {}

RenderPipeline::RenderPipeline(const Scene& scene, const RenderOptions& options)
    : m_scene(validated(scene)),
      m_options(validated(options)),
      m_viewCamera(selectCamera(scene, options.camera)),
      m_camera(makeCameraMatrices(m_viewCamera, options.width, options.height)),
      m_gpuScene(scene),
      m_shadowMaps(shadowMapOptions(options)),
      m_gbuffer(options.width, options.height),
      m_coneTrace(options.width, options.height) {
    if (options.volume == VolumeKind::Dense)
        m_dense = std::make_unique<DensePath>(m_scene, m_options);
    else
        m_octree = std::make_unique<OctreePath>(m_scene, m_options);
    m_dynamicOffsets.assign(m_scene.meshes.size(), glm::vec3(0.0f));
}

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
    m_lightsDirty = m_shadowMapsDirty = m_shadowGeometryDirty = true;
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
    SVOGI_CHECK(m_dense != nullptr, "the pipeline renders with the octree, not the dense volume");
    SVOGI_CHECK(m_dense->volume.has_value(),
                "the dense volume is not allocated: no frame has read voxels yet");
    return *m_dense->volume;
}

const OctreeVolume& RenderPipeline::octree() const {
    SVOGI_CHECK(m_octree != nullptr, "the pipeline renders with the dense volume, not the octree");
    return m_octree->volume;
}

const VoxelGridMap& RenderPipeline::grid() const {
    return m_dense ? m_dense->grid : m_octree->volume.grid();
}

int RenderPipeline::volumeLevels() const {
    return std::bit_width(static_cast<unsigned>(grid().resolution()));
}

const StageDecision& RenderPipeline::decision(const std::string& stage) const {
    for (const StageDecision& d : m_plan)
        if (d.stage == stage)
            return d;
    throw Error(fmt::format("the last frame's plan has no stage '{}'", stage));
}

void RenderPipeline::decide(const std::string& stage, bool run, const std::string& reason,
                            const std::string& detail) {
    m_plan.push_back({stage, run, run ? std::string() : reason, run ? detail : std::string()});
    // Progress for the long first frame (voxelizing a large scene takes a while on llvmpipe),
    // at debug level (-v): a line per stage of every render is noise otherwise. Later frames
    // stay quiet.
    if (run && m_frames == 0)
        spdlog::debug("{}: {}", m_scene.name, stage);
}

RenderPipeline::RelightPlan RenderPipeline::planRelight(const FrameNeeds& needs,
                                                        bool revoxelize) const {
    RelightPlan r;
    // More bounces gather through every level, and spread a moved light everywhere.
    const bool bounces = m_options.bounces > 1;
    r.lastLevel = bounces ? std::max(volumeLevels() - 1, 0) : needs.coarsestLevel;
    r.bounceReason = "one bounce: the voxels hold the direct light (--bounces 1)";
    if (!needs.voxels) {
        r.injectReason = r.filterReason = noVoxelsReason(m_options.cone);
        return r;
    }
    const bool injected = m_filteredLevel >= 0 && !revoxelize;
    const nlohmann::json settings = {m_options.inject.toJson(), m_options.shadow.toJson()};
    if (!needs.radiance) {
        // Opacity is all mode ao reads, and no light changes it.
        r.inject = !injected;
        r.opacityOnly = true;
        r.injectReason = "mode ao reads only opacity, which no light changes";
    } else if (injected && !m_injectedOpacityOnly && !m_lightsDirty) {
        r.injectReason = "no light moved";
    } else {
        r.inject = true;
        // A moved light re-injects only the box it reached and reaches, when that is bounded
        // (core/light_reach.hpp): the other voxels' radiance cannot differ.
        if (injected && !m_injectedOpacityOnly && m_options.skipUnneeded && !bounces &&
            settings == m_injectedSettings) {
            if (const std::optional<Bounds3f> reach =
                    changedLightRegion(m_injectedLights, m_scene.lights)) {
                r.region = voxelBoxOf(grid(), *reach, 1);
                if (r.region.isEmpty()) {
                    r.inject = false;
                    r.injectReason = reach->isEmpty() ? "no light differs from the injected ones"
                                                      : "the lights that changed reach no voxel";
                } else {
                    const glm::ivec3 size = r.region.size();
                    const int n = grid().resolution();
                    r.injectDetail = fmt::format(
                        "{}x{}x{} voxels of {}^3 ({:.1f}%): the box the changed lights reach",
                        size.x, size.y, size.z, n,
                        100.0 * static_cast<double>(r.region.voxelCount()) /
                            static_cast<double>(VoxelBox::whole(n).voxelCount()));
                }
            }
        }
    }
    if (bounces) {
        r.bounce = r.inject && !r.opacityOnly;
        r.bounceReason = !needs.voxels   ? r.injectReason
                         : r.opacityOnly ? "mode ao reads only opacity"
                                         : "the radiance did not change";
    }
    if (r.inject && r.opacityOnly)
        r.injectDetail = "opacity only, without light: mode ao reads nothing else";
    if (r.inject) {
        r.filter = true;
    } else if (r.lastLevel > m_filteredLevel) {
        r.filter = true;  // a cone now reaches a level not filtered yet
    } else {
        r.filterReason = "the radiance did not change";
    }
    if (r.filter) {
        const int last = std::max(volumeLevels() - 1, 0);
        std::string levels;
        if (m_dense && r.lastLevel < last)
            levels =
                fmt::format("levels 1 to {} of {}: no cone reads a coarser one", r.lastLevel, last);
        std::string where;
        if (!r.region.isEmpty())
            where = m_dense ? "the texels above the injected box"
                            : "every node (the octree's filter is not limited to a region)";
        r.filterDetail = levels.empty() || where.empty() ? levels + where : levels + "; " + where;
    }
    return r;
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
        decide("shadow_maps", false, reason);
        return;
    }
    // Over unchanged geometry, only the lights that differ from those of the maps draw theirs.
    const bool partial = m_options.skipUnneeded && !m_shadowGeometryDirty;
    m_shadowMaps.run(
        m_scene.lights, m_scene.bounds(), m_gpuScene, &m_timer,
        partial ? std::span<const Light>(m_shadowMapLights) : std::span<const Light>());
    const int drawn = m_shadowMaps.renderedLightCount();
    const int total = static_cast<int>(m_scene.lights.size());
    decide("shadow_maps", true, "",
           drawn < total
               ? fmt::format("{} of {} lights' maps: the others did not change", drawn, total)
               : std::string());
    m_shadowMapLights = m_scene.lights;
    m_shadowMapsDirty = m_shadowGeometryDirty = false;
}

RenderPipeline::Revoxelize RenderPipeline::planRevoxelize(const FrameNeeds& needs) const {
    if (!needs.voxels)
        return Revoxelize::None;
    if (m_geometryDirty || (m_dynamicMoved && m_options.dynamicUpdate == DynamicUpdate::Full))
        return Revoxelize::Full;
    return m_dynamicMoved ? Revoxelize::Dynamic : Revoxelize::None;
}

// What a dynamic update voxelizes, for the stage plan.
std::string RenderPipeline::dynamicDetail() const {
    const std::size_t dynamic = dynamicTriangleCount(m_scene);
    return fmt::format("the dynamic meshes only: {} of {} triangles (the static part is kept)",
                       dynamic, m_scene.triangleCount());
}

void RenderPipeline::runDenseStages(const FrameNeeds& needs, Revoxelize revoxelize,
                                    const RelightPlan& relight) {
    DenseVolume* volume = needs.voxels ? &m_dense->allocated() : nullptr;
    std::string detail;
    if (revoxelize == Revoxelize::Full) {
        // A scene with dynamic meshes keeps its static sums for the partial updates.
        const bool keep =
            hasDynamicMeshes(m_scene) && m_options.dynamicUpdate == DynamicUpdate::Partial;
        m_dense->voxelize.run(m_gpuScene, *volume, &m_timer,
                              keep ? VoxelizeUpdate::KeepStatic : VoxelizeUpdate::Full);
        if (m_dynamicMoved && !keep)
            detail = "everything: a dynamic mesh moved (--dynamic-update full)";
    } else if (revoxelize == Revoxelize::Dynamic) {
        const VoxelBox box = voxelBoxOf(grid(), m_dynamicRegion, 1);
        m_dense->voxelize.run(m_gpuScene, *volume, &m_timer, VoxelizeUpdate::Dynamic, box);
        const int n = grid().resolution();
        const glm::ivec3 size = box.size();
        detail = fmt::format("{}; resolved {}x{}x{} voxels of {}^3, the box they left and entered",
                             dynamicDetail(), size.x, size.y, size.z, n);
    }
    decide(
        "voxelize", revoxelize != Revoxelize::None,
        needs.voxels ? "nothing moved since the last voxelization" : noVoxelsReason(m_options.cone),
        detail);
    runShadowMaps(needs);
    decide("inject_light", relight.inject, relight.injectReason, relight.injectDetail);
    decide("mip_filter", relight.filter, relight.filterReason, relight.filterDetail);
    if (relight.inject) {
        const bool lit = !relight.opacityOnly && !m_scene.lights.empty();
        if (lit && !m_shadowMapsDirty)
            m_dense->inject.run(*volume, m_shadowMaps, &m_timer, relight.region);
        else if (lit)
            m_dense->inject.run(*volume, toGpuLights(m_scene), nullptr, &m_timer, relight.region);
        else
            m_dense->inject.run(*volume, std::span<const GpuLight>(), nullptr, &m_timer,
                                relight.region);
    }
    if (relight.filter)
        m_dense->mipFilter.run(*volume, &m_timer,
                               MipFilterScope{relight.lastLevel, relight.region});
    decide("voxel_bounce", relight.bounce, relight.bounceReason,
           fmt::format("{} more bounces", m_options.bounces - 1));
    if (relight.bounce)
        m_bounce.run(*volume, m_dense->mipFilter, m_options.cone, m_options.bounces, &m_timer);
}

void RenderPipeline::runOctreeStages(const FrameNeeds& needs, Revoxelize revoxelize,
                                     const RelightPlan& relight) {
    const std::string unchanged =
        needs.voxels ? "nothing moved since the last voxelization" : noVoxelsReason(m_options.cone);
    OctreeVolume& octree = m_octree->volume;
    // A partial update needs a build that kept the static fragments (full mode keeps none).
    if (revoxelize == Revoxelize::Dynamic && !octree.hasDynamicPart())
        revoxelize = Revoxelize::Full;
    const bool ran = revoxelize != Revoxelize::None;
    const bool dynamic = revoxelize == Revoxelize::Dynamic;
    decide("voxelize_fragments", ran, unchanged, dynamic ? dynamicDetail() : std::string());
    // What each structure stage did in a dynamic update (OctreeVolume::updateDynamic).
    const std::pair<const char*, const char*> structureStages[] = {
        {"octree_build", "the dynamic fragments inserted into the kept static octree"},
        {"octree_leaves", "the dynamic fragments added to the static leaves' kept sums"},
        {"octree_neighbours", "the cells and brick pointers of the whole tree"}};
    for (const auto& [stage, part] : structureStages)
        decide(stage, ran, unchanged, dynamic ? part : std::string());
    if (revoxelize == Revoxelize::Full)
        octree.build(m_gpuScene, &m_timer);
    else if (dynamic)
        octree.updateDynamic(m_gpuScene, &m_timer);
    runShadowMaps(needs);
    decide("octree_inject", relight.inject, relight.injectReason, relight.injectDetail);
    decide("octree_filter", relight.filter, relight.filterReason, relight.filterDetail);
    OctreeInjectStage& inject = m_octree->inject;
    if (relight.inject) {
        const bool lit = !relight.opacityOnly && !m_scene.lights.empty();
        const OctreeBuildStage& nodes = octree.octree();
        if (lit && !m_shadowMapsDirty)
            inject.run(nodes, octree.neighbours(), octree.leaves(), octree.grid(), m_shadowMaps,
                       &m_timer, relight.region);
        else
            inject.run(
                nodes, octree.neighbours(), octree.leaves(), octree.grid(),
                lit ? std::span<const GpuLight>(toGpuLights(m_scene)) : std::span<const GpuLight>(),
                nullptr, &m_timer, relight.region);
    }
    if (relight.filter)
        octree.filter(inject.radiance(), &m_timer);
    decide("voxel_bounce", relight.bounce, relight.bounceReason,
           fmt::format("{} more bounces", m_options.bounces - 1));
    if (relight.bounce)
        m_bounce.run(octree, inject.radiance(), m_options.cone, m_options.bounces, &m_timer);
}

// What the radiance holds after this frame's light stages.
void RenderPipeline::noteRelight(const RelightPlan& relight) {
    if (relight.inject) {
        m_injectedOpacityOnly = relight.opacityOnly;
        if (!relight.opacityOnly) {
            m_injectedLights = m_scene.lights;
            m_injectedSettings = {m_options.inject.toJson(), m_options.shadow.toJson()};
            m_lightsDirty = false;
        }
    } else if (!relight.opacityOnly && !relight.injectReason.empty() &&
               relight.injectReason != noVoxelsReason(m_options.cone)) {
        // Nothing the changed lights reach: the radiance is current for them.
        m_injectedLights = m_scene.lights;
        m_lightsDirty = false;
    }
    if (relight.filter) {
        const int level = m_dense ? relight.lastLevel : volumeLevels() - 1;
        m_filteredLevel = relight.inject && !relight.region.isEmpty() && m_filteredLevel >= 0
                              ? std::min(m_filteredLevel, level)
                              : level;
    }
}

// The structures no stage of this frame read, and what they would take.
void RenderPipeline::noteMemoryLeftOut(const FrameNeeds& needs) {
    m_leftOut.clear();
    const int n = grid().resolution();
    const auto voxels =
        static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    if (m_dense && !m_dense->volume) {
        const std::size_t bytes = denseVolumeBytes(n, m_dense->emission, m_dense->anisotropic) +
                                  m_dense->voxelize.accumulatorBytesFor(n, m_dense->emission);
        m_leftOut.push_back({"dense_volume", bytes, noVoxelsReason(m_options.cone)});
    }
    if (m_octree && m_octree->volume.levelCount() == 0)
        m_leftOut.push_back({"octree_volume", std::nullopt,
                             noVoxelsReason(m_options.cone) + " (the octree is sized when built)"});
    if (!hasVoxelEmission(m_scene)) {
        const std::string reason = "no material of the voxels emits";
        if (m_dense) {
            // RGBA16F per voxel, and the voxelizer's emission sums.
            const std::size_t accumulator = m_dense->voxelize.accumulatorBytesFor(n, true) -
                                            m_dense->voxelize.accumulatorBytesFor(n, false);
            m_leftOut.push_back({"emission_voxels", voxels * 8 + accumulator, reason});
        } else if (m_octree->volume.levelCount() > 0) {
            // Two words of packed fp16 per leaf slot (packLeafEmission).
            m_leftOut.push_back(
                {"emission_voxels",
                 static_cast<std::size_t>(m_octree->volume.leaves().leafCount()) * 8, reason});
        }
    }
    if (!m_scene.lights.empty() && !m_shadowMaps.allocated() && !needs.shadowMaps)
        m_leftOut.push_back({"shadow_maps",
                             ShadowMapStage::bytesFor(m_scene.lights, m_options.shadow),
                             decision("shadow_maps").reason});
}

void RenderPipeline::runConeTrace(const FrameNeeds& needs) {
    ConeTraceOptions cone = m_options.cone;
    cone.specular = needs.glossy;
    cone.emission = needs.emission;
    cone.terms = {needs.directLight, needs.diffuseCones, needs.specularCone};
    const std::string omitted = modeOmits(cone.mode);
    const bool directShown = needs.directLight;
    const bool shadowed = directShown && cone.mode != ConeTraceMode::Phong;
    decide("direct_light", directShown, omitted);
    const std::string source =
        cone.directShadows == DirectShadows::None
            ? std::string("shadows are off (--shadows none)")
            : fmt::format("the shadows come from {} (--shadows {})",
                          cone.directShadows == DirectShadows::Cones ? "cones" : "the shadow maps",
                          toString(cone.directShadows));
    const std::string unshadowed = !directShown                        ? omitted
                                   : cone.mode == ConeTraceMode::Phong ? "mode phong is unshadowed"
                                                                       : source;
    decide("shadow_map_lookups", shadowed && cone.directShadows == DirectShadows::ShadowMaps,
           shadowed && m_scene.lights.empty() ? "the scene has no lights" : unshadowed);
    decide("shadow_cones", needs.shadowCones, unshadowed);
    decide("diffuse_cones", needs.diffuseCones, omitted);
    decide("specular_cone", needs.specularCone,
           !needs.glossy
               ? (m_options.cone.specular ? "no glossy material (all roughness 1, metallic 0)"
                                          : "disabled by option")
               : omitted);
    decide("emission", needs.emission,
           hasEmissiveMaterial(m_scene) ? "disabled by option" : "no emissive material");

    // The light records the shading reads; with shadow maps when they are current.
    const bool hasLights = !m_scene.lights.empty();
    const bool mapsCurrent = hasLights && !m_shadowMapsDirty && !m_shadowMaps.lights().empty();
    const std::vector<GpuLight> lights = mapsCurrent ? m_shadowMaps.lights() : toGpuLights(m_scene);
    if (!lights.empty())
        m_lights = GlBuffer::fromValues("render.lights", std::span<const GpuLight>(lights), 0);
    const bool gbufferNeeded = cone.mode != ConeTraceMode::Voxels;
    decide("gbuffer", gbufferNeeded, "mode voxels ray-marches the volume from the camera");
    if (gbufferNeeded)
        m_gbuffer.run(m_gpuScene, m_camera, &m_timer);
    decide("cone_trace", true, "");
    const int lightCount = static_cast<int>(lights.size());
    const ShadowMapStage* shadowMaps = mapsCurrent ? &m_shadowMaps : nullptr;
    if (!needs.voxels)
        m_coneTrace.runWithoutVoxels(m_dense != nullptr, cone, m_gbuffer, grid(), m_lights,
                                     lightCount, shadowMaps, m_camera, &m_timer);
    else if (m_dense)
        m_coneTrace.run(cone, m_gbuffer, *m_dense->volume, m_lights, lightCount, shadowMaps,
                        m_camera, &m_timer);
    else
        m_coneTrace.run(cone, m_gbuffer, m_octree->volume, m_lights, lightCount, shadowMaps,
                        m_camera, &m_timer);
    const bool filtered = IndirectFilterStage::needed(cone);
    decide("indirect_filter", filtered,
           !cone.terms.diffuse      ? "no diffuse cones are traced"
           : !cone.interleavedCones ? "interleaved cones are off (--no-interleaved-cones)"
                                    : "only modes gi, indirect and ao gather diffuse light");
    if (filtered)
        m_indirectFilter.run(cone, m_gbuffer, m_coneTrace, m_camera,
                             static_cast<float>(grid().voxelSize()), &m_timer);
    else
        m_indirectFilter.resetHistory();  // a frame without the gather breaks the sequence
}

void RenderPipeline::renderFrame() {
    m_plan.clear();
    const double h = grid().voxelSize();
    const FrameNeeds needs = frameNeeds(m_scene, m_options.cone, m_options.inject,
                                        m_options.skipUnneeded, volumeLevels(), h, grid().extent());
    const Revoxelize revoxelize = planRevoxelize(needs);
    const RelightPlan relight = planRelight(needs, revoxelize != Revoxelize::None);
    if (m_dense)
        runDenseStages(needs, revoxelize, relight);
    else
        runOctreeStages(needs, revoxelize, relight);
    if (revoxelize != Revoxelize::None) {
        m_geometryDirty = m_dynamicMoved = false;
        m_dynamicRegion = Bounds3f();
    }
    noteRelight(relight);
    runConeTrace(needs);
    noteMemoryLeftOut(needs);
    m_timer.collect(false);
    ++m_frames;
}

nlohmann::json RenderPipeline::memoryBytes() const {
    nlohmann::json memory = {{"scene", m_gpuScene.bytes()}};
    if (m_dense) {
        memory["dense_volume"] = m_dense->volume ? m_dense->volume->bytes() : 0;
        const std::size_t kept = m_dense->voxelize.staticSumsBytes();
        memory["voxelize_accumulator"] = m_dense->voxelize.bytes() - kept;
        if (kept > 0)
            memory["voxelize_static_sums"] = kept;  // dynamic objects: the static part's sums
    } else {
        memory["octree_volume"] = m_octree->volume.bytes();
        memory["octree_inject"] = m_octree->inject.bytes();
    }
    memory["shadow_maps"] = m_shadowMaps.bytes();
    memory["voxel_bounce"] = m_bounce.bytes();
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
    for (const StageDecision& d : m_plan) {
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
    nlohmann::json volume;
    if (m_dense)
        volume = m_dense->volume ? m_dense->volume->memoryReport()
                                 : nlohmann::json{{"kind", "dense"}, {"allocated", false}};
    else
        volume = m_octree->volume.report();
    const VoxelGridMap& g = grid();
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
