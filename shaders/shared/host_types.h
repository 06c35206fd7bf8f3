// The scalar and vector types of the structs shared by C++ and GLSL (scene_types.h,
// light_types.h, cone_trace_params.h): glm and <cstdint> types in C++, the GLSL types in
// shaders. No bool: GLSL's is 4 bytes in a buffer, C++'s 1. A 3-vector is 12 bytes in both,
// std140 aligns it to 16: a scalar after it fills its fourth word (mip_filter_params.h).
#ifndef SVOGI_HOST_TYPES_H
#define SVOGI_HOST_TYPES_H

#ifdef __cplusplus
#define SVOGI_VEC4 glm::vec4
#define SVOGI_UVEC4 glm::uvec4
#define SVOGI_IVEC3 glm::ivec3
#define SVOGI_VEC3 glm::vec3
#define SVOGI_VEC2 glm::vec2
#define SVOGI_MAT4 glm::mat4
#define SVOGI_UINT uint32_t
#define SVOGI_INT int32_t
#define SVOGI_FLOAT float
#else
#define SVOGI_VEC4 vec4
#define SVOGI_UVEC4 uvec4
#define SVOGI_IVEC3 ivec3
#define SVOGI_VEC3 vec3
#define SVOGI_VEC2 vec2
#define SVOGI_MAT4 mat4
#define SVOGI_UINT uint
#define SVOGI_INT int
#define SVOGI_FLOAT float
#endif

#endif
