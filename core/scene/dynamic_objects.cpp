#include "core/scene/dynamic_objects.hpp"

#include "core/error.hpp"
#include "core/setting_names.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace svogi {

namespace {

bool matches(const std::string& meshName, const std::string& name) {
    if (meshName == name)
        return true;
    // The primitives of a glTF mesh are "NAME#0", "NAME#1", ...
    return meshName.size() > name.size() + 1 && meshName.compare(0, name.size(), name) == 0 &&
           meshName[name.size()] == '#';
}

std::string someMeshNames(const Scene& scene) {
    std::string list;
    const std::size_t shown = std::min<std::size_t>(scene.meshes.size(), 12);
    for (std::size_t i = 0; i < shown; ++i)
        list += (i > 0 ? ", " : "") + scene.meshes[i].name;
    if (scene.meshes.size() > shown)
        list += fmt::format(", ... ({} meshes)", scene.meshes.size());
    return list;
}

float parseCoordinate(std::string_view item, std::string_view text, std::string_view what) {
    const std::string s(item);
    char* end = nullptr;
    errno = 0;
    const float v = std::strtof(s.c_str(), &end);
    SVOGI_CHECK(!s.empty() && end == s.c_str() + s.size() && errno == 0 && std::isfinite(v),
                "{} '{}': '{}' is not a finite number (expected X,Y,Z;X,Y,Z;... in metres)", what,
                text, s);
    return v;
}

// Throws svogi::Error unless `mesh` is a dynamic mesh of `scene` and `delta` is finite.
const Mesh& checkedMove(const Scene& scene, std::size_t mesh, const glm::vec3& delta) {
    SVOGI_CHECK(mesh < scene.meshes.size(), "mesh {} does not exist (the scene has {})", mesh,
                scene.meshes.size());
    const Mesh& m = scene.meshes[mesh];
    SVOGI_CHECK(m.dynamic, "mesh '{}' is static: only dynamic meshes move", m.name);
    SVOGI_CHECK(std::isfinite(delta.x) && std::isfinite(delta.y) && std::isfinite(delta.z),
                "mesh '{}': the move is not finite", m.name);
    return m;
}

}  // namespace

void markDynamicMeshes(Scene& scene, std::span<const std::string> names) {
    for (const std::string& name : names) {
        const bool found = std::any_of(scene.meshes.begin(), scene.meshes.end(),
                                       [&](const Mesh& m) { return matches(m.name, name); });
        SVOGI_CHECK(found, "{}: scene '{}' has no mesh of that name (its meshes: {})",
                    settingName("dynamic", name), scene.name, someMeshNames(scene));
    }
    for (Mesh& mesh : scene.meshes)
        for (const std::string& name : names)
            if (matches(mesh.name, name))
                mesh.dynamic = true;
}

void DynamicMotion::translate(Scene& scene, std::size_t mesh, const glm::vec3& delta) {
    const Bounds3f left = checkedMove(scene, mesh, delta).bounds();
    translateMesh(scene.meshes[mesh], delta);
    record(scene, mesh, left, delta);
}

void DynamicMotion::record(const Scene& scene, std::size_t mesh, const Bounds3f& left,
                           const glm::vec3& delta) {
    const Mesh& m = checkedMove(scene, mesh, delta);
    // The voxels the mesh leaves and those it enters change.
    m_region.expand(left);
    m_region.expand(m.bounds());
    m_offsets[mesh] += delta;
    m_moved = true;
}

glm::vec3 DynamicMotion::offset(std::size_t mesh) const {
    SVOGI_CHECK(mesh < m_offsets.size(), "mesh {} does not exist (the scene has {})", mesh,
                m_offsets.size());
    return m_offsets[mesh];
}

std::vector<std::size_t> dynamicMeshIndices(const Scene& scene) {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        if (scene.meshes[i].dynamic)
            indices.push_back(i);
    return indices;
}

bool hasDynamicMeshes(const Scene& scene) {
    return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                       [](const Mesh& m) { return m.dynamic; });
}

std::size_t dynamicTriangleCount(const Scene& scene) {
    std::size_t count = 0;
    for (const Mesh& m : scene.meshes)
        count += m.dynamic ? m.triangleCount() : 0;
    return count;
}

Bounds3f dynamicBounds(const Scene& scene) {
    Bounds3f b;
    for (const Mesh& m : scene.meshes)
        if (m.dynamic)
            b.expand(m.bounds());
    return b;
}

void translateMesh(Mesh& mesh, const glm::vec3& delta) {
    for (glm::vec3& p : mesh.positions)
        p += delta;
}

ObjectPath::ObjectPath(std::vector<glm::vec3> points) : m_points(std::move(points)) {
    SVOGI_CHECK(!m_points.empty(), "a path needs at least one point");
    for (const glm::vec3& p : m_points)
        SVOGI_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                    "a path point is not finite");
}

ObjectPath ObjectPath::parse(std::string_view text, std::string_view what) {
    std::vector<glm::vec3> points;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t semicolon = std::min(text.find(';', start), text.size());
        const std::string_view point = text.substr(start, semicolon - start);
        glm::vec3 p(0.0f);
        std::size_t from = 0;
        int axis = 0;
        while (true) {
            const std::size_t comma = std::min(point.find(',', from), point.size());
            SVOGI_CHECK(axis < 3, "{} '{}': point '{}' has more than 3 coordinates", what, text,
                        point);
            p[axis++] = parseCoordinate(point.substr(from, comma - from), text, what);
            if (comma == point.size())
                break;
            from = comma + 1;
        }
        SVOGI_CHECK(axis == 3, "{} '{}': point '{}' has {} coordinates (expected X,Y,Z)", what,
                    text, point, axis);
        points.push_back(p);
        if (semicolon == text.size())
            break;
        start = semicolon + 1;
    }
    return ObjectPath(std::move(points));
}

glm::vec3 ObjectPath::at(double t) const {
    if (m_points.size() == 1)
        return m_points[0];
    const double s = std::clamp(t, 0.0, 1.0) * static_cast<double>(m_points.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(s), m_points.size() - 2);
    const float f = static_cast<float>(s - static_cast<double>(i));
    return m_points[i] + f * (m_points[i + 1] - m_points[i]);
}

glm::vec3 ObjectPath::atFrame(int frame, int frames) const {
    return at(frames > 1 ? static_cast<double>(frame) / static_cast<double>(frames - 1) : 1.0);
}

Bounds3f ObjectPath::sweep(const Bounds3f& bounds) const {
    Bounds3f b;
    if (bounds.isEmpty())
        return b;
    for (const glm::vec3& p : m_points) {
        b.expand(bounds.min + p);
        b.expand(bounds.max + p);
    }
    return b;
}

Bounds3f sceneBoundsAlong(const Scene& scene, const ObjectPath& path) {
    Bounds3f b = scene.bounds();
    b.expand(path.sweep(dynamicBounds(scene)));
    return b;
}

}  // namespace svogi
