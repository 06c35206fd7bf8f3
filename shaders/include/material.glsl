// Materials as GpuScene binds them (gpu/scene/gpu_scene.hpp), for the G-buffer: the rule of
// core/scene/material_point.hpp with the textures read by textureRefGrad (texture_ref.glsl).
#include "../shared/bindings.h"

#include "../shared/scene_types.h"

layout(std430, binding = SVOGI_MATERIAL_BINDING) readonly buffer Materials {
    GpuMaterial materials[];
};
#include "texture_ref.glsl"

// The surface's two uv sets and their screen derivatives, taken before any branch or discard
// (derivatives need uniform control flow) and of the interpolated inputs only: a helper
// invocation may read storage buffers as zero (llvmpipe does), so a derivative of a value
// computed from the material would be garbage where a 2x2 quad straddles a triangle edge.
struct SurfaceUv {
    vec2 uv0;
    vec2 uv1;
    vec2 dx0;
    vec2 dy0;
    vec2 dx1;
    vec2 dy1;
};

SurfaceUv surfaceUv(vec2 uv0, vec2 uv1) {
    return SurfaceUv(uv0, uv1, dFdx(uv0), dFdy(uv0), dFdx(uv1), dFdy(uv1));
}

// The texture's value (textureRefGrad, with the uv derivatives carried through the transform's
// linear part), or white without one.
vec4 materialTexture(sampler2DArray s, GpuTextureRef r, SurfaceUv p) {
    if (r.layer < 0) {
        return vec4(1.0);
    }
    const bool second = r.texCoord == 1u;
    const mat2 linear = mat2(r.uvRow0.x, r.uvRow1.x, r.uvRow0.y, r.uvRow1.y);
    return textureRefGrad(s, r, textureRefUv(r, p.uv0, p.uv1),
                          linear * (second ? p.dx1 : p.dx0), linear * (second ? p.dy1 : p.dy0));
}
