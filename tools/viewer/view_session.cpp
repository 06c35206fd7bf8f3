#include "tools/viewer/view_session.hpp"

#include "core/error.hpp"
#include "core/scene/dynamic_objects.hpp"
#include "core/scene/scene_lighting.hpp"
#include "core/setting_names.hpp"
#include "gpu/frame/render_settings.hpp"
#include "gpu/platform/gl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace svogi::viewer {

namespace {

// The viewer's own settings parse as the table's do (gpu/frame/render_settings.hpp).
float toFloat(const std::string& key, const std::string& value) {
    return parseSettingNumber(key, value);
}

int toInt(const std::string& key, const std::string& value) {
    return parseSettingInteger(key, value);
}

glm::vec3 toVec3(const std::string& key, const std::string& value) {
    glm::vec3 v(0.0f);
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = value.find(',', start);
        SVOGI_CHECK((i < 2) == (comma != std::string::npos), "set {} {}: expected X,Y,Z", key,
                    value);
        v[i] = toFloat(key, value.substr(start, comma == std::string::npos ? std::string::npos
                                                                           : comma - start));
        start = comma + 1;
    }
    return v;
}

bool toSwitch(const std::string& key, const std::string& value) {
    return parseSettingSwitch(key, value);
}

// "light.2.radius" -> (2, "radius"), for a prefix "light".
bool indexed(const std::string& key, const char* prefix, std::size_t count, std::size_t& index,
             std::string& field) {
    const std::string p = std::string(prefix) + ".";
    if (key.rfind(p, 0) != 0)
        return false;
    const std::size_t dot = key.find('.', p.size());
    SVOGI_CHECK(dot != std::string::npos, "set {}: expected {}.INDEX.FIELD", key, prefix);
    const int i = toInt(key, key.substr(p.size(), dot - p.size()));
    SVOGI_CHECK(i >= 0 && static_cast<std::size_t>(i) < count,
                "set {}: the scene has {} {}s (indices 0 to {})", key, count, prefix,
                static_cast<int>(count) - 1);
    index = static_cast<std::size_t>(i);
    field = key.substr(dot + 1);
    return true;
}

// The direction a sun travels, from where it stands (azimuth, elevation in degrees).
glm::vec3 sunDirection(float azimuthDeg, float elevationDeg) {
    return makeSun(azimuthDeg, elevationDeg, 1.0f).direction;
}

}  // namespace

ViewSession::ViewSession(const Scene& scene, const ViewSessionOptions& options)
    : m_sharedScene(std::make_shared<Scene>(scene)),
      m_scene(*m_sharedScene),
      m_options(options),
      m_camera(selectCamera(scene, options.render.camera)),
      m_bounds(scene.bounds()) {
    m_scene.validate();
    m_options.render.validate();
    SVOGI_CHECK(m_options.movingScale > 0.0f && m_options.movingScale <= 1.0f,
                "--moving-scale {}: expected a fraction in (0, 1]", m_options.movingScale);
}

std::unique_ptr<RenderPipeline>& ViewSession::slot(VolumeKind kind) {
    return kind == VolumeKind::Dense ? m_dense : m_octree;
}

bool ViewSession::hasPipeline(VolumeKind kind) const {
    return (kind == VolumeKind::Dense ? m_dense : m_octree) != nullptr;
}

RenderPipeline& ViewSession::pipeline(VolumeKind kind) {
    std::unique_ptr<RenderPipeline>& p = slot(kind);
    SVOGI_CHECK(p != nullptr, "the viewer shows no {} pipeline", toString(kind));
    return *p;
}

void ViewSession::setFullSize(int width, int height) {
    SVOGI_CHECK(width >= 1 && height >= 1, "image size {}x{} is not positive", width, height);
    if (width == m_options.render.width && height == m_options.render.height)
        return;
    m_options.render.width = width;
    m_options.render.height = height;
    markChanged(Change::Camera);
    m_why = "window resized";
}

std::pair<int, int> ViewSession::movingSize() const {
    const int w = m_options.render.width, h = m_options.render.height;
    const float s = std::min(1.0f, std::max({m_options.movingScale, 320.0f / static_cast<float>(w),
                                             180.0f / static_cast<float>(h)}));
    return {std::max(1, static_cast<int>(std::lround(static_cast<float>(w) * s))),
            std::max(1, static_cast<int>(std::lround(static_cast<float>(h) * s)))};
}

