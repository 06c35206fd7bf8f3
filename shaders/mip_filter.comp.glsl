#version 450
// Radiance mip filter (gpu/dense/mip_filter.hpp): level l -> l + 1, each parent texel the
// isotropic rule of its 2x2x2 children in premultiplied RGBA (include/isotropic_filter.glsl,
// core/reference/volume_filter.hpp isotropicParent).

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

#include "include/isotropic_filter.glsl"

layout(binding = 0, rgba16f) uniform readonly image3D uSource;       // level l
layout(binding = 1, rgba16f) uniform writeonly image3D uDestination;  // level l + 1
// The texels written: [uMip.regionLo, uMip.regionHi), a MipFilterParams.
#include "shared/mip_filter_params.h"

void main() {
    const ivec3 parent = uMip.regionLo + ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(parent, min(uMip.regionHi, imageSize(uDestination))))) return;
    const ivec3 base = 2 * parent;
    vec4 children[8];
    for (int c = 0; c < 8; ++c)
        children[c] = imageLoad(uSource, base + ivec3(c & 1, (c >> 1) & 1, c >> 2));
    imageStore(uDestination, parent, isotropicParent(children));
}
