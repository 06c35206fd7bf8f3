// Voxel output of the dense voxelizer: emitVoxelFragment() adds a fragment's attributes to its
// voxel's fixed-point sums with integer atomics (order-independent: integer addition is
// associative). The layout and the quantisation are gpu/voxelize/voxelize.hpp's and
// core/reference/cpu_voxelizer.hpp's (kVoxel* constants); the grid and the slab are
// uVoxelize's (shared/voxelize_params.h); it finds the sums at SSBO SVOGI_VOXEL_ACCUMULATOR_BINDING
// (shared/bindings.h) and gets these defines from the host:
//   SVOGI_VOXEL_WORDS                uint words per voxel
//   SVOGI_VOXEL_EMISSION             1: emission sums present (words 8..13), 0: none
//   SVOGI_VOXEL_ALBEDO_SCALE         255: albedo and opacity in units of 1/255
//   SVOGI_VOXEL_NORMAL_SCALE         511: normals as round((n + 1) * 511)
// Words per voxel (VoxelizeStage::kWord*): 0 count, 1-4 albedo rgba, 5-7 normal xyz,
// 8-13 emission (low, high) for r, g, b.
// Sums live in a buffer, not in r32ui images, since some devices have only 8 image units.
// The buffer holds one slab of the grid, z in [uVoxelize.slabZ0, uVoxelize.slabZ0 + uVoxelize.slabDepth), so that a
// grid whose sums exceed one storage block is voxelized slab by slab (the whole scene is drawn
// once per slab); fragments of voxels outside the slab are dropped here.
#include "../shared/bindings.h"

layout(std430, binding = SVOGI_VOXEL_ACCUMULATOR_BINDING) buffer VoxelAccumulator {
    uint voxelSums[];
};
#include "../shared/voxelize_params.h"

#if SVOGI_VOXEL_EMISSION
// uVoxelize.emissionScale: 1 / emission unit, a power of two, so the scaling is exact.

// A 64-bit sum as (low, high) words: atomicAdd returns the low word's old value, and a wrap
// (old + v < old) carries one into the high word. Each addition wraps at most once, so the
// carries count exactly floor(sum / 2^32), in any order.
void addToWideSum(uint word, uint value) {
    if (value == 0u) {
        return;
    }
    const uint old = atomicAdd(voxelSums[word], value);
    if (old + value < old) {
        atomicAdd(voxelSums[word + 1u], 1u);
    }
}
#endif

void emitVoxelFragment(ivec3 voxel, vec4 albedoOpacity, vec3 normal, vec3 emission) {
    if (voxel.z < uVoxelize.slabZ0 || voxel.z >= uVoxelize.slabZ0 + uVoxelize.slabDepth) {
        return;
    }
    const uint n = uint(uVoxelize.resolution);
    const uint base = (uint(voxel.x) + n * (uint(voxel.y) + n * uint(voxel.z - uVoxelize.slabZ0))) *
                      uint(SVOGI_VOXEL_WORDS);
    const uvec4 albedo =
        uvec4(roundEven(clamp(albedoOpacity, 0.0, 1.0) * float(SVOGI_VOXEL_ALBEDO_SCALE)));
    const uvec3 direction =
        uvec3(roundEven(clamp(normal + 1.0, 0.0, 2.0) * float(SVOGI_VOXEL_NORMAL_SCALE)));
    atomicAdd(voxelSums[base], 1u);
    for (int c = 0; c < 4; ++c) {
        if (albedo[c] != 0u) {
            atomicAdd(voxelSums[base + 1u + uint(c)], albedo[c]);
        }
    }
    for (int c = 0; c < 3; ++c) {
        if (direction[c] != 0u) {
            atomicAdd(voxelSums[base + 5u + uint(c)], direction[c]);
        }
    }
#if SVOGI_VOXEL_EMISSION
    const uvec3 fixedPoint = uvec3(roundEven(max(emission, vec3(0.0)) * uVoxelize.emissionScale));
    for (int c = 0; c < 3; ++c) {
        addToWideSum(base + 8u + 2u * uint(c), fixedPoint[c]);
    }
#endif
}