void ViewSession::apply(const ViewCommand& c) {
    try {
        switch (c.kind) {
            case ViewCommandKind::Orbit:
                m_camera.orbit(c.values[0], c.values[1], pivotOf(c));
                break;
            case ViewCommandKind::Look:
                m_camera.look(c.values[0], c.values[1]);
                break;
            case ViewCommandKind::Move:
                m_camera.move(c.values[0], c.values[1], c.values[2]);
                break;
            case ViewCommandKind::Dolly:
                m_camera.dolly(c.values[0], pivotOf(c));
                break;
            case ViewCommandKind::Camera:
                SVOGI_CHECK(static_cast<std::size_t>(c.count) < m_scene.cameras.size() ||
                                (c.count == 0 && m_scene.cameras.empty()),
                            "camera {}: the scene has {} cameras", c.count, m_scene.cameras.size());
                m_camera.setStart(selectCamera(m_scene, c.count));
                break;
            case ViewCommandKind::Reset:
                m_camera.reset();
                break;
            case ViewCommandKind::Set:
                set(c.key, c.value);
                return;
            case ViewCommandKind::Drag:
                drag(c.key, glm::vec3(c.values[0], c.values[1], c.values[2]));
                return;
            default:
                throw Error(
                    fmt::format("{} is not a camera move or a setting", formatViewCommand(c)));
        }
    } catch (const Error& e) {
        if (c.source.empty())
            throw;
        throw Error(fmt::format("{}: {}", c.source, e.what()));
    }
    markChanged(Change::Camera);
    m_why = "camera moved";
}

glm::vec3 ViewSession::pivotOf(const ViewCommand& c) const {
    return c.hasPivot ? glm::vec3(c.pivot[0], c.pivot[1], c.pivot[2])
                      : m_camera.defaultPivot(m_bounds);
}

std::optional<glm::vec3> ViewSession::surfaceAt(float x, float y) const {
    const RenderPipeline* p = nullptr;
    for (const VolumeKind kind : {VolumeKind::Dense, VolumeKind::Octree})
        if (p == nullptr && (m_options.split || m_options.render.volume == kind) && slot(kind))
            p = slot(kind).get();
    if (p == nullptr || m_last.width == 0 || !(x >= 0.0f && x < 1.0f && y >= 0.0f && y < 1.0f))
        return std::nullopt;
    // The G-buffer of the last frame (the reduced one while moving); its row 0 is the bottom.
    const GBufferStage& g = p->gbuffer();
    const int px = std::min(g.width() - 1, static_cast<int>(x * static_cast<float>(g.width())));
    const int py =
        std::min(g.height() - 1, static_cast<int>((1.0f - y) * static_cast<float>(g.height())));
    glm::vec4 texel(0.0f);
    glGetTextureSubImage(g.position().id(), 0, px, py, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof texel,
                         &texel);
    if (texel.w != 1.0f)
        return std::nullopt;  // no surface there: the background
    return glm::vec3(texel);
}

glm::vec3 ViewSession::pivotAt(float x, float y) const {
    return surfaceAt(x, y).value_or(m_camera.defaultPivot(m_bounds));
}

std::vector<std::string> ViewSession::dynamicMeshNames() const {
    std::vector<std::string> names;
    for (const std::size_t i : dynamicMeshIndices(m_scene))
        if (std::find(names.begin(), names.end(), m_scene.meshes[i].name) == names.end())
            names.push_back(m_scene.meshes[i].name);
    return names;
}

void ViewSession::drag(const std::string& mesh, const glm::vec3& delta) {
    // Every dynamic mesh of that name moves (a glTF mesh's instances share it).
    std::vector<std::size_t> moved;
    for (const std::size_t i : dynamicMeshIndices(m_scene))
        if (m_scene.meshes[i].name == mesh)
            moved.push_back(i);
    if (moved.empty()) {
        std::string names;
        for (const std::string& n : dynamicMeshNames())
            names += (names.empty() ? "" : ", ") + n;
        throw Error(fmt::format("drag {}: no dynamic mesh of that name ({})", mesh,
                                names.empty() ? "the scene has none: mark one with --dynamic NAME"
                                              : "dynamic meshes: " + names));
    }
    for (const std::size_t i : moved) {
        const Bounds3f left = m_scene.meshes[i].bounds();
        translateMesh(m_scene.meshes[i], delta);
        for (auto* p : {&m_dense, &m_octree})
            if (*p)
                (*p)->dynamicMeshMoved(i, left, delta);
    }
    m_bounds = m_scene.bounds();
    m_dirty = true;
    m_why = fmt::format("dragged {}", mesh);
}

