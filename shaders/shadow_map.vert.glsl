#version 450
// Shadow map pass (gpu/scene/shadow_map.hpp): the scene in one draw, seen from a light.

layout(location = 0) in vec3 aPosition;  // world space
layout(location = 2) in vec2 aUv;
layout(location = 3) in uint aMaterial;
layout(location = 4) in vec2 aUv1;
layout(location = 5) in vec4 aColor;

// world -> clip of this map or cube face: uShadowMap.viewProjection.
#include "shared/shadow_map_params.h"

out vec3 vWorld;
out vec2 vUv;
out vec2 vUv1;
out float vColorAlpha;
flat out uint vMaterial;

void main() {
    vWorld = aPosition;
    vUv = aUv;
    vUv1 = aUv1;
    vColorAlpha = aColor.a;
    vMaterial = aMaterial;
    gl_Position = uShadowMap.viewProjection * vec4(aPosition, 1.0);
}
