// Voxel output of the octree path: emitVoxelFragment() appends one record to the voxel fragment
// list (layout: shaders/shared/octree_types.h) at an index taken from an atomic counter. Every
// fragment increments the counter, also those beyond the capacity, which are not written: the
// host reads the count once after the draw and, when it exceeds the capacity, grows the list
// to the count and draws again (gpu/octree/voxel_fragment_list.hpp), so an overflow is never silent.
// The quantisation is voxel_output_dense.glsl's, so a voxel's fragment sums equal its dense
// sums. The grid is uVoxelize's (shared/voxelize_params.h); the host defines:
//   SVOGI_VOXEL_EMISSION      1: records carry emission (words 3..5), 0: 3-word records
//   SVOGI_VOXEL_ALBEDO_SCALE  255: albedo and opacity in units of 1/255
//   SVOGI_VOXEL_NORMAL_SCALE  511: normals as round((n + 1) * 511)
// Only active under SVOGI_VOXEL_OUTPUT_FRAGMENTS: the include is expanded even inside an
// inactive #if of the including file.
#include "../shared/bindings.h"

#if SVOGI_VOXEL_OUTPUT == SVOGI_VOXEL_OUTPUT_FRAGMENTS

#include "../shared/octree_types.h"

#if SVOGI_VOXEL_EMISSION
#define SVOGI_FRAGMENT_RECORD_WORDS (SVOGI_FRAGMENT_WORDS + SVOGI_FRAGMENT_EMISSION_WORDS)
#else
#define SVOGI_FRAGMENT_RECORD_WORDS SVOGI_FRAGMENT_WORDS
#endif

layout(std430, binding = SVOGI_FRAGMENT_LIST_BINDING) writeonly buffer VoxelFragmentList {
    uint fragmentWords[];
};
layout(std430, binding = SVOGI_FRAGMENT_COUNTER_BINDING) buffer VoxelFragmentCounter {
    uint fragmentCount;
    // Times the count passed 2^32 - 1 (then it wrapped): nonzero makes the host throw.
    uint fragmentCountWraps;
};

// uVoxelize.fragmentCapacity: records the list holds (the host keeps capacity * record words
// below 2^32); uVoxelize.emissionScale: 1 / emission unit, a power of two, so the scaling is
// exact.
#include "../shared/voxelize_params.h"

void emitVoxelFragment(ivec3 voxel, vec4 albedoOpacity, vec3 normal, vec3 emission) {
    const uint index = atomicAdd(fragmentCount, 1u);
    if (index == 0xFFFFFFFFu) {
        atomicAdd(fragmentCountWraps, 1u);
    }
    if (index >= uVoxelize.fragmentCapacity) {
        return;  // counted, not written: the host regrows and draws again
    }
    const uvec4 albedo =
        uvec4(roundEven(clamp(albedoOpacity, 0.0, 1.0) * float(SVOGI_VOXEL_ALBEDO_SCALE)));
    const uvec3 direction =
        uvec3(roundEven(clamp(normal + 1.0, 0.0, 2.0) * float(SVOGI_VOXEL_NORMAL_SCALE)));
    // The low 10 bits per axis, and the 11th in the spare bits (shared/octree_types.h).
    const uvec3 position = uvec3(voxel) & SVOGI_FRAGMENT_COORD_MASK;
    const uvec3 high = uvec3(voxel) >> SVOGI_FRAGMENT_COORD_BITS;
    const uint base = index * SVOGI_FRAGMENT_RECORD_WORDS;
    fragmentWords[base] = position.x | (position.y << SVOGI_FRAGMENT_COORD_BITS) |
                          (position.z << (2u * SVOGI_FRAGMENT_COORD_BITS)) |
                          (high.x << SVOGI_FRAGMENT_HIGH_BIT) |
                          (high.y << (SVOGI_FRAGMENT_HIGH_BIT + 1u));
    fragmentWords[base + 1u] = albedo.r | (albedo.g << 8) | (albedo.b << 16) | (albedo.a << 24);
    fragmentWords[base + 2u] = direction.x | (direction.y << 10) | (direction.z << 20) |
                               (high.z << SVOGI_FRAGMENT_HIGH_BIT);
#if SVOGI_VOXEL_EMISSION
    // At most 2^31 units by the choice of unit; bit 31 stays free (2^31 itself is clamped).
    const uvec3 fixedPoint =
        min(uvec3(roundEven(max(emission, vec3(0.0)) * uVoxelize.emissionScale)), uvec3(0x7FFFFFFFu));
    for (int c = 0; c < 3; ++c) {
        fragmentWords[base + SVOGI_FRAGMENT_WORDS + uint(c)] = fixedPoint[c];
    }
#endif
}

#endif
