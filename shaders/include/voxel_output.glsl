// The voxel output a voxelizer program writes, chosen by the host with SVOGI_VOXEL_OUTPUT:
// SVOGI_VOXEL_OUTPUT_DENSE (fixed-point sums, voxel_output_dense.glsl; the default) or
// SVOGI_VOXEL_OUTPUT_FRAGMENTS (the octree's fragment list, voxel_output_fragments.glsl). Both
// define emitVoxelFragment(voxel, albedoOpacity, normal, emission); the including shader
// includes shared/voxelize_params.h (`uVoxelize`: the grid, the slab, the capacity) first.

#define SVOGI_VOXEL_OUTPUT_DENSE 1
#define SVOGI_VOXEL_OUTPUT_FRAGMENTS 2
#ifndef SVOGI_VOXEL_OUTPUT
#define SVOGI_VOXEL_OUTPUT SVOGI_VOXEL_OUTPUT_DENSE
#endif

#if SVOGI_VOXEL_OUTPUT == SVOGI_VOXEL_OUTPUT_DENSE
#include "voxel_output_dense.glsl"
#elif SVOGI_VOXEL_OUTPUT == SVOGI_VOXEL_OUTPUT_FRAGMENTS
#include "voxel_output_fragments.glsl"
#else
#error "SVOGI_VOXEL_OUTPUT names no voxel output"
#endif
