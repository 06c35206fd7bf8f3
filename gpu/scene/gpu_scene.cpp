#include "gpu/scene/gpu_scene.hpp"

#include "core/error.hpp"
#include "core/scene/geometry_audit.hpp"
#include "core/scene/material_point.hpp"
#include "shaders/shared/bindings.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <cstring>

namespace svogi {

namespace {

// Bilinear resampling of an RGBA8 texture to w x h (in the encoded domain: good enough for
// albedo lookups and done once at load).
std::vector<std::uint8_t> resample(const Texture& t, int w, int h) {
    if (t.width == w && t.height == h)
        return t.rgba8;
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float sx = (static_cast<float>(x) + 0.5f) * static_cast<float>(t.width) /
                                 static_cast<float>(w) -
                             0.5f;
            const float sy = (static_cast<float>(y) + 0.5f) * static_cast<float>(t.height) /
                                 static_cast<float>(h) -
                             0.5f;
            const int x0 = std::clamp(static_cast<int>(std::floor(sx)), 0, t.width - 1);
            const int y0 = std::clamp(static_cast<int>(std::floor(sy)), 0, t.height - 1);
            const int x1 = std::min(x0 + 1, t.width - 1), y1 = std::min(y0 + 1, t.height - 1);
            const float fx = std::clamp(sx - static_cast<float>(x0), 0.0f, 1.0f);
            const float fy = std::clamp(sy - static_cast<float>(y0), 0.0f, 1.0f);
            auto texel = [&](int tx, int ty, int c) {
                return static_cast<float>(
                    t.rgba8[(static_cast<std::size_t>(ty) * static_cast<std::size_t>(t.width) +
                             static_cast<std::size_t>(tx)) *
                                4 +
                            static_cast<std::size_t>(c)]);
            };
            for (int c = 0; c < 4; ++c) {
                const float v = (1 - fy) * ((1 - fx) * texel(x0, y0, c) + fx * texel(x1, y0, c)) +
                                fy * ((1 - fx) * texel(x0, y1, c) + fx * texel(x1, y1, c));
                out[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                     static_cast<std::size_t>(x)) *
                        4 +
                    static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(v));
            }
        }
    return out;
}

template <typename T>
GlBuffer makeBuffer(const std::string& label, const std::vector<T>& values) {
    return GlBuffer::fromValues(label, std::span<const T>(values), 0);
}

}  // namespace

glm::ivec2 storedTextureSize(const Texture& texture, int maxTextureSize) {
    return glm::clamp(glm::ivec2(texture.width, texture.height), glm::ivec2(1),
                      glm::ivec2(std::max(1, maxTextureSize)));
}

GpuTextureRef toGpuTextureRef(const TextureRef& ref, glm::ivec2 storedSize) {
    // TextureRef::transformUv as a 2x3 matrix, read off its images of the origin and the unit
    // vectors (it is affine), so that the shaders cannot turn the other way from the CPU rule.
    const glm::vec2 origin = ref.transformUv({0.0f, 0.0f});
    const glm::vec2 du = ref.transformUv({1.0f, 0.0f}) - origin;
    const glm::vec2 dv = ref.transformUv({0.0f, 1.0f}) - origin;
    // w: the texture's stored width and height (texture_ref.glsl wraps texel indices in it).
    return GpuTextureRef{
        .uvRow0 = glm::vec4(du.x, dv.x, origin.x, static_cast<float>(storedSize.x)),
        .uvRow1 = glm::vec4(du.y, dv.y, origin.y, static_cast<float>(storedSize.y)),
        .layer = ref.texture,
        .texCoord = ref.texCoord == 1 ? 1u : 0u,
        .wrap =
            static_cast<std::uint32_t>(ref.wrapS) | (static_cast<std::uint32_t>(ref.wrapT) << 8),
        .filters = static_cast<std::uint32_t>(ref.magFilter) |
                   (static_cast<std::uint32_t>(ref.minFilter) << 8) |
                   ((ref.mipmaps ? 1u : 0u) << 16)};
}

