#include "core/mitsuba_export.hpp"

#include "core/error.hpp"
#include "core/image.hpp"
#include "core/output_files.hpp"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

namespace svogi {

namespace {

namespace fs = std::filesystem;

std::string rgbValue(const glm::vec3& c) {
    return fmt::format("{:.9g} {:.9g} {:.9g}", c.x, c.y, c.z);
}

std::string pointElement(const char* kind, const char* name, const glm::vec3& p) {
    return fmt::format(R"(<{} name="{}" x="{:.9g}" y="{:.9g}" z="{:.9g}"/>)", kind, name, p.x, p.y,
                       p.z);
}

// Mitsuba's <matrix value="..."/> is row-major; glm stores columns.
std::string matrixValue(const glm::mat4& m) {
    std::string s;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            s += fmt::format("{}{:.9g}", s.empty() ? "" : " ", m[col][row]);
    return s;
}

template <typename T>
void appendBytes(std::vector<char>& out, const T& value) {
    const char* p = reinterpret_cast<const char*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

// Binary little-endian PLY with what the mesh has: positions, normals, uvs (glTF's convention,
// v = 0 at the image's top row, which is Mitsuba's own too: its OBJ loader flips v to get it).
void writePly(OutputFiles& files, const fs::path& path, const Mesh& mesh) {
    const bool normals = !mesh.normals.empty();
    const bool uvs = !mesh.uvs.empty();
    std::ostringstream header;
    header << "ply\nformat binary_little_endian 1.0\ncomment svogi export --mitsuba: " << mesh.name
           << "\nelement vertex " << mesh.positions.size()
           << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (normals)
        header << "property float nx\nproperty float ny\nproperty float nz\n";
    if (uvs)
        header << "property float u\nproperty float v\n";
    header << "element face " << mesh.triangleCount()
           << "\nproperty list uchar uint vertex_indices\nend_header\n";
    std::vector<char> body;
    body.reserve(mesh.positions.size() * 32 + mesh.indices.size() * 5);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        appendBytes(body, mesh.positions[i]);
        if (normals)
            appendBytes(body, mesh.normals[i]);
        if (uvs)
            appendBytes(body, mesh.uvs[i]);
    }
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        appendBytes(body, std::uint8_t{3});
        for (int k = 0; k < 3; ++k)
            appendBytes(body, mesh.indices[t * 3 + static_cast<std::size_t>(k)]);
    }
    files.write(path, header.str() + std::string(body.begin(), body.end()));
}

std::uint8_t encodeSrgb(float linear) {
    return static_cast<std::uint8_t>(std::lround(linearToSrgb(linear) * 255.0f));
}

// Writes the image files the materials need, each once.
class TextureWriter {
  public:
    TextureWriter(const Scene& scene, const fs::path& folder, OutputFiles& files)
        : m_scene(scene), m_folder(folder), m_files(files) {}

    // The base colour texture x factor's colour, sRGB RGB; the texture's own bytes where the
    // factor is white, so that nothing is re-quantized.
    std::string baseColor(int material) {
        const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
        const Texture& t = m_scene.textures[static_cast<std::size_t>(m.baseColorTexture.texture)];
        const glm::vec3 f(m.baseColorFactor);
        const bool white = f == glm::vec3(1.0f);
        const std::string name =
            white ? fmt::format("textures/texture_{}.png", m.baseColorTexture.texture)
                  : fmt::format("textures/material_{}_base.png", material);
        if (m_written.contains(name))
            return name;
        const std::size_t n =
            static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height);
        std::vector<std::uint8_t> rgb(n * 3);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                const std::uint8_t byte = t.rgba8[i * 4 + static_cast<std::size_t>(c)];
                rgb[i * 3 + static_cast<std::size_t>(c)] =
                    white ? byte : encodeSrgb(srgbToLinear(byte / 255.0f) * f[c]);
            }
        writeTexture(name, t.width, t.height, 3, rgb);
        m_written.insert(name);
        return name;
    }

    // glTF's alpha mask as binary opacity: texture alpha x factor alpha >= cutoff.
    std::string alphaMask(int material) {
        const Material& m = m_scene.materials[static_cast<std::size_t>(material)];
        const Texture& t = m_scene.textures[static_cast<std::size_t>(m.baseColorTexture.texture)];
        const std::string name = fmt::format("textures/material_{}_mask.png", material);
        const std::size_t n =
            static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height);
        std::vector<std::uint8_t> grey(n);
        for (std::size_t i = 0; i < n; ++i)
            grey[i] = t.rgba8[i * 4 + 3] / 255.0f * m.baseColorFactor.a >= m.alphaCutoff ? 255 : 0;
        writeTexture(name, t.width, t.height, 1, grey);
        m_written.insert(name);
        return name;
    }

    int count() const { return static_cast<int>(m_written.size()); }

  private:
    const Scene& m_scene;
    void writeTexture(const std::string& name, int width, int height, int channels,
                      const std::vector<std::uint8_t>& bytes) {
        const fs::path path = m_folder / name;
        m_files.write(path, encodePng8(path, width, height, channels, bytes));
    }

    fs::path m_folder;
    OutputFiles& m_files;
    std::set<std::string> m_written;
};