std::string ViewSession::settingName(std::string_view key, std::string_view value) const {
    if (std::find(m_setKeys.begin(), m_setKeys.end(), key) == m_setKeys.end())
        return flagName(key, value);
    return fmt::format("set {}{}{}", key, value.empty() ? "" : " ", value);
}

SettingNamer ViewSession::namer() const {
    return [this](std::string_view k, std::string_view v) { return settingName(k, v); };
}

std::string ViewSession::reasonWords(const SkipReason& reason) const {
    const SettingNamerScope names(namer());
    return describe(reason);
}

void ViewSession::set(const std::string& key, const std::string& value) {
    std::vector<std::string> keysBefore = m_setKeys;
    if (std::find(m_setKeys.begin(), m_setKeys.end(), key) == m_setKeys.end())
        m_setKeys.push_back(key);
    const SettingNamerScope names(namer());
    // A bad value leaves the session as it was: what a setting can change (the options, the
    // lights and the materials; never the meshes or textures) is kept to put back.
    std::vector<Light> lightsBefore = m_scene.lights;
    std::vector<Material> materialsBefore = m_scene.materials;
    const ViewSessionOptions optionsBefore = m_options;
    Change change = Change::None;
    try {
        change = applySetting(key, value);
        m_options.render.validate();
        m_scene.validate();
    } catch (...) {
        m_scene.lights = std::move(lightsBefore);
        m_scene.materials = std::move(materialsBefore);
        m_options = optionsBefore;
        m_setKeys = std::move(keysBefore);
        throw;
    }
    markChanged(change);
    m_why = fmt::format("set {} {}", key, value);
}

ViewSession::Change ViewSession::applySetting(const std::string& key, const std::string& value) {
    RenderOptions& o = m_options.render;
    std::size_t i = 0;
    std::string field;
    if (const RenderSetting* setting = findRenderSetting(key)) {
        // The frame's settings (gpu/frame/render_settings.hpp), as the command line has them.
        switch (applyRenderSetting(o, *setting, value)) {
            case SettingEffect::Shown:
                return Change::Shown;
            case SettingEffect::Trace:
                return Change::Trace;
            case SettingEffect::Rebuild:
                break;
        }
        return Change::Rebuild;
    }
    if (key == "split") {
        m_options.split = toSwitch(key, value);
        return Change::Shown;
    }
    if (key == "moving-scale") {
        const float s = toFloat(key, value);
        SVOGI_CHECK(s > 0.0f && s <= 1.0f, "set moving-scale {}: expected a fraction in (0, 1]",
                    value);
        m_options.movingScale = s;
        return Change::Camera;
    }
    if (indexed(key, "light", m_scene.lights.size(), i, field)) {
        Light& l = m_scene.lights[i];
        if (field == "radius") {
            l.radius = toFloat(key, value);
            SVOGI_CHECK(l.radius >= 0.0f, "set {} {}: the radius is negative", key, value);
        } else if (field == "intensity") {
            l.intensity = toFloat(key, value);
            SVOGI_CHECK(l.intensity >= 0.0f, "set {} {}: the intensity is negative", key, value);
        } else if (field == "color") {
            l.color = toVec3(key, value);
        } else if (field == "position") {
            l.position = toVec3(key, value);
        } else if (field == "sun") {
            // AZIMUTH,ELEVATION in degrees (the --sun of svogi render); directional lights only.
            SVOGI_CHECK(l.type == LightType::Directional, "set {}: light {} is not a sun", key, i);
            const std::size_t comma = value.find(',');
            SVOGI_CHECK(comma != std::string::npos, "set {} {}: expected AZIMUTH,ELEVATION", key,
                        value);
            l.direction = sunDirection(toFloat(key, value.substr(0, comma)),
                                       toFloat(key, value.substr(comma + 1)));
        } else {
            throw Error(
                fmt::format("set {}: unknown light field '{}' (expected radius, "
                            "intensity, color, position or sun)",
                            key, field));
        }
        return Change::Lights;
    }
    if (indexed(key, "material", m_scene.materials.size(), i, field)) {
        Material& m = m_scene.materials[i];
        const bool emittedBefore = hasVoxelEmission(m_scene);
        if (field == "base") {
            const glm::vec3 c = toVec3(key, value);
            m.baseColorFactor = glm::vec4(c, m.baseColorFactor.a);
        } else if (field == "emission") {
            const glm::vec3 e = toVec3(key, value);
            if (std::max(e.r, std::max(e.g, e.b)) > kLargestVoxelRadiance)
                throw Error(
                    fmt::format("set {} {}: over {:.0f}, the largest radiance the "
                                "voxels' fp16 values hold",
                                key, value, kLargestVoxelRadiance));
            m.emissiveFactor = e;
            m.emissiveStrength = 1.0f;
        } else if (field == "roughness") {
            m.roughness = std::clamp(toFloat(key, value), 0.0f, 1.0f);
        } else if (field == "metallic") {
            m.metallic = std::clamp(toFloat(key, value), 0.0f, 1.0f);
        } else {
            throw Error(
                fmt::format("set {}: unknown material field '{}' (expected base, "
                            "emission, roughness or metallic)",
                            key, field));
        }
        // The volumes allocate their emission storage only for a scene with emission.
        return hasVoxelEmission(m_scene) != emittedBefore ? Change::Rebuild : Change::Materials;
    }
    throw Error(fmt::format("set {}: unknown setting (docs/viewer.md lists them)", key));
}

