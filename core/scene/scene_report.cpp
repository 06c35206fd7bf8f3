#include "core/scene/scene_report.hpp"

#include "core/scene/geometry_audit.hpp"

#include <fmt/format.h>

#include <cmath>

namespace svogi {

namespace {

nlohmann::json toJson(const glm::vec3& v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

float degrees(float radians) {
    return radians * 57.29577951308232f;
}

}  // namespace

nlohmann::json describeScene(const Scene& scene) {
    using nlohmann::json;
    const Bounds3f b = scene.bounds();
    json out;
    out["name"] = scene.name;
    out["source"] = scene.source.string();
    out["triangles"] = scene.triangleCount();
    const GeometryAudit audit = auditGeometry(scene);
    out["degenerate_triangles"] = audit.degenerate;
    out["duplicate_triangles"] = audit.duplicate;
    out["vertices"] = scene.vertexCount();
    out["meshes"] = scene.meshes.size();
    out["bounds"] = {
        {"min", toJson(b.min)}, {"max", toJson(b.max)}, {"extent", toJson(b.extent())}};
    json materials = json::array();
    for (const Material& m : scene.materials)
        materials.push_back(
            {{"name", m.name},
             {"base_color",
              {m.baseColorFactor.x, m.baseColorFactor.y, m.baseColorFactor.z, m.baseColorFactor.w}},
             {"base_color_texture", m.baseColorTexture.texture},
             {"emission", toJson(m.emission())},
             {"roughness", m.roughness},
             {"metallic", m.metallic},
             {"alpha_mode", toString(m.alphaMode)},
             {"alpha_cutoff", m.alphaCutoff},
             {"double_sided", m.doubleSided},
             {"light_surface", m.isLightSurface}});
    out["materials"] = materials;
    out["textures"] = scene.textures.size();
    json lights = json::array();
    for (const Light& l : scene.lights) {
        json j = {{"name", l.name},           {"type", toString(l.type)},
                  {"color", toJson(l.color)}, {"intensity", l.intensity},
                  {"radius", l.radius},       {"range", l.range}};
        if (l.type != LightType::Directional)
            j["position"] = toJson(l.position);
        if (l.type != LightType::Point)
            j["direction"] = toJson(l.direction);
        if (l.type == LightType::Spot) {
            j["inner_cone_deg"] = degrees(l.innerConeAngle);
            j["spot_exponent"] = l.spotExponent;
            j["outer_cone_deg"] = degrees(l.outerConeAngle);
        }
        lights.push_back(j);
    }
    out["lights"] = lights;
    json cameras = json::array();
    for (const Camera& c : scene.cameras)
        cameras.push_back({{"name", c.name},
                           {"position", toJson(c.position)},
                           {"target", toJson(c.target)},
                           {"up", toJson(c.up)},
                           {"yfov_deg", degrees(c.yfov)},
                           {"aspect_ratio", c.aspectRatio}});
    out["cameras"] = cameras;
    return out;
}

std::string formatSceneDescription(const nlohmann::json& d) {
    auto vec = [](const nlohmann::json& v) {
        return fmt::format("({:.4g}, {:.4g}, {:.4g})", v[0].get<double>(), v[1].get<double>(),
                           v[2].get<double>());
    };
    std::string s;
    s += fmt::format("scene      {}\n", d["name"].get<std::string>());
    if (!d["source"].get<std::string>().empty())
        s += fmt::format("source     {}\n", d["source"].get<std::string>());
    s += fmt::format("triangles  {}\n", d["triangles"].get<size_t>());
    s += fmt::format("degenerate {} (zero area: points and edges only)\n",
                     d["degenerate_triangles"].get<size_t>());
    s += fmt::format("duplicate  {} (the same three positions as another)\n",
                     d["duplicate_triangles"].get<size_t>());
    s += fmt::format("vertices   {}\nmeshes     {}\n", d["vertices"].get<size_t>(),
                     d["meshes"].get<size_t>());
    s += fmt::format("bounds     {} .. {} m\n", vec(d["bounds"]["min"]), vec(d["bounds"]["max"]));
    s += fmt::format("materials  {}\n", d["materials"].size());
    for (const auto& m : d["materials"]) {
        const auto& e = m["emission"];
        const bool emissive =
            e[0].get<double>() > 0 || e[1].get<double>() > 0 || e[2].get<double>() > 0;
        s += fmt::format("  {:<24} base {:.3f} {:.3f} {:.3f}{}{}\n", m["name"].get<std::string>(),
                         m["base_color"][0].get<double>(), m["base_color"][1].get<double>(),
                         m["base_color"][2].get<double>(),
                         m["base_color_texture"].get<int>() >= 0 ? " textured" : "",
                         emissive ? " emission " + vec(e) : std::string());
    }
    s += fmt::format("textures   {}\nlights     {}\n", d["textures"].get<size_t>(),
                     d["lights"].size());
    for (const auto& l : d["lights"]) {
        s += fmt::format("  {:<24} {} intensity {:.4g} colour {} radius {:.4g} m",
                         l["name"].get<std::string>(), l["type"].get<std::string>(),
                         l["intensity"].get<double>(), vec(l["color"]), l["radius"].get<double>());
        if (l.contains("position"))
            s += " at " + vec(l["position"]);
        if (l.contains("direction"))
            s += " towards " + vec(l["direction"]);
        s += "\n";
    }
    s += fmt::format("cameras    {}\n", d["cameras"].size());
    for (const auto& c : d["cameras"])
        s += fmt::format("  {:<24} at {} looking at {} fov {:.4g} deg\n",
                         c["name"].get<std::string>(), vec(c["position"]), vec(c["target"]),
                         c["yfov_deg"].get<double>());
    return s;
}

}  // namespace svogi