std::vector<GpuMaterial> toGpuMaterials(const Scene& scene, int maxTextureSize) {
    const auto ref = [&](const TextureRef& r) {
        const bool present =
            r.texture >= 0 && static_cast<std::size_t>(r.texture) < scene.textures.size();
        return toGpuTextureRef(
            r, present ? storedTextureSize(scene.textures[static_cast<std::size_t>(r.texture)],
                                           maxTextureSize)
                       : glm::ivec2(1));
    };
    std::vector<GpuMaterial> out;
    for (const Material& m : scene.materials)
        out.push_back(
            GpuMaterial{.baseColor = m.baseColorFactor,
                        .emission = glm::vec4(m.emission(), m.isLightSurface ? 0.0f : 1.0f),
                        .roughness = m.roughness,
                        .metallic = m.metallic,
                        .alphaCutoff = m.alphaCutoff,
                        .normalScale = m.normalScale,
                        .alphaMode = static_cast<std::uint32_t>(m.alphaMode),
                        .doubleSided = m.doubleSided ? 1u : 0u,
                        .pad0 = 0,
                        .pad1 = 0,
                        .baseColorTexture = ref(m.baseColorTexture),
                        .emissiveTexture = ref(m.emissiveTexture),
                        .metallicRoughnessTexture = ref(m.metallicRoughnessTexture),
                        .normalTexture = ref(m.normalTexture)});
    return out;
}

