#include "core/io/mitsuba_export.hpp"

#include "core/error.hpp"
#include "core/io/mitsuba_textures.hpp"
#include "core/output_files.hpp"
#include "core/setting_names.hpp"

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

// The vertex attributes one mesh's PLY carries: which uv set (Mitsuba meshes have one) and
// the vertex colours with the base colour factor baked in.
struct PlyAttributes {
    const std::vector<glm::vec2>* uvs = nullptr;
    bool colors = false;
    glm::vec3 colorFactor{1.0f};
};

// Binary little-endian PLY with what the mesh has: positions, normals, uvs (glTF's convention,
// v = 0 at the image's top row, which is Mitsuba's own too: its OBJ loader flips v to get it),
// and COLOR_0 x factor as float r, g, b, which Mitsuba's PLY loader keeps as the mesh
// attribute "vertex_color" (linear, as written).
void writePly(OutputFiles& files, const fs::path& path, const Mesh& mesh,
              const PlyAttributes& attributes) {
    const bool normals = !mesh.normals.empty();
    const bool uvs = attributes.uvs != nullptr && !attributes.uvs->empty();
    const bool colors = attributes.colors && !mesh.colors.empty();
    std::ostringstream header;
    header << "ply\nformat binary_little_endian 1.0\ncomment svogi export --mitsuba: " << mesh.name
           << "\nelement vertex " << mesh.positions.size()
           << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (normals)
        header << "property float nx\nproperty float ny\nproperty float nz\n";
    if (uvs)
        header << "property float u\nproperty float v\n";
    if (colors)
        header << "property float r\nproperty float g\nproperty float b\n";
    header << "element face " << mesh.triangleCount()
           << "\nproperty list uchar uint vertex_indices\nend_header\n";
    std::vector<char> body;
    body.reserve(mesh.positions.size() * 44 + mesh.indices.size() * 5);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        appendBytes(body, mesh.positions[i]);
        if (normals)
            appendBytes(body, mesh.normals[i]);
        if (uvs)
            appendBytes(body, (*attributes.uvs)[i]);
        if (colors)
            appendBytes(body, glm::vec3(mesh.colors[i]) * attributes.colorFactor);
    }
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        appendBytes(body, std::uint8_t{3});
        for (int k = 0; k < 3; ++k)
            appendBytes(body, mesh.indices[t * 3 + static_cast<std::size_t>(k)]);
    }
    files.write(path, header.str() + std::string(body.begin(), body.end()));
}

// The notes, each once, in the order they were first made.
class Notes {
  public:
    explicit Notes(std::vector<std::string>& out) : m_out(out) {}
    void add(const std::string& note) {
        if (m_seen.insert(note).second)
            m_out.push_back(note);
    }
    void add(const std::vector<std::string>& notes) {
        for (const auto& n : notes)
            add(n);
    }

  private:
    std::vector<std::string>& m_out;
    std::set<std::string> m_seen;
};

// The textures a material reads, with their names for the notes.
std::vector<std::pair<const TextureRef*, const char*>> texturesOf(const Material& m) {
    std::vector<std::pair<const TextureRef*, const char*>> uses;
    for (const auto& [ref, name] : {std::pair{&m.baseColorTexture, "base colour"},
                                    {&m.emissiveTexture, "emissive"},
                                    {&m.metallicRoughnessTexture, "metallic-roughness"},
                                    {&m.normalTexture, "normal"}})
        if (ref->present())
            uses.emplace_back(ref, name);
    return uses;
}

