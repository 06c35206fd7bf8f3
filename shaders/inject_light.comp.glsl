#version 450
// Light injection (gpu/dense/inject_light.hpp): outgoing radiance of every voxel from its static
// attributes, the lights and their shadow maps; stored premultiplied by opacity. The shading
// itself is include/voxel_lighting.glsl, shared with the octree's injection.

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

#include "include/voxel_lighting.glsl"

layout(binding = 0, rgba8) uniform readonly image3D uAlbedo;   // rgb albedo, a opacity
layout(binding = 1, rgba16f) uniform readonly image3D uNormal;  // xyz normal, w occupied
#ifdef SVOGI_HAS_EMISSION
layout(binding = 2, rgba16f) uniform readonly image3D uEmission;  // rgb emitted radiance
#endif
layout(binding = 3, rgba16f) uniform writeonly image3D uRadiance;  // level 0

// The voxels injected: [uLighting.regionLo, uLighting.regionHi); the others are kept.
void main() {
    const ivec3 voxel = uLighting.regionLo + ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(voxel, min(uLighting.regionHi, ivec3(uLighting.resolution))))) return;

    const vec4 albedo = imageLoad(uAlbedo, voxel);
    if (albedo.a <= 0.0) {  // Empty: no other texel is read.
        imageStore(uRadiance, voxel, vec4(0.0));
        return;
    }
#ifdef SVOGI_HAS_EMISSION
    const vec3 emission = imageLoad(uEmission, voxel).rgb;
#else
    const vec3 emission = vec3(0.0);
#endif
    const vec3 p = uLighting.gridOrigin.xyz + (vec3(voxel) + 0.5) * uLighting.voxelSize;
    imageStore(uRadiance, voxel,
               shadeVoxel(p, imageLoad(uNormal, voxel).xyz, albedo.rgb, albedo.a, emission));
}