void ViewSession::markChanged(Change change) {
    switch (change) {
        case Change::None:
            return;
        case Change::Camera:
            m_cameraMoved = true;
            return;
        case Change::Trace:
            for (auto* p : {&m_dense, &m_octree})
                if (*p)
                    (*p)->options().cone = m_options.render.cone;
            break;
        case Change::Lights:  // in the scene the pipelines share
            for (auto* p : {&m_dense, &m_octree})
                if (*p)
                    (*p)->markLightsChanged();
            break;
        case Change::Materials:
            for (auto* p : {&m_dense, &m_octree})
                if (*p)
                    (*p)->markMaterialsChanged();
            break;
        case Change::Rebuild:
            m_dense.reset();
            m_octree.reset();
            break;
        case Change::Shown:
            break;
    }
    m_dirty = true;
}

void ViewSession::ensurePipelines() {
    for (const VolumeKind kind : {VolumeKind::Dense, VolumeKind::Octree}) {
        const bool shown = m_options.split || m_options.render.volume == kind;
        std::unique_ptr<RenderPipeline>& p = slot(kind);
        if (shown && !p) {
            RenderOptions o = m_options.render;
            o.volume = kind;
            p = std::make_unique<RenderPipeline>(m_sharedScene, o);
            p->timer().setFinishBrackets(m_options.profile);
        }
    }
}

const ViewFrame& ViewSession::renderFrame() {
    const bool moving = m_cameraMoved;
    if (!moving && !m_dirty && !m_last.reduced) {
        m_last.rendered = false;
        return m_last;
    }
    const SettingNamerScope names(namer());
    ensurePipelines();
    const auto [w, h] = moving ? movingSize() : fullSize();
    for (const VolumeKind kind : {VolumeKind::Dense, VolumeKind::Octree}) {
        if (!(m_options.split || m_options.render.volume == kind))
            continue;
        RenderPipeline& p = *slot(kind);
        p.setImageSize(w, h);
        p.setCamera(m_camera.camera());
        p.renderFrame();
    }
    m_last.rendered = true;
    m_last.moving = moving;
    m_last.reduced = w != m_options.render.width || h != m_options.render.height;
    m_last.width = w;
    m_last.height = h;
    m_last.why = moving || m_dirty ? m_why : "refining after the camera stopped";
    m_cameraMoved = false;
    m_dirty = false;
    return m_last;
}

Image ViewSession::readImage() {
    if (m_last.reduced || m_dirty || m_cameraMoved || m_last.width == 0)
        while (renderFrame().reduced) {
        }
    if (!m_options.split)
        return pipeline(m_options.render.volume).readImage();
    const Image dense = pipeline(VolumeKind::Dense).readImage();
    Image image = pipeline(VolumeKind::Octree).readImage();
    // The left half (x < width / 2) from the dense volume, as the window shows it.
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width() / 2; ++x)
            image.at(x, y) = dense.at(x, y);
    return image;
}

}  // namespace svogi::viewer
