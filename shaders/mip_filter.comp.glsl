#version 450
// Radiance mip filter (gpu/dense/mip_filter.hpp): level l -> l + 1, each parent texel the mean of its
// 2x2x2 children in premultiplied RGBA (colour: opacity-weighted average; alpha: coverage).
// Summed in the order z, y, x as core/volume_filter.cpp does.

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(binding = 0, rgba16f) uniform readonly image3D uSource;       // level l
layout(binding = 1, rgba16f) uniform writeonly image3D uDestination;  // level l + 1

void main() {
    const ivec3 parent = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(parent, imageSize(uDestination)))) return;
    const ivec3 base = 2 * parent;
    vec4 sum = vec4(0.0);
    for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) sum += imageLoad(uSource, base + ivec3(dx, dy, dz));
    imageStore(uDestination, parent, sum * 0.125);
}
