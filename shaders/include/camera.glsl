// The camera every screen-space stage shares: `uCamera`, a CameraParams.
#include "../shared/camera_params.h"

// World-space direction of the primary ray through pixel centre `pixel` of a `size` image
// (pixel (0, 0) is the bottom-left, as in gl_FragCoord).
vec3 cameraRayDirection(vec2 pixel, vec2 size) {
    vec2 ndc = (pixel / size) * 2.0 - 1.0;
    // A point at NDC depth 0, not 1: with an infinite far plane, depth 1 is at infinity.
    vec4 point = uCamera.inverseViewProjection * vec4(ndc, 0.0, 1.0);
    return normalize(point.xyz / point.w - uCamera.position.xyz);
}
