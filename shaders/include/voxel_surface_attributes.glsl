// A voxel fragment's surface attributes from its triangle's material, one piece for both
// voxelizer methods (the rasterizer's fragment shader, shaders/voxelize.frag.glsl, and the
// triangle-parallel compute voxelizer, shaders/voxelize_compute.comp.glsl), so that both follow
// core/reference/cpu_voxelizer.hpp's rule 6 (core/scene/material_point.hpp): albedo = base colour factor *
// COLOR_0 * the base-colour texture, alpha modes (MASK drops the fragment below the cutoff and
// sets opacity 1, BLEND keeps alpha, OPAQUE sets 1), the interpolated vertex normal
// renormalised (the face normal where it vanishes) and normal-mapped, emission = the
// material's emission() * the emissive texture. Textures are read at level 0 with their
// reference's sampler (texture_ref.glsl's textureRefLevel0, the CPU rule).
//
// Declares the materials buffer (SSBO SVOGI_MATERIAL_BINDING) and the texture arrays (units
// SVOGI_BASE_COLOR_UNIT and SVOGI_LINEAR_TEXTURE_UNIT); needs shared/scene_types.h included
// before it.
#include "../shared/bindings.h"

layout(std430, binding = SVOGI_MATERIAL_BINDING) readonly buffer Materials {
    GpuMaterial materials[];
};
#include "texture_ref.glsl"

// The interpolated vertex attributes a voxel fragment's attributes come from.
struct VoxelSurfacePoint {
    vec3 normal;
    vec2 uv;
    vec2 uv1;
    vec4 color;
    vec4 tangent;
};

vec4 voxelTexture(sampler2DArray s, GpuTextureRef r, VoxelSurfacePoint p) {
    return r.layer < 0 ? vec4(1.0) : textureRefLevel0(s, r, textureRefUv(r, p.uv, p.uv1));
}

// False when the material's alpha mask drops the fragment.
bool voxelSurfaceAttributes(uint materialIndex, VoxelSurfacePoint p, vec3 faceNormal,
                            out vec4 albedo, out vec3 normal, out vec3 emission) {
    const GpuMaterial material = materials[materialIndex];
    albedo = material.baseColor * p.color *
             voxelTexture(u_colorTextures, material.baseColorTexture, p);
    if (material.alphaMode == SVOGI_ALPHA_MASK) {
        if (albedo.a < material.alphaCutoff) {
            normal = vec3(0.0);
            emission = vec3(0.0);
            return false;
        }
        albedo.a = 1.0;
    } else if (material.alphaMode == SVOGI_ALPHA_OPAQUE) {
        albedo.a = 1.0;
    }
    const float length2 = dot(p.normal, p.normal);
    normal = length2 > 1e-38 ? p.normal * inversesqrt(length2) : faceNormal;
    if (material.normalTexture.layer >= 0) {
        normal = normalMapped(normal, p.tangent,
                              voxelTexture(u_dataTextures, material.normalTexture, p).rgb,
                              material.normalScale);
    }
    emission = material.emission.rgb * material.emission.w *
               voxelTexture(u_colorTextures, material.emissiveTexture, p).rgb;
    return true;
}