GpuScene::GpuScene(const Scene& scene, const GpuSceneOptions& options) {
    scene.validate();
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<GpuVertexExtras> extras;
    std::vector<std::uint32_t> materialIds, indices;
    std::size_t meshesWithoutTangents = 0;
    positions.reserve(scene.vertexCount());
    // Static meshes first, dynamic ones after (core/scene/dynamic_objects.hpp), so that each part
    // is one range of the index buffer (drawn with one call, dispatched over one range); the
    // mesh-index order of drawMesh stays Scene::meshes'.
    const std::size_t meshes = scene.meshes.size();
    m_meshFirstIndex.assign(meshes, 0);
    m_meshVertexCount.assign(meshes, 0);
    m_meshIndexCount.assign(meshes, 0);
    m_meshFirstVertex.assign(meshes, 0);
    std::vector<std::size_t> order;
    for (int dynamicPass = 0; dynamicPass < 2; ++dynamicPass)
        for (std::size_t i = 0; i < meshes; ++i)
            if (scene.meshes[i].dynamic == (dynamicPass == 1))
                order.push_back(i);
    for (const std::size_t meshIndex : order) {
        const Mesh& mesh = scene.meshes[meshIndex];
        if (mesh.dynamic && m_dynamicFirstIndex == kNoDynamicPart)
            m_dynamicFirstIndex = static_cast<std::uint32_t>(indices.size());
        m_meshFirstIndex[meshIndex] = static_cast<std::uint32_t>(indices.size());
        // Exact repeats (the same corners in the same order) are drawn once (geometry_audit.hpp).
        std::size_t repeats = 0;
        const std::vector<std::uint32_t> drawn = indicesWithoutRepeats(mesh, repeats);
        m_repeatedTriangles += repeats;
        m_meshIndexCount[meshIndex] = static_cast<std::uint32_t>(drawn.size());
        const auto base = static_cast<std::uint32_t>(positions.size());
        m_meshFirstVertex[meshIndex] = base;
        m_meshVertexCount[meshIndex] = static_cast<std::uint32_t>(mesh.positions.size());
        Mesh withNormals;
        const Mesh* m = &mesh;
        if (mesh.normals.empty()) {
            withNormals = mesh;
            computeVertexNormals(withNormals);
            m = &withNormals;
        }
        positions.insert(positions.end(), m->positions.begin(), m->positions.end());
        normals.insert(normals.end(), m->normals.begin(), m->normals.end());
        if (m->uvs.empty())
            uvs.insert(uvs.end(), m->positions.size(), glm::vec2(0.0f));
        else
            uvs.insert(uvs.end(), m->uvs.begin(), m->uvs.end());
        materialIds.insert(materialIds.end(), m->positions.size(), m->material);
        for (std::size_t v = 0; v < m->positions.size(); ++v) {
            const glm::vec2 uv1 = m->uvs1.empty() ? glm::vec2(0.0f) : m->uvs1[v];
            extras.push_back(
                GpuVertexExtras{.color = m->colors.empty() ? glm::vec4(1.0f) : m->colors[v],
                                .tangent = m->tangents.empty() ? glm::vec4(0.0f) : m->tangents[v],
                                .uv1x = uv1.x,
                                .uv1y = uv1.y,
                                .pad0 = 0.0f,
                                .pad1 = 0.0f});
        }
        if (m->tangents.empty() && m->material < scene.materials.size() &&
            scene.materials[m->material].normalTexture.present())
            ++meshesWithoutTangents;
        for (std::uint32_t i : drawn)
            indices.push_back(base + i);
    }
    SVOGI_CHECK(positions.size() < (1ull << 32), "scene has too many vertices ({})",
                positions.size());
    // Positions are rewritten when a dynamic object moves (updatePositions).
    m_positions = GlBuffer::fromValues("scene.positions", std::span<const glm::vec3>(positions));
    m_normals = makeBuffer("scene.normals", normals);
    m_uvs = makeBuffer("scene.uvs", uvs);
    m_materialIds = makeBuffer("scene.material_ids", materialIds);
    m_vertexExtras = makeBuffer("scene.vertex_extras", extras);
    if (meshesWithoutTangents > 0)
        spdlog::warn(
            "scene '{}': {} normal-mapped mesh(es) have no tangents; their normal maps "
            "are not applied",
            scene.name, meshesWithoutTangents);
    m_indices = makeBuffer("scene.indices", indices);
    m_indexCount = static_cast<std::uint32_t>(indices.size());
    if (m_dynamicFirstIndex == kNoDynamicPart)
        m_dynamicFirstIndex = m_indexCount;

    m_vertexArray = GlVertexArray(GlVertexArrayDesc{"scene.vertex_array"});
    const GLuint vao = m_vertexArray.id();
    const struct {
        const GlBuffer* buffer;
        GLint components;
        GLsizei stride;
    } attributes[] = {{&m_positions, 3, sizeof(glm::vec3)},
                      {&m_normals, 3, sizeof(glm::vec3)},
                      {&m_uvs, 2, sizeof(glm::vec2)}};
    for (GLuint i = 0; i < 3; ++i) {
        glVertexArrayVertexBuffer(vao, i, attributes[i].buffer->id(), 0, attributes[i].stride);
        glVertexArrayAttribFormat(vao, i, attributes[i].components, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao, i, i);
        glEnableVertexArrayAttrib(vao, i);
    }
    glVertexArrayVertexBuffer(vao, 3, m_materialIds.id(), 0, sizeof(std::uint32_t));
    glVertexArrayAttribIFormat(vao, 3, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao, 3, 3);
    glEnableVertexArrayAttrib(vao, 3);
    // uv1, COLOR_0 and the tangent: one interleaved buffer (binding 4).
    glVertexArrayVertexBuffer(vao, 4, m_vertexExtras.id(), 0, sizeof(GpuVertexExtras));
    const struct {
        GLuint attribute;
        GLint components;
        GLuint offset;
    } extraAttributes[] = {{4, 2, offsetof(GpuVertexExtras, uv1x)},
                           {5, 4, offsetof(GpuVertexExtras, color)},
                           {6, 4, offsetof(GpuVertexExtras, tangent)}};
    for (const auto& a : extraAttributes) {
        glVertexArrayAttribFormat(vao, a.attribute, a.components, GL_FLOAT, GL_FALSE, a.offset);
        glVertexArrayAttribBinding(vao, a.attribute, 4);
        glEnableVertexArrayAttrib(vao, a.attribute);
    }
    glVertexArrayElementBuffer(vao, m_indices.id());

    // One array layer per texture, each at its own stored size, repeated over a layer as large
    // as the largest (storedTextureSize). Resampling every texture to one size (as before)
    // blurred and minified the smaller ones: an emissive panel's 64^2 texture beside a 128^2
    // normal map lost 4% of its light in the G-buffer (bench/README.md "Issue 25").
    m_maxTextureSize = options.maxTextureSize;
    int w = 1, h = 1;
    for (const Texture& t : scene.textures) {
        const glm::ivec2 stored = storedTextureSize(t, options.maxTextureSize);
        w = std::max(w, stored.x);
        h = std::max(h, stored.y);
    }
    const int layers = std::max<int>(1, static_cast<int>(scene.textures.size()));
    m_baseColors = GlTexture(GlTextureDesc{.label = "scene.base_color_textures",
                                           .target = GL_TEXTURE_2D_ARRAY,
                                           .format = GL_SRGB8_ALPHA8,
                                           .width = w,
                                           .height = h,
                                           .depth = layers,
                                           .levels = 0,
                                           .wrap = GL_REPEAT});
    if (scene.textures.empty()) {
        const std::uint8_t white[4] = {255, 255, 255, 255};
        m_baseColors.clear(0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    } else {
        std::vector<std::uint8_t> layer(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                                        4);
        for (std::size_t i = 0; i < scene.textures.size(); ++i) {
            const glm::ivec2 stored = storedTextureSize(scene.textures[i], options.maxTextureSize);
            const std::vector<std::uint8_t> texels =
                resample(scene.textures[i], stored.x, stored.y);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    std::memcpy(&layer[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                        static_cast<std::size_t>(x)) *
                                       4],
                                &texels[(static_cast<std::size_t>(y % stored.y) *
                                             static_cast<std::size_t>(stored.x) +
                                         static_cast<std::size_t>(x % stored.x)) *
                                        4],
                                4);
            m_baseColors.uploadRegion(std::as_bytes(std::span(layer)), GL_RGBA, GL_UNSIGNED_BYTE, 0,
                                      glm::ivec3(0, 0, static_cast<int>(i)), glm::ivec3(w, h, 1));
        }
    }
    m_baseColors.generateMipmaps();
    m_linearTextures = GlTextureView(m_baseColors, GL_RGBA8, "scene.linear_textures");
    updateMaterials(scene);
}

