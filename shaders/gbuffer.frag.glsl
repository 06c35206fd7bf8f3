#version 450 core
// G-buffer targets (gpu/frame/gbuffer.hpp): 0 position (w = 1 where covered), 1 normal (w =
// roughness), 2 base colour (a = metallic), 3 emission (a = material index + 1).
#include "material.glsl"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
flat in uint vMaterial;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outBaseColor;
layout(location = 3) out vec4 outEmission;

void main() {
    GpuMaterial m = materials[vMaterial];
    vec4 baseColor = materialBaseColor(m, vUv);
    if (m.alphaMode == SVOGI_ALPHA_MASK && baseColor.a < m.alphaCutoff) discard;
    vec3 n = normalize(vNormal);
    // Seen from behind, a surface shades with the side that faces the camera.
    if (!gl_FrontFacing) n = -n;
    outPosition = vec4(vPosition, 1.0);
    outNormal = vec4(n, m.roughness);
    outBaseColor = vec4(baseColor.rgb, m.metallic);
    outEmission = vec4(m.emission.rgb, float(vMaterial) + 1.0);
}