// The uv set a mesh's PLY carries: 1 when every texture of its material reads TEXCOORD_1 (and
// the mesh has it), else 0; a material that mixes the two sets gets a note.
const std::vector<glm::vec2>* uvSetFor(const Mesh& mesh, const Material& m, Notes& notes) {
    const auto uses = texturesOf(m);
    std::string onSet1, onSet0;
    for (const auto& [ref, name] : uses) {
        std::string& list = ref->texCoord == 1 ? onSet1 : onSet0;
        list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (onSet1.empty() || mesh.uvs1.empty())
        return &mesh.uvs;
    if (onSet0.empty())
        return &mesh.uvs1;
    notes.add(fmt::format(
        "material '{}' reads TEXCOORD_1 ({} texture) and TEXCOORD_0 ({}); a Mitsuba mesh has one "
        "uv set: the reference reads every texture with TEXCOORD_0",
        m.name, onSet1, onSet0));
    return &mesh.uvs;
}

// The area-weighted mean of a mesh's COLOR_0 (RGB).
glm::vec3 meanVertexColor(const Mesh& mesh) {
    glm::dvec3 sum(0.0);
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const std::uint32_t a = mesh.indices[t * 3], b = mesh.indices[t * 3 + 1],
                            c = mesh.indices[t * 3 + 2];
        const double w =
            0.5 * glm::length(glm::dvec3(glm::cross(mesh.positions[b] - mesh.positions[a],
                                                    mesh.positions[c] - mesh.positions[a])));
        sum += w *
               glm::dvec3(glm::vec3(mesh.colors[a]) + glm::vec3(mesh.colors[b]) +
                          glm::vec3(mesh.colors[c])) /
               3.0;
        area += w;
    }
    return area > 0.0 ? glm::vec3(sum / area) : glm::vec3(1.0f);
}

// Notes for what a material's textures ask that the reference cannot do.
void noteMaterialLimits(const Material& m, Notes& notes) {
    for (const auto& [ref, name] : texturesOf(m))
        notes.add(
            mitsubaSamplerLimits(*ref, fmt::format("material '{}' {} texture", m.name, name)));
}

// One note for every normal-mapped material (a scene like Sponza has dozens).
void noteNormalMapFrame(const std::vector<std::string>& materials, Notes& notes) {
    if (materials.empty())
        return;
    std::string names;
    for (std::size_t i = 0; i < materials.size() && i < 4; ++i)
        names += fmt::format("{}'{}'", i == 0 ? "" : ", ", materials[i]);
    if (materials.size() > 4)
        names += fmt::format(" and {} more", materials.size() - 4);
    notes.add(fmt::format(
        "{} normal-mapped material{} ({}): the reference's tangent frame is Mitsuba's (tangent "
        "dp/du of each triangle, bitangent n x dp/du), not the mesh's interpolated tangents",
        materials.size(), materials.size() == 1 ? "" : "s", names));
}

// Where svogi's bitangent (b = w n x t, glTF's) and Mitsuba's normalmap bitangent (n x dp/du)
// point opposite ways: at the tangents with w < 0, or where a mesh has none, on the triangles
// whose uv layout is mirrored (dp/dv along n x dp/du: glTF's v runs down the image, so an
// unmirrored layout has n x dp/du = -dp/dv, the image's up).
void noteMirroredTangents(const Mesh& mesh, const std::vector<glm::vec2>& uvs, Notes& notes) {
    std::size_t mirrored = 0, total = 0;
    const char* what = "vertices with tangent w = -1";
    if (!mesh.tangents.empty()) {
        total = mesh.tangents.size();
        for (const glm::vec4& t : mesh.tangents)
            mirrored += t.w < 0.0f ? 1 : 0;
    } else if (!uvs.empty()) {
        what = "triangles with a mirrored uv layout";
        total = mesh.triangleCount();
        for (std::size_t t = 0; t < total; ++t) {
            const std::uint32_t a = mesh.indices[t * 3], b = mesh.indices[t * 3 + 1],
                                c = mesh.indices[t * 3 + 2];
            const glm::vec3 area = glm::cross(mesh.positions[b] - mesh.positions[a],
                                              mesh.positions[c] - mesh.positions[a]);
            const glm::vec3 n =
                mesh.normals.empty() ? area : mesh.normals[a] + mesh.normals[b] + mesh.normals[c];
            const glm::vec2 d1 = uvs[b] - uvs[a], d2 = uvs[c] - uvs[a];
            const float det = d1.x * d2.y - d2.x * d1.y;
            mirrored += det * glm::dot(n, area) > 0.0f ? 1 : 0;
        }
    }
    if (mirrored > 0)
        notes.add(fmt::format(
            "mesh '{}': {} of {} {}: there Mitsuba's normal-map bitangent (n x dp/du) is the "
            "opposite of svogi's, the normal map's green channel tilts the other way",
            mesh.name, mirrored, total, what));
}

