#version 450
// Shadow map pass: depth only. Cube and spot maps store linear distance from the light times
// uShadowMap.depthPerMetre (1 / far) so that depth precision is uniform and a cube lookup needs no
// projection; directional maps keep the orthographic depth, which is linear already.
#include "shared/bindings.h"
// The light's position, the depth scale and the kind of depth: `uShadowMap`, a ShadowMapParams.
// (Before the variant's includes: the includer expands each file once, also inside an #ifdef.)
#include "shared/shadow_map_params.h"

// Two variants (ShadowMapStage): with SVOGI_SHADOW_ALPHA_MASK defined, where some material of the
// scene is alpha-masked, each fragment reads its material and discards the masked-out texels;
// without it (no such material) the pass writes the depth alone. The material read costs: on
// llvmpipe the Cornell box's 1024^2 cube map took 4.8 s with it and about 0.1 s without.
#ifdef SVOGI_SHADOW_ALPHA_MASK
#include "shared/scene_types.h"

layout(std430, binding = SVOGI_MATERIAL_BINDING) readonly buffer Materials {
    GpuMaterial materials[];
};
#include "texture_ref.glsl"
#endif

in vec3 vWorld;
in vec2 vUv;
in vec2 vUv1;
in float vColorAlpha;  // COLOR_0's alpha
flat in uint vMaterial;

void main() {
#ifdef SVOGI_SHADOW_ALPHA_MASK
    // Derivatives first (they need uniform control flow), of the inputs only (a helper
    // invocation may read storage buffers as zero; material.glsl's SurfaceUv).
    const vec2 dx0 = dFdx(vUv), dy0 = dFdy(vUv), dx1 = dFdx(vUv1), dy1 = dFdy(vUv1);
    const GpuMaterial material = materials[vMaterial];
    const GpuTextureRef baseTexture = material.baseColorTexture;
    const vec2 st = textureRefUv(baseTexture, vUv, vUv1);
    const bool second = baseTexture.texCoord == 1u;
    const mat2 linear = mat2(baseTexture.uvRow0.x, baseTexture.uvRow1.x, baseTexture.uvRow0.y,
                             baseTexture.uvRow1.y);
    const vec2 dx = linear * (second ? dx1 : dx0), dy = linear * (second ? dy1 : dy0);
    // Alpha-masked leaves and grilles let light through where the voxelizer sees no surface.
    if (material.alphaMode == SVOGI_ALPHA_MASK) {
        float alpha = material.baseColor.a * vColorAlpha;
        if (baseTexture.layer >= 0) alpha *= textureRefGrad(u_colorTextures, baseTexture, st, dx, dy).a;
        if (alpha < material.alphaCutoff) discard;
    }
#endif
    gl_FragDepth =
        uShadowMap.radial != 0 ? distance(vWorld, uShadowMap.lightPosition) * uShadowMap.depthPerMetre : gl_FragCoord.z;
}
