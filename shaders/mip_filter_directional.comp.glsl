#version 450
// Directional (anisotropic) radiance mip filter (gpu/dense/mip_filter.hpp): one level and one
// direction per dispatch. Each parent texel is what a ray travelling along uMip.direction sees
// crossing it: the 4 columns of its 2x2x2 children along the direction's axis, each composited
// front to back (premultiplied "over"), averaged. Summed in the order core/reference/volume_filter.cpp
// (downsampleDirectional) uses: the lower of the two other axes fastest.

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

#include "include/facing_radiance.glsl"

layout(binding = 0, rgba16f) uniform readonly image3D uSource;       // level below
layout(binding = 1, rgba16f) uniform writeonly image3D uDestination;  // level above
layout(binding = 2, rgba16f) uniform readonly image3D uNormals;       // finest unit normals
// The texels written, the direction and the facing weight: `uMip`, a MipFilterParams.
#include "shared/mip_filter_params.h"

// A child as the ray sees it.
vec4 seen(ivec3 p, vec3 direction) {
    vec4 v = imageLoad(uSource, p);
    if (uMip.facing != 0) v.rgb *= facingWeight(imageLoad(uNormals, p).xyz, direction);
    return v;
}

void main() {
    const ivec3 parent = uMip.regionLo + ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(parent, min(uMip.regionHi, imageSize(uDestination))))) return;
    const int axis = uMip.direction / 2;
    // A ray along +axis meets the child at offset 0 first; along -axis, the one at offset 1.
    const int front = (uMip.direction % 2) == 0 ? 0 : 1;
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    const ivec3 base = 2 * parent;
    const vec3 direction = directionVector(uMip.direction);
    vec4 sum = vec4(0.0);
    for (int dv = 0; dv < 2; ++dv)
        for (int du = 0; du < 2; ++du) {
            ivec3 p = base;
            p[u] += du;
            p[v] += dv;
            ivec3 q = p;
            p[axis] += front;
            q[axis] += 1 - front;
            const vec4 f = seen(p, direction);
            const vec4 b = seen(q, direction);
            sum += f + (1.0 - f.a) * b;
        }
    imageStore(uDestination, parent, sum * 0.25);
}
