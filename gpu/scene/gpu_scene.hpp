#pragma once
// The scene on the GPU, shared by every stage that draws it (voxelize, shadow maps,
// G-buffer): one vertex array over all meshes with the material index per vertex, so that
// the whole scene is one draw; materials in a shader storage buffer (GpuMaterial, shared
// with GLSL in shaders/shared/scene_types.h); all textures as layers of one sRGB 2D texture
// array, resampled to a common size, with a GL_RGBA8 view of it for the textures that hold
// data (normal, metallic-roughness), which must not be sRGB-decoded.
//
// Vertex attributes: 0 position (vec3, world space), 1 normal (vec3), 2 uv (vec2),
// 3 material (uint), 4 uv1 (vec2), 5 COLOR_0 (vec4), 6 tangent (vec4) (4-6 one interleaved
// buffer of GpuVertexExtras). Bindings: materials at SSBO SVOGI_MATERIAL_BINDING, textures at
// units SVOGI_BASE_COLOR_UNIT (sRGB) and SVOGI_LINEAR_TEXTURE_UNIT (the linear view).

#include "core/scene/scene.hpp"
#include "gpu/platform/gl_objects.hpp"
#include "gpu/platform/texture_view.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "shaders/shared/scene_types.h"

namespace svogi {

/// Which meshes a draw or a voxelization covers: all, the static ones (voxelized once) or the
/// dynamic ones (re-voxelized when they move; core/scene/dynamic_objects.hpp).
enum class ScenePart { All, Static, Dynamic };

static_assert(sizeof(GpuTextureRef) == 48, "GpuTextureRef must match its std430 layout");
static_assert(sizeof(GpuMaterial) == 256, "GpuMaterial must match its std430 layout");
static_assert(offsetof(GpuMaterial, baseColorTexture) == 64, "GpuMaterial's std430 offsets");
static_assert(sizeof(GpuVertexExtras) == 48, "GpuVertexExtras must match its std430 layout");

struct GpuSceneOptions {
    /// Largest side of a texture as stored; larger textures are downsampled to it.
    int maxTextureSize = 1024;
};

/// The size a texture is stored at: its own, each side capped at `maxTextureSize`. Each layer
/// of the texture array holds one texture at this size, repeated over the layer from its
/// top-left corner (the layer is as large as the largest texture), so that level 0 holds the
/// file's texels exactly, as the CPU rule reads them (core/scene/texture_sampling.hpp), and the mip
/// levels of a power-of-two texture are its own.
glm::ivec2 storedTextureSize(const Texture& texture, int maxTextureSize);

class GpuScene {
  public:
    /// Uploads the scene. Throws svogi::Error when it is invalid (Scene::validate()).
    explicit GpuScene(const Scene& scene, const GpuSceneOptions& options = {});

    /// A range of triangles of the index buffer (first triangle, count).
    struct TriangleRange {
        std::uint32_t first = 0;
        std::uint32_t count = 0;
    };

    /// Binds the vertex array, the material buffer and the texture array, and draws the
    /// triangles of `part` with one glDrawElements (static meshes come first in the index
    /// buffer, dynamic ones after, so each part is one range).
    void draw(ScenePart part = ScenePart::All) const;
    /// The triangles of `part` in the index buffer.
    TriangleRange triangles(ScenePart part) const;
    /// Re-uploads the positions of mesh `mesh` from `scene` (a dynamic object moved); its
    /// vertex count must be the uploaded one (svogi::Error otherwise).
    void updatePositions(const Scene& scene, std::size_t mesh);
    /// Meshes of the scene, in Scene::meshes order (each one index range of the one buffer).
    std::size_t meshCount() const { return m_meshIndexCount.size(); }
    /// Triangles of mesh `mesh` (< meshCount(), else svogi::Error).
    std::uint32_t meshTriangleCount(std::size_t mesh) const;
    /// As draw(), for the triangles of one mesh only (its index range); svogi::Error for
    /// mesh >= meshCount(). Stages that need per-mesh results (the solid voxelizer) use it.
    void drawMesh(std::size_t mesh) const;
    /// Re-uploads the materials (they are editable after load; the viewer changes them).
    void updateMaterials(const Scene& scene);
    /// Binds the material buffer and the texture array only.
    void bindMaterials() const;
    /// Binds the vertex and index buffers as shader storage buffers at SVOGI_SCENE_*_BINDING
    /// (shaders/shared/scene_types.h), for compute shaders that read triangles.
    void bindTrianglesForCompute() const;

    /// The triangles uploaded: the scene's less its exact repeats (repeatedTriangles()).
    std::uint32_t triangleCount() const { return m_indexCount / 3; }
    /// Triangles left out because they repeat an earlier triangle of their mesh exactly
    /// (indicesWithoutRepeats, core/scene/geometry_audit.hpp).
    std::size_t repeatedTriangles() const { return m_repeatedTriangles; }
    /// GPU bytes of the vertex, index and material buffers and of the texture array.
    std::size_t bytes() const;
    bool hasEmissiveMaterial() const { return m_maxEmission > 0.0f; }
    /// Whether a material is alpha-masked (AlphaMode::Mask): passes that cut out masked texels
    /// read the materials only then (ShadowMapStage).
    bool hasAlphaMaskedMaterial() const { return m_alphaMasked; }
    /// The largest emitted radiance component of any material (for fixed-point scales).
    float maxEmission() const { return m_maxEmission; }

  private:
    GlBuffer m_positions;
    GlBuffer m_normals;
    GlBuffer m_uvs;
    GlBuffer m_materialIds;
    GlBuffer m_vertexExtras;
    GlBuffer m_indices;
    GlBuffer m_materials;
    GlTexture m_baseColors;
    GlTextureView m_linearTextures;
    int m_maxTextureSize = 1024;
    GlVertexArray m_vertexArray;
    std::uint32_t m_indexCount = 0;
    void drawIndices(std::uint32_t first, std::uint32_t count) const;

    static constexpr std::uint32_t kNoDynamicPart = 0xFFFFFFFFu;
    // Mesh i's indices are [m_meshFirstIndex[i], + m_meshIndexCount[i]), its vertices
    // [m_meshFirstVertex[i], + m_meshVertexCount[i]); the dynamic part's indices start at
    // m_dynamicFirstIndex (m_indexCount when there is none).
    std::vector<std::uint32_t> m_meshFirstIndex;
    std::vector<std::uint32_t> m_meshIndexCount;
    std::vector<std::uint32_t> m_meshFirstVertex;
    std::vector<std::uint32_t> m_meshVertexCount;
    std::uint32_t m_dynamicFirstIndex = kNoDynamicPart;
    std::size_t m_repeatedTriangles = 0;
    float m_maxEmission = 0.0f;
    bool m_alphaMasked = false;
};

/// A texture reference as the GPU reads it (layer = Scene::textures index, -1 for none);
/// `storedSize` is the texture's storedTextureSize (ignored without a texture).
GpuTextureRef toGpuTextureRef(const TextureRef& ref, glm::ivec2 storedSize);
/// The materials as the GPU sees them; texture layers as assigned by GpuScene.
std::vector<GpuMaterial> toGpuMaterials(const Scene& scene, int maxTextureSize = 1024);

}  // namespace svogi
