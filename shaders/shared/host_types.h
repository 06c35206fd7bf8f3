// The scalar and vector types of the structs shared by C++ and GLSL (scene_types.h,
// light_types.h, cone_trace_params.h): glm and <cstdint> types in C++, the GLSL types in
// shaders. No bool: GLSL's is 4 bytes in a buffer, C++'s 1.
#ifndef SVOGI_HOST_TYPES_H
#define SVOGI_HOST_TYPES_H

#ifdef __cplusplus
#define SVOGI_VEC4 glm::vec4
#define SVOGI_MAT4 glm::mat4
#define SVOGI_UINT uint32_t
#define SVOGI_INT int32_t
#define SVOGI_FLOAT float
#else
#define SVOGI_VEC4 vec4
#define SVOGI_MAT4 mat4
#define SVOGI_UINT uint
#define SVOGI_INT int
#define SVOGI_FLOAT float
#endif

#endif
