#version 450 core
// G-buffer: world-space attributes of the visible surface per pixel.
#include "camera.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in uint inMaterial;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;
layout(location = 6) in vec4 inTangent;

out vec3 vPosition;
out vec3 vNormal;
out vec2 vUv;
out vec2 vUv1;
out vec4 vColor;
out vec4 vTangent;
flat out uint vMaterial;

void main() {
    vPosition = inPosition;
    vNormal = inNormal;
    vUv = inUv;
    vUv1 = inUv1;
    vColor = inColor;
    vTangent = inTangent;
    vMaterial = inMaterial;
    gl_Position = uCamera.viewProjection * vec4(inPosition, 1.0);
}
