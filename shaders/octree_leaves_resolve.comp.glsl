#version 450
// Stage octree_leaves, resolve pass (gpu/octree/octree_leaves.hpp): one invocation per leaf node turns
// its fixed-point sums into the leaf attribute buffers with the dense resolve's arithmetic
// (include/fixed_point.glsl), so a leaf equals the dense voxel of its cell, and packs the normal
// and emission (include/packed_attributes.glsl). Empty leaves get 0.
// Defines from the host (the bindings are shared/bindings.h's): SVOGI_VOXEL_WORDS, SVOGI_VOXEL_EMISSION, SVOGI_VOXEL_MAX_FRAGMENTS, SVOGI_VOXEL_ALBEDO_SCALE,
// SVOGI_VOXEL_NORMAL_SCALE. A leaf with more fragments than its 32-bit sums hold is counted in
// the status buffer (the host throws), as the dense resolve does.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#include "include/dispatch_1d.glsl"
#include "include/fixed_point.glsl"
#include "include/packed_attributes.glsl"

layout(std430, binding = SVOGI_LEAF_SUM_BINDING) readonly buffer LeafSums {
    uint leafSums[];
};
// RGBA8 as packUnorm4x8 (round(clamp(v) * 255)), what an RGBA8 image store writes.
layout(std430, binding = SVOGI_LEAF_ALBEDO_BINDING) writeonly buffer LeafAlbedo {
    uint leafAlbedo[];
};
layout(std430, binding = SVOGI_LEAF_NORMAL_BINDING) writeonly buffer LeafNormal {
    uint leafNormal[];  // packLeafNormal
};
#if SVOGI_VOXEL_EMISSION
layout(std430, binding = SVOGI_LEAF_EMISSION_BINDING) writeonly buffer LeafEmission {
    uvec2 leafEmission[];  // packLeafEmission
};
#endif

// The pass's parameters: `uLeaves`, an OctreeLeavesParams.
#include "shared/octree_leaves_params.h"

layout(std430, binding = SVOGI_LEAF_STATUS_BINDING) buffer LeafStatus {
    uint overflowedLeaves;
};


void main() {
    // One invocation per leaf slot of the chunk; the sums are the chunk's, the outputs all slots'.
    const uint inChunk = linearInvocationIndex();
    if (inChunk >= uLeaves.leafCount) return;
    const uint leaf = uLeaves.firstSlot + inChunk;
    const uint base = inChunk * uint(SVOGI_VOXEL_WORDS);
    const uint count = leafSums[base];
    vec4 albedo = vec4(0.0);
    vec4 normal = vec4(0.0);
    vec3 emission = vec3(0.0);
    if (count > 0u) {
        if (count > SVOGI_VOXEL_MAX_FRAGMENTS) {
            atomicAdd(overflowedLeaves, 1u);
        }
        albedo = fixedPointMeanAlbedo(uvec4(leafSums[base + 1u], leafSums[base + 2u],
                                            leafSums[base + 3u], leafSums[base + 4u]),
                                      count);
        normal = fixedPointMeanNormal(
            uvec3(leafSums[base + 5u], leafSums[base + 6u], leafSums[base + 7u]), count);
#if SVOGI_VOXEL_EMISSION
        for (int k = 0; k < 3; ++k) {
            emission[k] = fixedPointMeanEmission(leafSums[base + 8u + 2u * uint(k)],
                                                 leafSums[base + 9u + 2u * uint(k)],
                                                 uLeaves.emissionUnit, count);
        }
#endif
    }
    leafAlbedo[leaf] = packUnorm4x8(albedo);
    leafNormal[leaf] = packLeafNormal(normal);
#if SVOGI_VOXEL_EMISSION
    leafEmission[leaf] = packLeafEmission(emission);
#endif
}
