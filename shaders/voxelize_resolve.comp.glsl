#version 450 core
// Stage voxelize_resolve: the fixed-point sums of each voxel (shaders/include/
// voxel_output_dense.glsl) divided by its fragment count into the dense volume's textures;
// empty voxels get 0 everywhere. Defines from the host (the bindings are
// shared/bindings.h's): SVOGI_VOXEL_WORDS, SVOGI_VOXEL_EMISSION,
// SVOGI_VOXEL_MAX_FRAGMENTS, SVOGI_VOXEL_ALBEDO_SCALE, SVOGI_VOXEL_NORMAL_SCALE.
// Emission above the largest half (65504) is stored as 65504, not as infinity.
#include "shared/bindings.h"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(std430, binding = SVOGI_VOXEL_ACCUMULATOR_BINDING) readonly buffer VoxelAccumulator {
    uint voxelSums[];
};
layout(std430, binding = SVOGI_VOXEL_STATUS_BINDING) buffer VoxelStatus {
    uint overflowedVoxels;
};

layout(binding = 0, rgba8) uniform writeonly image3D u_albedo;
layout(binding = 1, rgba16f) uniform writeonly image3D u_normal;
#if SVOGI_VOXEL_EMISSION
layout(binding = 2, rgba16f) uniform writeonly image3D u_emission;
#endif

// The slab, the voxels resolved and the emission unit: `uResolve`, a VoxelizeResolveParams.
#include "shared/voxelize_resolve_params.h"

// The mean of the sums, shared with the octree leaves (the scales are kVoxelAlbedoScale and
// kVoxelNormalScale, checked by the host).
#include "include/fixed_point.glsl"

void main() {
    const ivec3 local = ivec3(gl_GlobalInvocationID) + uResolve.resolveOrigin;
    if (any(greaterThanEqual(local, ivec3(uResolve.resolution, uResolve.resolution, uResolve.slabDepth))) ||
        any(greaterThanEqual(local, uResolve.resolveEnd))) {
        return;
    }
    const ivec3 voxel = local + ivec3(0, 0, uResolve.slabZ0);
    const uint n = uint(uResolve.resolution);
    const uint base =
        (uint(local.x) + n * (uint(local.y) + n * uint(local.z))) * uint(SVOGI_VOXEL_WORDS);
    const uint count = voxelSums[base];
    vec4 albedo = vec4(0.0);
    vec4 normal = vec4(0.0);
    vec3 emission = vec3(0.0);
    if (count > 0u) {
        if (count > uint(SVOGI_VOXEL_MAX_FRAGMENTS)) {
            atomicAdd(overflowedVoxels, 1u);
        }
        albedo = fixedPointMeanAlbedo(uvec4(voxelSums[base + 1u], voxelSums[base + 2u],
                                            voxelSums[base + 3u], voxelSums[base + 4u]),
                                      count);
        normal = fixedPointMeanNormal(
            uvec3(voxelSums[base + 5u], voxelSums[base + 6u], voxelSums[base + 7u]), count);
#if SVOGI_VOXEL_EMISSION
        for (int k = 0; k < 3; ++k) {
            emission[k] = fixedPointMeanEmission(voxelSums[base + 8u + 2u * uint(k)],
                                                 voxelSums[base + 9u + 2u * uint(k)],
                                                 uResolve.emissionUnit, count);
        }
#endif
    }
    imageStore(u_albedo, voxel, albedo);
    imageStore(u_normal, voxel, normal);
#if SVOGI_VOXEL_EMISSION
    imageStore(u_emission, voxel, vec4(emission, 0.0));
#endif
}
