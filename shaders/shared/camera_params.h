// The camera's parameters, one std140 uniform block shared by C++ and GLSL, as
// cone_trace_params.h is: shaders/include/camera.glsl declares it as `uCamera` for the stages
// that see the scene through the camera (the G-buffer, the cone trace); each sets it from the
// frame's CameraMatrices (CameraBlock, gpu/scene/camera_block.hpp).
#ifndef SVOGI_CAMERA_PARAMS_H
#define SVOGI_CAMERA_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct CameraParams {
    SVOGI_MAT4 viewProjection;         // world -> clip
    SVOGI_MAT4 inverseViewProjection;  // clip -> world
    SVOGI_VEC4 position;               // xyz: the eye in world space; w: unused
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_CAMERA_PARAMS_BINDING) uniform CameraBlock {
    CameraParams uCamera;
};
#endif

#endif