void GpuScene::updateMaterials(const Scene& scene) {
    const std::vector<GpuMaterial> materials = toGpuMaterials(scene, m_maxTextureSize);
    if (!m_materials || m_materials.size() != materials.size() * sizeof(GpuMaterial))
        m_materials =
            GlBuffer::fromValues("scene.materials", std::span<const GpuMaterial>(materials));
    else
        m_materials.uploadValues(std::span<const GpuMaterial>(materials));
    m_maxEmission = 0.0f;
    m_alphaMasked = false;
    for (const Material& m : scene.materials) {
        const glm::vec3 e = m.voxelEmission();
        m_maxEmission = std::max({m_maxEmission, e.x, e.y, e.z});
        m_alphaMasked = m_alphaMasked || m.alphaMode == AlphaMode::Mask;
    }
}

void GpuScene::bindMaterials() const {
    m_materials.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_MATERIAL_BINDING);
    m_baseColors.bindUnit(SVOGI_BASE_COLOR_UNIT);
    m_linearTextures.bindUnit(SVOGI_LINEAR_TEXTURE_UNIT);
}

void GpuScene::bindTrianglesForCompute() const {
    m_positions.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SCENE_POSITION_BINDING);
    m_normals.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SCENE_NORMAL_BINDING);
    m_uvs.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SCENE_UV_BINDING);
    m_materialIds.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SCENE_MATERIAL_ID_BINDING);
    m_indices.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SCENE_INDEX_BINDING);
    m_vertexExtras.bindBase(GL_SHADER_STORAGE_BUFFER, SVOGI_SCENE_VERTEX_EXTRAS_BINDING);
}

std::uint32_t GpuScene::meshTriangleCount(std::size_t mesh) const {
    SVOGI_CHECK(mesh < meshCount(), "GpuScene: mesh {} out of range (the scene has {} meshes)",
                mesh, meshCount());
    return m_meshIndexCount[mesh] / 3;
}

void GpuScene::drawMesh(std::size_t mesh) const {
    SVOGI_CHECK(mesh < meshCount(), "GpuScene: mesh {} out of range (the scene has {} meshes)",
                mesh, meshCount());
    drawIndices(m_meshFirstIndex[mesh], m_meshIndexCount[mesh]);
}

void GpuScene::draw(ScenePart part) const {
    const TriangleRange range = triangles(part);
    drawIndices(range.first * 3, range.count * 3);
}

void GpuScene::drawIndices(std::uint32_t first, std::uint32_t count) const {
    bindMaterials();
    m_vertexArray.bind();
    if (count == 0)
        return;
    // The offset into the bound element buffer, in bytes, passed as a pointer (GL's API).
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::uintptr_t{first} * sizeof(std::uint32_t)));
}

GpuScene::TriangleRange GpuScene::triangles(ScenePart part) const {
    switch (part) {
        case ScenePart::Static:
            return {0, m_dynamicFirstIndex / 3};
        case ScenePart::Dynamic:
            return {m_dynamicFirstIndex / 3, (m_indexCount - m_dynamicFirstIndex) / 3};
        case ScenePart::All:
            break;
    }
    return {0, m_indexCount / 3};
}

void GpuScene::updatePositions(const Scene& scene, std::size_t mesh) {
    SVOGI_CHECK(mesh < meshCount() && mesh < scene.meshes.size(),
                "GpuScene: mesh {} out of range (the scene has {} meshes)", mesh, meshCount());
    const std::vector<glm::vec3>& positions = scene.meshes[mesh].positions;
    SVOGI_CHECK(positions.size() == m_meshVertexCount[mesh],
                "GpuScene: mesh {} has {} positions, {} were uploaded", mesh, positions.size(),
                m_meshVertexCount[mesh]);
    m_positions.uploadValues(std::span<const glm::vec3>(positions), m_meshFirstVertex[mesh]);
}

std::size_t GpuScene::bytes() const {
    return m_positions.size() + m_normals.size() + m_uvs.size() + m_materialIds.size() +
           m_vertexExtras.size() + m_indices.size() + m_materials.size() + m_baseColors.bytes();
}

}  // namespace svogi
