#pragma once
// The scene model: what every loader produces and every stage consumes. Plain data, no GL.
// Geometry is stored in world space (node transforms are applied by the loaders); each Mesh
// is one glTF primitive, i.e. one material per mesh.

#include "core/scene/bounds.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace svogi {

enum class AlphaMode : uint32_t { Opaque = 0, Mask = 1, Blend = 2 };
const char* toString(AlphaMode mode);

/// An 8-bit RGBA image used as a material texture. How its channels are decoded depends on the
/// use (glTF): base colour and emissive are sRGB-encoded colour; normal and metallic-roughness
/// textures are linear data. One image may serve several uses.
struct Texture {
    std::string name;
    std::filesystem::path source;  ///< file it came from (empty when embedded)
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba8;  ///< width * height * 4 bytes, row 0 at the top
};

/// glTF sampler wrap modes (the GL values' order is not kept: these index the shaders' switch).
enum class TextureWrap : uint32_t { Repeat = 0, ClampToEdge = 1, MirroredRepeat = 2 };
/// Magnification and minification, as far as svogi samples: bilinear or nearest texel (a glTF
/// minFilter's mipmap part picks the G-buffer's mip filtering; the voxelizers read level 0).
enum class TextureFilter : uint32_t { Linear = 0, Nearest = 1 };

/// A material's use of a texture: glTF's textureInfo (texture, texCoord), its sampler and its
/// KHR_texture_transform, applied as uv' = T(offset) R(rotation) S(scale) uv.
struct TextureRef {
    int texture = -1;  ///< index into Scene::textures, -1 for none
    int texCoord = 0;  ///< 0: Mesh::uvs, 1: Mesh::uvs1
    TextureWrap wrapS = TextureWrap::Repeat;
    TextureWrap wrapT = TextureWrap::Repeat;
    TextureFilter magFilter = TextureFilter::Linear;
    TextureFilter minFilter = TextureFilter::Linear;
    bool mipmaps = true;  ///< whether minification uses mip levels (G-buffer only)
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;  ///< radians, counter-clockwise in uv space as the extension defines
    glm::vec2 scale{1.0f};

    bool present() const { return texture >= 0; }
    /// Whether KHR_texture_transform changes uv (offset 0, rotation 0, scale 1 do not).
    bool hasTransform() const;
    /// The uv at which the texture is read for the vertex uv `uv` (the transform only; wrapping
    /// is the sampler's, core/scene/texture_sampling.hpp).
    glm::vec2 transformUv(glm::vec2 uv) const;
    bool operator==(const TextureRef&) const = default;
};

/// glTF 2.0 metallic-roughness material, editable after load (the viewer changes it live).
/// Defaults are those of a material that names nothing; glTF's own default material (a
/// primitive without one) is metallic 1 and roughness 1, which the glTF loader sets.
struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};  ///< linear RGBA; times COLOR_0 and the texture
    TextureRef baseColorTexture{};    ///< sRGB colour
    glm::vec3 emissiveFactor{0.0f};   ///< linear RGB
    float emissiveStrength = 1.0f;    ///< KHR_materials_emissive_strength
    TextureRef emissiveTexture{};     ///< sRGB colour, times emissiveFactor * emissiveStrength
    float roughness = 1.0f;
    float metallic = 0.0f;
    /// Linear: roughness times G, metallic times B (glTF's channel assignment).
    TextureRef metallicRoughnessTexture{};
    /// Tangent-space normal map, linear RGB = (n + 1) / 2, x and y scaled by normalScale.
    TextureRef normalTexture{};
    float normalScale = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;  ///< used when alphaMode == Mask
    bool doubleSided = false;
    /// The visible surface of one of the scene's lights (the Cornell box's ceiling quad): the
    /// camera sees its emission, but the light itself delivers that light (direct and through
    /// injection), so its voxels carry no emission; otherwise the light would count twice.
    bool isLightSurface = false;

    /// Emitted radiance, linear RGB (W sr^-1 m^-2 per unit of colour), before the emissive
    /// texture (which scales it per texel).
    glm::vec3 emission() const { return emissiveFactor * emissiveStrength; }
    bool isEmissive() const { return glm::any(glm::greaterThan(emission(), glm::vec3(0.0f))); }
    /// The emission its voxels carry: emission(), or 0 for a light's surface.
    glm::vec3 voxelEmission() const { return isLightSurface ? glm::vec3(0.0f) : emission(); }
    /// Glossy: it has a specular lobe worth a cone (roughness below 1 or any metal).
    bool isGlossy() const { return roughness < 1.0f || metallic > 0.0f; }
};

