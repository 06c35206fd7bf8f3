#version 450 core
// G-buffer targets (gpu/scene/gbuffer.hpp): 0 position (w = 1 where covered), 1 normal (w =
// roughness), 2 base colour (a = metallic), 3 emission (a = material index + 1). The material
// rule is core/scene/material_point.hpp's: base colour = factor * COLOR_0 * texture, emission =
// factor * strength * texture, roughness and metallic = factors * G and B, the normal map in
// the interpolated tangent frame.
#include "material.glsl"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
in vec2 vUv1;
in vec4 vColor;
in vec4 vTangent;
flat in uint vMaterial;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outBaseColor;
layout(location = 3) out vec4 outEmission;

void main() {
    const GpuMaterial m = materials[vMaterial];
    const SurfaceUv uv = surfaceUv(vUv, vUv1);

    const vec4 baseColor =
        m.baseColor * vColor * materialTexture(u_colorTextures, m.baseColorTexture, uv);
    if (m.alphaMode == SVOGI_ALPHA_MASK && baseColor.a < m.alphaCutoff) discard;
    const vec3 emission =
        m.emission.rgb * materialTexture(u_colorTextures, m.emissiveTexture, uv).rgb;
    const vec4 metallicRoughness =
        materialTexture(u_dataTextures, m.metallicRoughnessTexture, uv);
    vec3 n = normalize(vNormal);
    if (m.normalTexture.layer >= 0) {
        const vec3 texel = materialTexture(u_dataTextures, m.normalTexture, uv).rgb;
        n = normalMapped(n, vTangent, texel, m.normalScale);
    }
    // Seen from behind, a surface shades with the side that faces the camera.
    if (!gl_FrontFacing) n = -n;
    outPosition = vec4(vPosition, 1.0);
    outNormal = vec4(n, m.roughness * metallicRoughness.g);
    outBaseColor = vec4(baseColor.rgb, m.metallic * metallicRoughness.b);
    outEmission = vec4(emission, float(vMaterial) + 1.0);
}