std::string bitmapTexture(const char* parameter, const std::string& file, bool raw) {
    return fmt::format(
        R"(<texture type="bitmap" name="{}"><string name="filename" value="{}"/>{}</texture>)",
        parameter, file,
        raw ? R"(<boolean name="raw" value="true"/><string name="filter_type" value="nearest"/>)"
            : "");
}

// <bsdf type="..." [id="..."]>body</bsdf>
std::string bsdfElement(const char* type, const std::string& body, const std::string& id = {}) {
    return fmt::format(R"(<bsdf type="{}"{}>{}</bsdf>)", type,
                       id.empty() ? "" : fmt::format(R"( id="{}")", id), body);
}

std::string bsdfXml(const Scene& scene, int index, TextureWriter& textures,
                    MitsubaExportResult& result) {
    const Material& m = scene.materials[static_cast<std::size_t>(index)];
    const bool textured = m.baseColorTexture.texture >= 0;
    const bool glossy = m.isGlossy();
    const char* colourName = glossy ? "base_color" : "reflectance";
    const std::string colour = textured
                                   ? bitmapTexture(colourName, textures.baseColor(index), false)
                                   : fmt::format(R"(<rgb name="{}" value="{}"/>)", colourName,
                                                 rgbValue(glm::vec3(m.baseColorFactor)));
    const std::string surface =
        glossy ? bsdfElement("principled",
                             colour + fmt::format(R"(<float name="metallic" value="{:.9g}"/>)"
                                                  R"(<float name="roughness" value="{:.9g}"/>)"
                                                  R"(<float name="specular" value="0.5"/>)",
                                                  m.metallic, m.roughness))
               : bsdfElement("diffuse", colour);
    const std::string id = fmt::format("material_{}", index);
    if (m.alphaMode != AlphaMode::Mask) {
        if (m.alphaMode == AlphaMode::Blend)
            result.notes.push_back(fmt::format(
                "material '{}' is alpha-blended: rendered opaque, as svogi renders it", m.name));
        return "    " + bsdfElement("twosided", surface, id);
    }
    const std::string opacity = textured
                                    ? bitmapTexture("opacity", textures.alphaMask(index), true)
                                    : fmt::format(R"(<float name="opacity" value="{}"/>)",
                                                  m.baseColorFactor.a >= m.alphaCutoff ? 1 : 0);
    result.integrator = "volpath";  // path (3.9.1) blocks shadow rays at mask surfaces
    return "    " + bsdfElement("mask", opacity + bsdfElement("twosided", surface), id);
}

glm::vec3 radiantOf(const Light& l) {
    return l.color * l.intensity;
}