enum class LightType : uint32_t { Point = 0, Directional = 1, Spot = 2 };
const char* toString(LightType type);

/// A KHR_lights_punctual light. Units as glTF defines them: intensity in candela (lm/sr) for
/// point and spot lights, in lux (lm/m^2) for directional lights. A point light with a
/// radius > 0 is a sphere light (soft shadows); the radius comes from the light's `extras`.
struct Light {
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 color{1.0f};  ///< linear RGB
    float intensity = 1.0f;
    glm::vec3 position{0.0f};  ///< world space (point, spot)
    glm::vec3 direction{0.0f, -1.0f,
                        0.0f};             ///< unit, the way the light travels (spot, directional)
    float radius = 0.0f;                   ///< sphere radius in metres, 0 for a true point
    float range = 0.0f;                    ///< 0 = infinite
    float innerConeAngle = 0.0f;           ///< radians (spot)
    float outerConeAngle = 0.7853981634f;  ///< radians (spot), glTF default pi/4
    /// Spot falloff t^exponent, t = saturate((cos(angle) - cos(outer)) / (cos(inner) -
    /// cos(outer))): 2 is the glTF viewer convention (smooth); 1 with inner 0 and outer 90
    /// degrees is a diffuse (Lambertian) emitter facing along the axis, I = I0 cos(angle).
    float spotExponent = 2.0f;
    /// The material of the emissive surface this light stands in for (the Cornell box's
    /// ceiling quad, Material::isLightSurface), -1 for none. A path-traced reference renders
    /// that surface as the emitter instead of this light (svogi export --mitsuba).
    int surfaceMaterial = -1;

    /// Field by field (the renderer finds the lights that moved by comparing them).
    bool operator==(const Light&) const = default;
};

/// A perspective camera.
struct Camera {
    std::string name;
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f, 0.0f, -1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float yfov = 0.8f;         ///< vertical field of view, radians
    float aspectRatio = 0.0f;  ///< width / height; 0 = take it from the image
    float znear = 0.01f;
    float zfar = 0.0f;  ///< 0 = infinite
};

/// One triangle mesh with one material. Every vertex attribute is either empty or the size of
/// positions.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;   ///< TEXCOORD_0
    std::vector<glm::vec2> uvs1;  ///< TEXCOORD_1 (a material's texCoord 1)
    /// COLOR_0, linear RGBA (alpha 1 for a VEC3 attribute): multiplies the base colour.
    std::vector<glm::vec4> colors;
    /// xyz the unit tangent, w the bitangent's sign (+1 or -1): b = w cross(n, t), as glTF's
    /// TANGENT; from the file, or generated for a normal-mapped mesh
    /// (core/scene/mesh_tangents.hpp).
    std::vector<glm::vec4> tangents;
    std::vector<uint32_t> indices;  ///< three per triangle
    uint32_t material = 0;          ///< index into Scene::materials
    /// A dynamic object (core/scene/dynamic_objects.hpp): re-voxelized each frame it moves, while
    /// the static meshes are voxelized once. glTF extras "svogi_dynamic", or --dynamic NAME.
    bool dynamic = false;

    size_t triangleCount() const { return indices.size() / 3; }
    Bounds3f bounds() const;
};

struct Scene {
    std::string name;
    std::filesystem::path source;  ///< file it was loaded from, empty for procedural scenes
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Light> lights;
    std::vector<Camera> cameras;

    size_t triangleCount() const;
    size_t vertexCount() const;
    Bounds3f bounds() const;

    /// Throws svogi::Error naming `source` and the problem when the scene cannot be rendered:
    /// no triangles, non-finite positions, coordinates too large or a scene too small for
    /// float32 (whyOutsideFloatRange, core/scene/position_precision.hpp), out-of-range indices or
    /// material references, texture references that do not exist. Loaders call it before returning.
    void validate() const;
};

/// A camera for scenes that bring none: on the +z side of the bounds, looking at their centre
/// along -z (slightly from above), with a 40 degree vertical field of view and far enough to
/// see the whole bounding sphere.
Camera makeDefaultCamera(const Bounds3f& bounds);

/// The camera to render from: scene.cameras[index], or makeDefaultCamera() for a scene
/// without cameras when index is 0. Throws svogi::Error for an index that does not exist.
Camera selectCamera(const Scene& scene, int index);

/// Computes area-weighted per-vertex normals for a mesh that has none.
void computeVertexNormals(Mesh& mesh);

}  // namespace svogi
