// Materials as GpuScene binds them (gpu/frame/gpu_scene.hpp).
#include "../shared/scene_types.h"

layout(std430, binding = SVOGI_MATERIAL_BINDING) readonly buffer Materials {
    GpuMaterial materials[];
};
layout(binding = SVOGI_BASE_COLOR_UNIT) uniform sampler2DArray uBaseColorTextures;

// Linear base colour and alpha: the factor times the texture (decoded from sRGB by the
// texture format).
vec4 materialBaseColor(GpuMaterial m, vec2 uv) {
    vec4 c = m.baseColor;
    if (m.baseColorLayer >= 0) c *= texture(uBaseColorTextures, vec3(uv, float(m.baseColorLayer)));
    return c;
}