// Notes for the part of a mesh's COLOR_0 that the reference cannot carry.
void noteVertexColorLimits(const Mesh& mesh, const Material& m, Notes& notes) {
    if (m.baseColorTexture.present()) {
        const glm::vec3 mean = meanVertexColor(mesh);
        notes.add(fmt::format(
            "mesh '{}' has COLOR_0 and a base colour texture: Mitsuba 3 cannot multiply a "
            "texture by a vertex attribute, the reference's texture is baked with the mesh's "
            "mean COLOR_0 ({:.3g}, {:.3g}, {:.3g}) instead",
            mesh.name, mean.x, mean.y, mean.z));
    }
    if (m.alphaMode == AlphaMode::Mask) {
        bool alpha = false;
        for (const glm::vec4& c : mesh.colors)
            alpha = alpha || c.a != 1.0f;
        if (alpha)
            notes.add(
                fmt::format("mesh '{}' has COLOR_0 alpha below 1 on an alpha-masked material: the "
                            "reference's mask leaves out COLOR_0's alpha",
                            mesh.name));
    }
}

// How one mesh's BSDF differs from its material's: vertex colours (a mesh_attribute texture
// when the material has no base colour texture; else the texture baked with the mesh's mean
// colour, `tint`, under the key `key`).
struct BsdfVariant {
    bool vertexColors = false;
    glm::vec3 tint{1.0f};
    std::string key;

    std::string id(int material) const {
        if (!vertexColors)
            return fmt::format("material_{}", material);
        return key.empty() ? fmt::format("material_{}_vertex_color", material)
                           : fmt::format("material_{}_{}", material, key);
    }
};

// The element `xml` with the attribute id="id" on its outermost tag.
std::string withId(const std::string& xml, const std::string& id) {
    const std::size_t end = xml.find('>');
    return xml.substr(0, end) + fmt::format(R"( id="{}")", id) + xml.substr(end);
}

// <bsdf type="..." [id="..."]>body</bsdf>
std::string bsdfElement(const char* type, const std::string& body, const std::string& id = {}) {
    return fmt::format(R"(<bsdf type="{}"{}>{}</bsdf>)", type,
                       id.empty() ? "" : fmt::format(R"( id="{}")", id), body);
}