std::string lightXml(const Light& l, MitsubaExportResult& result) {
    if (l.range > 0.0f)
        result.notes.push_back(fmt::format(
            "light '{}' has range {} m: svogi applies glTF's window saturate(1 - (d/range)^4)^2, "
            "the reference has none",
            l.name, l.range));
    switch (l.type) {
        case LightType::Directional:
            return fmt::format(
                R"(    <emitter type="directional">{}<rgb name="irradiance" value="{}"/></emitter>)",
                pointElement("vector", "direction", l.direction), rgbValue(radiantOf(l)));
        case LightType::Point:
            if (l.radius > 0.0f) {
                // Same power: a sphere of radiance L has intensity L pi r^2 in every direction.
                const glm::vec3 radiance = radiantOf(l) / (glm::pi<float>() * l.radius * l.radius);
                return fmt::format(
                    R"(    <shape type="sphere">{}<float name="radius" value="{:.9g}"/>)"
                    R"(<bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>)"
                    R"(<emitter type="area"><rgb name="radiance" value="{}"/></emitter></shape>)",
                    pointElement("point", "center", l.position), l.radius, rgbValue(radiance));
            }
            return fmt::format(
                R"(    <emitter type="point">{}<rgb name="intensity" value="{}"/></emitter>)",
                pointElement("point", "position", l.position), rgbValue(radiantOf(l)));
        case LightType::Spot:
            if (l.radius > 0.0f)
                result.notes.push_back(
                    fmt::format("spot light '{}' has radius {} m: the reference's spot is a point "
                                "(hard shadows)",
                                l.name, l.radius));
            return fmt::format(
                R"(    <emitter type="svogi_spot">{}{}<rgb name="intensity" value="{}"/>)"
                R"(<float name="cos_inner" value="{:.9g}"/><float name="cos_outer" value="{:.9g}"/>)"
                R"(<float name="exponent" value="{:.9g}"/></emitter>)",
                pointElement("point", "position", l.position),
                pointElement("vector", "direction", l.direction), rgbValue(radiantOf(l)),
                std::cos(l.innerConeAngle), std::cos(l.outerConeAngle), l.spotExponent);
    }
    throw Error(fmt::format("light '{}' has an unknown type", l.name));
}

nlohmann::json vec3Json(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

}  // namespace

