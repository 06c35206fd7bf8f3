// Packed leaf attributes of the octree (gpu/octree/octree_leaves.hpp; the C++ side is
// core/reference/packed_attributes.hpp, the same arithmetic):
//   normal: 10-10-10-2, x, y, z as round((n + 1) * 511) (0..1022, the fragments' own
//           quantisation, exact for 0 and +-1) in bits 0..29, bit 30 "occupied", bit 31 "has a
//           direction" (without one the components are 0 and the normal decodes to 0);
//   emission: RGB as fp16 (packHalf2x16: r | g << 16, b), HDR-safe up to 65504;
//   radiance (octree_inject, voxel_bounce, the filter's input): premultiplied RGBA as fp16 in
//   two words (r | g << 16, b | a << 16), the format of the dense volume's radiance texture
//   (RGBA16F).

uint packLeafNormal(vec4 normal) {
    const bool hasDirection = dot(normal.xyz, normal.xyz) > 0.0;
    const uvec3 q =
        hasDirection ? uvec3(round((clamp(normal.xyz, -1.0, 1.0) + 1.0) * 511.0)) : uvec3(0u);
    return q.x | (q.y << 10u) | (q.z << 20u) | (normal.w > 0.0 ? 1u << 30u : 0u) |
           (hasDirection ? 1u << 31u : 0u);
}

// The unit normal (renormalised after quantisation; 0 without a direction), w = 1 when occupied.
vec4 unpackLeafNormal(uint word) {
    const float occupied = (word & (1u << 30u)) != 0u ? 1.0 : 0.0;
    if ((word & (1u << 31u)) == 0u) return vec4(0.0, 0.0, 0.0, occupied);
    const vec3 n = vec3(uvec3(word, word >> 10u, word >> 20u) & 1023u) / 511.0 - 1.0;
    const float length2 = dot(n, n);
    return vec4(length2 > 0.0 ? n * inversesqrt(length2) : vec3(0.0), occupied);
}

uvec2 packLeafEmission(vec3 emission) {
    return uvec2(packHalf2x16(emission.rg), packHalf2x16(vec2(emission.b, 0.0)));
}

vec3 unpackLeafEmission(uvec2 words) {
    return vec3(unpackHalf2x16(words.x), unpackHalf2x16(words.y).x);
}

uvec2 packLeafRadiance(vec4 radiance) {
    return uvec2(packHalf2x16(radiance.rg), packHalf2x16(radiance.ba));
}

vec4 unpackLeafRadiance(uvec2 words) {
    return vec4(unpackHalf2x16(words.x), unpackHalf2x16(words.y));
}
