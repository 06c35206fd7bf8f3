// The texture-sampling rule of core/scene/texture_sampling.hpp on the GPU, for every stage that
// reads a material's textures (the G-buffer through material.glsl, both voxelizers through
// voxel_surface_attributes.glsl, the shadow maps' alpha mask), so that they do not diverge.
//
// Texels are read with texelFetch and filtered here, not by a sampler object: the wrap modes
// and filters are per material (GpuTextureRef), and one draw covers every material, while
// sampler state is per unit; fetching by hand also makes the wrap of each texel index exactly
// the CPU rule's (GL's own rule) at every level. texelFetch decodes the sRGB array
// (u_colorTextures); the GL_RGBA8 view (u_dataTextures) reads the same bytes as stored.
//
// Needs shared/scene_types.h included before it.
#include "../shared/bindings.h"

layout(binding = SVOGI_BASE_COLOR_UNIT) uniform sampler2DArray u_colorTextures;
layout(binding = SVOGI_LINEAR_TEXTURE_UNIT) uniform sampler2DArray u_dataTextures;

// Texel index i of a level n wide, wrapped as GL does (GLSL's % is undefined for negative
// operands, hence the two branches).
int textureRefWrap(int i, int n, uint mode) {
    if (mode == SVOGI_WRAP_CLAMP_TO_EDGE) {
        return clamp(i, 0, n - 1);
    }
    if (mode == SVOGI_WRAP_MIRRORED_REPEAT) {
        const int period = 2 * n;
        const int p = i >= 0 ? i % period : (period - 1) - ((-i - 1) % period);
        return p < n ? p : period - 1 - p;
    }
    return i >= 0 ? i % n : (n - 1) - ((-i - 1) % n);
}

// floor(x) as texel indices, kept within 2^30 (no texel precision is left beyond).
ivec2 textureRefFloor(vec2 x) {
    return ivec2(floor(clamp(x, vec2(-1073741824.0), vec2(1073741824.0))));
}

vec4 textureRefTexel(sampler2DArray s, GpuTextureRef r, ivec2 texel, int level, ivec2 size) {
    const ivec2 wrapped = ivec2(textureRefWrap(texel.x, size.x, r.wrap & 0xFFu),
                                textureRefWrap(texel.y, size.y, (r.wrap >> 8) & 0xFFu));
    return texelFetch(s, ivec3(wrapped, r.layer), level);
}

// The transformed coordinate st of the reference's uv set.
vec2 textureRefUv(GpuTextureRef r, vec2 uv0, vec2 uv1) {
    const vec2 uv = r.texCoord == 1u ? uv1 : uv0;
    return vec2(dot(r.uvRow0.xy, uv) + r.uvRow0.z, dot(r.uvRow1.xy, uv) + r.uvRow1.z);
}

// The texture's own size at `level`: a layer holds it from its top-left corner, repeated
// (gpu/scene/gpu_scene.hpp storedTextureSize), so texel indices wrap in this size, not the
// layer's; level L of a power-of-two texture is its own mip level.
ivec2 textureRefSize(GpuTextureRef r, int level) {
    return max(ivec2(int(r.uvRow0.w), int(r.uvRow1.w)) >> level, ivec2(1));
}

// One level, nearest or bilinear (between the four texels around st * size - 1/2).
vec4 textureRefSampleLevel(sampler2DArray s, GpuTextureRef r, vec2 st, int level, uint filterMode) {
    const ivec2 size = textureRefSize(r, level);
    if (filterMode == SVOGI_FILTER_NEAREST) {
        return textureRefTexel(s, r, textureRefFloor(st * vec2(size)), level, size);
    }
    const vec2 x = st * vec2(size) - 0.5;
    const ivec2 i0 = textureRefFloor(x);
    const vec2 f = x - vec2(i0);
    const vec4 t00 = textureRefTexel(s, r, i0, level, size);
    const vec4 t10 = textureRefTexel(s, r, i0 + ivec2(1, 0), level, size);
    const vec4 t01 = textureRefTexel(s, r, i0 + ivec2(0, 1), level, size);
    const vec4 t11 = textureRefTexel(s, r, i0 + ivec2(1, 1), level, size);
    return mix(mix(t00, t10, f.x), mix(t01, t11, f.x), f.y);
}

// The voxelizers' read (the CPU rule): level 0 with the magnification filter.
vec4 textureRefLevel0(sampler2DArray s, GpuTextureRef r, vec2 st) {
    return textureRefSampleLevel(s, r, st, 0, r.filters & 0xFFu);
}

// The G-buffer's read, given the screen derivatives of the unwrapped st (so a wrap seam does
// not pick the smallest level): GL's lambda = log2 of the larger derivative in level-0 texels.
// Magnified (lambda <= 0): level 0 with the magnification filter, the voxelizers' read.
// Minified without mipmaps: level 0 with the minification filter. Minified with mipmaps: the
// minification filter on the two nearest levels, blended linearly (*_MIPMAP_LINEAR).
vec4 textureRefGrad(sampler2DArray s, GpuTextureRef r, vec2 st, vec2 dx, vec2 dy) {
    const vec2 size = vec2(textureRefSize(r, 0));
    const float lambda = log2(max(length(dx * size), length(dy * size)));
    const uint minFilter = (r.filters >> 8) & 0xFFu;
    if (!(lambda > 0.0)) {
        return textureRefLevel0(s, r, st);
    }
    if (((r.filters >> 16) & 1u) == 0u) {
        return textureRefSampleLevel(s, r, st, 0, minFilter);
    }
    // The texture's own levels (down to 1x1), within the array's.
    const ivec2 size0 = textureRefSize(r, 0);
    const int own = int(floor(log2(float(max(size0.x, size0.y)))));
    const int last = min(textureQueryLevels(s) - 1, own);
    const float level = min(lambda, float(last));
    const int l0 = int(floor(level));
    const int l1 = min(l0 + 1, last);
    return mix(textureRefSampleLevel(s, r, st, l0, minFilter),
               textureRefSampleLevel(s, r, st, l1, minFilter), level - float(l0));
}

// The normal map's rule (core/scene/material_point.hpp): t made orthogonal to the unit normal n,
// b = sign(w) cross(n, t), normalize(T x + B y + N z) for (x, y, z) = (2 texel - 1) *
// (scale, scale, 1). n unchanged where the tangent is absent (0) or parallel to n.
vec3 normalMapped(vec3 n, vec4 tangent, vec3 texel, float scale) {
    vec3 t = tangent.xyz - n * dot(n, tangent.xyz);
    const float tangentLength2 = dot(t, t);
    if (!(tangentLength2 > 1e-24)) {
        return n;
    }
    t *= inversesqrt(tangentLength2);
    const vec3 b = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
    const vec3 m = (2.0 * texel - 1.0) * vec3(scale, scale, 1.0);
    const vec3 mapped = m.x * t + m.y * b + m.z * n;
    const float mappedLength2 = dot(mapped, mapped);
    return mappedLength2 > 1e-24 ? mapped * inversesqrt(mappedLength2) : n;
}