std::string bsdfXml(const Scene& scene, int index, const BsdfVariant& variant,
                    MitsubaTextureWriter& textures, Notes& notes, MitsubaExportResult& result) {
    const Material& m = scene.materials[static_cast<std::size_t>(index)];
    const bool textured = m.baseColorTexture.present();
    const bool mrTextured = m.metallicRoughnessTexture.present();
    const bool glossy = m.isGlossy() || mrTextured;
    const char* colourName = glossy ? "base_color" : "reflectance";
    std::string colour;
    if (textured)
        colour = mitsubaBitmapXml(colourName, textures.baseColor(index, variant.tint, variant.key),
                                  m.baseColorTexture, false);
    else if (variant.vertexColors)
        colour = fmt::format(
            R"(<texture type="mesh_attribute" name="{}"><string name="name" value="vertex_color"/></texture>)",
            colourName);
    else
        colour = fmt::format(R"(<rgb name="{}" value="{}"/>)", colourName,
                             rgbValue(glm::vec3(m.baseColorFactor)));
    std::string surface;
    if (glossy) {
        const std::string roughness =
            mrTextured ? mitsubaBitmapXml("roughness", textures.roughnessOrMetallic(index, false),
                                          m.metallicRoughnessTexture, true)
                       : fmt::format(R"(<float name="roughness" value="{:.9g}"/>)", m.roughness);
        const std::string metallic =
            mrTextured ? mitsubaBitmapXml("metallic", textures.roughnessOrMetallic(index, true),
                                          m.metallicRoughnessTexture, true)
                       : fmt::format(R"(<float name="metallic" value="{:.9g}"/>)", m.metallic);
        surface = bsdfElement("principled", colour + metallic + roughness +
                                                R"(<float name="specular" value="0.5"/>)");
    } else {
        surface = bsdfElement("diffuse", colour);
    }
    surface = bsdfElement("twosided", surface);
    if (m.normalTexture.present())
        // Outside twosided: the back side's shading normal is the perturbed one flipped.
        surface = bsdfElement("normalmap", mitsubaBitmapXml("normalmap", textures.normalMap(index),
                                                            m.normalTexture, true) +
                                               surface);
    const std::string id = variant.id(index);
    if (m.alphaMode != AlphaMode::Mask) {
        if (m.alphaMode == AlphaMode::Blend)
            notes.add(fmt::format(
                "material '{}' is alpha-blended: rendered opaque, as svogi renders it", m.name));
        return "    " + withId(surface, id);
    }
    const std::string opacity =
        textured
            ? mitsubaBitmapXml("opacity", textures.alphaMask(index), m.baseColorTexture, true, true)
            : fmt::format(R"(<float name="opacity" value="{}"/>)",
                          m.baseColorFactor.a >= m.alphaCutoff ? 1 : 0);
    result.integrator = "volpath";  // path (3.9.1) blocks shadow rays at mask surfaces
    return "    " + bsdfElement("mask", opacity + surface, id);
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
                "stretch the image and the reference would not; give {} with the camera's "
                "aspect ratio",
                camera.name, camera.aspectRatio, options.width, options.height, filmAspect,
                settingName("size"));
    files.createFolder(folder / "meshes");

    MitsubaExportResult result;
    result.sceneFile = folder / "scene.xml";
    result.metadataFile = folder / "svogi_export.json";
    result.integrator = "path";
    MitsubaTextureWriter textures(scene, folder, files);
    Notes notes(result.notes);

    std::vector<std::string> bsdfs;
    std::set<std::string> bsdfIds;
    std::set<std::uint32_t> notedMaterials;
    std::vector<std::string> normalMapped;
    std::vector<std::string> shapes;
    nlohmann::json meshList = nlohmann::json::array();
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& mesh = scene.meshes[i];
        const Material& m = scene.materials[mesh.material];
        const int material = static_cast<int>(mesh.material);
        if (notedMaterials.insert(mesh.material).second) {
            noteMaterialLimits(m, notes);
            if (m.normalTexture.present())
                normalMapped.push_back(m.name);
        }
        const std::string file = fmt::format("meshes/{:03}.ply", i);
        BsdfVariant variant;
        PlyAttributes ply;
        ply.uvs = uvSetFor(mesh, m, notes);
        if (!mesh.colors.empty()) {
            variant.vertexColors = true;
            noteVertexColorLimits(mesh, m, notes);
            if (m.baseColorTexture.present()) {
                variant.tint = meanVertexColor(mesh);
                variant.key = fmt::format("mesh_{}", i);
            } else {
                ply.colors = true;
                ply.colorFactor = glm::vec3(m.baseColorFactor);
            }
        }
        if (m.normalTexture.present())
            noteMirroredTangents(mesh, *ply.uvs, notes);
        writePly(files, folder / file, mesh, ply);
        const std::string bsdfId = variant.id(material);
        if (bsdfIds.insert(bsdfId).second)
            bsdfs.push_back(bsdfXml(scene, material, variant, textures, notes, result));
        std::string emitter;
        if (m.isEmissive()) {
            const std::string radiance =
                m.emissiveTexture.present()
                    ? mitsubaBitmapXml("radiance", textures.emission(material), m.emissiveTexture,
                                       true)
                    : fmt::format(R"(<rgb name="radiance" value="{}"/>)", rgbValue(m.emission()));
            emitter = fmt::format(R"(<emitter type="area">{}</emitter>)", radiance);
            ++result.emitters;
        }
        shapes.push_back(fmt::format(
            R"(    <shape type="ply"><string name="filename" value="{}"/><ref id="{}"/>{}</shape>)",
            file, bsdfId, emitter));
        meshList.push_back({{"file", file},
                            {"name", mesh.name},
                            {"triangles", mesh.triangleCount()},
                            {"material", m.name},
                            {"bsdf", bsdfId},
                            {"uv_set", ply.uvs == &mesh.uvs1 ? 1 : 0},
                            {"vertex_colors", ply.colors},
                            {"emissive", m.isEmissive()}});
    }
    noteNormalMapFrame(normalMapped, notes);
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