MitsubaExportResult writeMitsubaScene(const Scene& scene, const fs::path& folder,
                                      const MitsubaExportOptions& options, OutputFiles& files) {
    SVOGI_CHECK(options.width > 0 && options.height > 0, "film size {}x{} is not positive",
                options.width, options.height);
    const Camera camera = selectCamera(scene, options.camera);
    SVOGI_CHECK(glm::length(camera.target - camera.position) > 0.0f,
                "camera '{}' looks at its own position", camera.name);
    const float filmAspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    SVOGI_CHECK(camera.aspectRatio <= 0.0f ||
                    std::abs(camera.aspectRatio - filmAspect) <= 1e-3f * filmAspect,
                "camera '{}' has aspect ratio {:.4g}, the image {}x{} has {:.4g}: svogi would "
                "stretch the image and the reference would not; give --size with the camera's "
                "aspect ratio",
                camera.name, camera.aspectRatio, options.width, options.height, filmAspect);
    files.createFolder(folder / "meshes");

    MitsubaExportResult result;
    result.sceneFile = folder / "scene.xml";
    result.metadataFile = folder / "svogi_export.json";
    result.integrator = "path";
    TextureWriter textures(scene, folder, files);

    std::vector<std::string> bsdfs;
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        bsdfs.push_back(bsdfXml(scene, static_cast<int>(i), textures, result));

    std::vector<std::string> shapes;
    nlohmann::json meshList = nlohmann::json::array();
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& mesh = scene.meshes[i];
        const std::string file = fmt::format("meshes/{:03}.ply", i);
        writePly(files, folder / file, mesh);
        const Material& m = scene.materials[mesh.material];
        std::string emitter;
        if (m.isEmissive()) {
            emitter =
                fmt::format(R"(<emitter type="area"><rgb name="radiance" value="{}"/></emitter>)",
                            rgbValue(m.emission()));
            ++result.emitters;
        }
        shapes.push_back(fmt::format(
            R"(    <shape type="ply"><string name="filename" value="{}"/><ref id="material_{}"/>{}</shape>)",
            file, mesh.material, emitter));
        meshList.push_back({{"file", file},
                            {"name", mesh.name},
                            {"triangles", mesh.triangleCount()},
                            {"material", m.name},
                            {"emissive", m.isEmissive()}});
    }
    bool emissiveVoxels = false;
    for (const Material& m : scene.materials)
        emissiveVoxels = emissiveVoxels || (m.isEmissive() && !m.isLightSurface);
    if (emissiveVoxels)
        result.notes.push_back(
            "emissive surfaces emit from their front (normal) side only; svogi's emissive voxels "
            "emit to both sides");

    std::vector<std::string> emitters;
    nlohmann::json lightList = nlohmann::json::array();
    for (const Light& l : scene.lights) {
        nlohmann::json entry = {{"name", l.name}, {"type", toString(l.type)}};
        if (l.surfaceMaterial >= 0) {
            SVOGI_CHECK(static_cast<std::size_t>(l.surfaceMaterial) < scene.materials.size(),
                        "light '{}' names surface material {}, which does not exist", l.name,
                        l.surfaceMaterial);
            const std::string surface =
                scene.materials[static_cast<std::size_t>(l.surfaceMaterial)].name;
            entry["exported_as"] = "the emissive surface '" + surface + "' it stands in for";
            result.notes.push_back(fmt::format(
                "light '{}' is svogi's model of the emissive surface '{}': the reference has the "
                "surface emitter itself",
                l.name, surface));
        } else {
            emitters.push_back(lightXml(l, result));
            entry["exported_as"] = l.type == LightType::Spot          ? "svogi_spot"
                                   : l.type == LightType::Directional ? "directional"
                                   : l.radius > 0.0f                  ? "sphere area emitter"
                                                                      : "point";
            ++result.emitters;
        }
        lightList.push_back(entry);
    }

    // GL's view space looks down -z with +x right; Mitsuba's camera looks down +z with +x left.
    const glm::mat4 view = glm::lookAt(camera.position, camera.target, camera.up);
    const glm::mat4 toWorld =
        glm::inverse(view) * glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, -1.0f));
    const float sceneSize = glm::length(scene.bounds().extent());
    const float farClip =
        camera.zfar > 0.0f
            ? camera.zfar
            : 2.0f * (sceneSize + glm::length(camera.position - scene.bounds().center()));

    std::ostringstream xml;
    xml << "<!-- svogi export --mitsuba: scene '" << scene.name
        << "'. Render with tools/reference.py (it registers the svogi_spot emitter). -->\n"
        << "<scene version=\"3.0.0\">\n"
        << "    <default name=\"spp\" value=\"256\"/>\n"
        << "    <default name=\"max_depth\" value=\"3\"/>\n"
        << fmt::format(
               "    <integrator type=\"{}\"><integer name=\"max_depth\" "
               "value=\"$max_depth\"/></integrator>\n",
               result.integrator)
        << fmt::format(
               "    <sensor type=\"perspective\"><string name=\"fov_axis\" value=\"y\"/>"
               "<float name=\"fov\" value=\"{:.9g}\"/><float name=\"near_clip\" value=\"{:.9g}\"/>"
               "<float name=\"far_clip\" value=\"{:.9g}\"/>"
               "<transform name=\"to_world\"><matrix value=\"{}\"/></transform>"
               "<sampler type=\"independent\"><integer name=\"sample_count\" "
               "value=\"$spp\"/></sampler>"
               "<film type=\"hdrfilm\"><integer name=\"width\" value=\"{}\"/>"
               "<integer name=\"height\" value=\"{}\"/><string name=\"pixel_format\" "
               "value=\"rgb\"/>"
               "<rfilter type=\"box\"/></film></sensor>\n",
               glm::degrees(camera.yfov), camera.znear, farClip, matrixValue(toWorld),
               options.width, options.height);
    for (const auto& b : bsdfs)
        xml << b << "\n";
    for (const auto& s : shapes)
        xml << s << "\n";
    for (const auto& e : emitters)
        xml << e << "\n";
    xml << "</scene>\n";
    files.write(result.sceneFile, xml.str());

    result.meshes = static_cast<int>(scene.meshes.size());
    result.textures = textures.count();
    if (result.emitters == 0)
        result.notes.push_back(
            "the scene has no light and no emissive surface: the reference is black");
    nlohmann::json meta = {{"format", "svogi-mitsuba-export/1"},
                           {"scene", scene.name},
                           {"source", scene.source.string()},
                           {"width", options.width},
                           {"height", options.height},
                           {"integrator", result.integrator},
                           {"camera",
                            {{"name", camera.name},
                             {"position", vec3Json(camera.position)},
                             {"target", vec3Json(camera.target)},
                             {"up", vec3Json(camera.up)},
                             {"yfov_deg", glm::degrees(camera.yfov)}}},
                           {"meshes", meshList},
                           {"lights", lightList},
                           {"textures", result.textures},
                           {"notes", result.notes}};
    files.write(result.metadataFile, meta.dump(2) + "\n");
    return result;
}

MitsubaExportResult writeMitsubaScene(const Scene& scene, const std::filesystem::path& folder,
                                      const MitsubaExportOptions& options) {
    OutputFiles files;
    files.createFolder(folder);
    MitsubaExportResult result = writeMitsubaScene(scene, folder, options, files);
    files.commit();
    return result;
}

}  // namespace svogi
