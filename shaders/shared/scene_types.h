// Structs shared by C++ and GLSL (std430 layout, no bool). C++ includes it through
// gpu/scene/gpu_scene.hpp; GLSL through `#include "../shared/scene_types.h"` from shaders/include/
// or `#include "shared/scene_types.h"` from a stage file in shaders/.
#ifndef SVOGI_SCENE_TYPES_H
#define SVOGI_SCENE_TYPES_H

#include "bindings.h"
#include "host_types.h"

// The scene's bindings are in bindings.h. Its textures are one GL_SRGB8_ALPHA8 2D array (one
// layer per Scene::textures entry) at SVOGI_BASE_COLOR_UNIT, read decoded for colour uses (base
// colour, emissive), and a GL_RGBA8 view of the same texels at SVOGI_LINEAR_TEXTURE_UNIT, read
// as stored for data uses (normal, metallic-roughness); shaders/include/texture_ref.glsl samples
// them. For the compute voxelizer, its vertex and index buffers are storage buffers at
// SVOGI_SCENE_*_BINDING: float positions[3 v + k], float normals[3 v + k], vec2 uvs[v],
// uint materialIds[v], uint indices[3 t + k], GpuVertexExtras extras[v]
// (GpuScene::bindTrianglesForCompute).

// Alpha modes (svogi::AlphaMode).
#define SVOGI_ALPHA_OPAQUE 0u
#define SVOGI_ALPHA_MASK 1u
#define SVOGI_ALPHA_BLEND 2u

// Wrap modes and filters (svogi::TextureWrap, svogi::TextureFilter).
#define SVOGI_WRAP_REPEAT 0u
#define SVOGI_WRAP_CLAMP_TO_EDGE 1u
#define SVOGI_WRAP_MIRRORED_REPEAT 2u
#define SVOGI_FILTER_LINEAR 0u
#define SVOGI_FILTER_NEAREST 1u

// A vertex's attributes beyond position, normal, uv and material, 48 bytes in std430 (also the
// vertex attributes 4, 5, 6 of GpuScene's vertex array, one interleaved buffer): COLOR_0
// (white where the mesh has none), the tangent with the bitangent sign in w (0 where the mesh
// has none: no normal mapping), TEXCOORD_1 (0 where absent).
struct GpuVertexExtras {
    SVOGI_VEC4 color;
    SVOGI_VEC4 tangent;
    SVOGI_FLOAT uv1x;
    SVOGI_FLOAT uv1y;
    SVOGI_FLOAT pad0;
    SVOGI_FLOAT pad1;
};

// A material's use of a texture (svogi::TextureRef), 48 bytes in std430.
struct GpuTextureRef {
    // KHR_texture_transform as a 2x3 matrix: st = (dot(uvRow0.xy, uv) + uvRow0.z,
    // dot(uvRow1.xy, uv) + uvRow1.z); uvRow0.w, uvRow1.w: the texture's stored width and
    // height (its layer repeats it from the top-left corner; GpuScene).
    SVOGI_VEC4 uvRow0;
    SVOGI_VEC4 uvRow1;
    SVOGI_INT layer;      // layer of the texture arrays, -1 for none
    SVOGI_UINT texCoord;  // 0: TEXCOORD_0, 1: TEXCOORD_1
    SVOGI_UINT wrap;      // wrapS | wrapT << 8 (SVOGI_WRAP_*)
    SVOGI_UINT filters;   // magFilter | minFilter << 8 (SVOGI_FILTER_*) | mipmaps << 16
};

// One material, 256 bytes in std430 (the texture references start at byte 64).
struct GpuMaterial {
    SVOGI_VEC4 baseColor;  // linear RGBA factor
    SVOGI_VEC4 emission;   // rgb: emitted radiance (factor * strength); w: 1 when voxels carry
                           // it, 0 for a light's own surface (Material::isLightSurface)
    SVOGI_FLOAT roughness;
    SVOGI_FLOAT metallic;
    SVOGI_FLOAT alphaCutoff;
    SVOGI_FLOAT normalScale;
    SVOGI_UINT alphaMode;
    SVOGI_UINT doubleSided;
    SVOGI_UINT pad0;
    SVOGI_UINT pad1;
    GpuTextureRef baseColorTexture;          // sRGB, times baseColor
    GpuTextureRef emissiveTexture;           // sRGB, times emission.rgb
    GpuTextureRef metallicRoughnessTexture;  // linear: roughness * G, metallic * B
    GpuTextureRef normalTexture;             // linear tangent-space normal
};

#endif
