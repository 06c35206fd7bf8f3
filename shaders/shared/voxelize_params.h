// The voxelizers' parameters (stages "voxelize" and "voxelize_fragments", gpu/voxelize/
// voxelize.hpp and voxelize_compute.hpp): one std140 uniform block shared by C++ and GLSL, as
// cone_trace_params.h is, read as `uVoxelize` by the rasterizer's three stages
// (voxelize.{vert,geom,frag}.glsl), the compute voxelizer (voxelize_compute.comp.glsl) and both
// outputs (include/voxel_output_dense.glsl, voxel_output_fragments.glsl). VoxelizeDraw sets it
// before each draw: the grid from the volume's, the output's members (the slab, the fragment
// capacity) from the caller's `output` argument, the compute passes' from VoxelizeCompute.
#ifndef SVOGI_VOXELIZE_PARAMS_H
#define SVOGI_VOXELIZE_PARAMS_H

#include "bindings.h"
#include "host_types.h"

struct VoxelizeParams {
    // The grid: a vertex's grid position is (position - gridOrigin) * inverseVoxelSize.
    SVOGI_VEC3 gridOrigin;
    SVOGI_FLOAT inverseVoxelSize;
    SVOGI_INT resolution;            // N
    SVOGI_INT hardwareConservative;  // conservative mode: 1 when the rasterizer dilates
    // The output: 1 / emission unit (a power of two, so the scaling is exact); the dense sums'
    // slab, z in [slabZ0, slabZ0 + slabDepth); the fragment list's records.
    SVOGI_FLOAT emissionScale;
    SVOGI_UINT fragmentCapacity;
    SVOGI_INT slabZ0;
    SVOGI_INT slabDepth;
    // The compute voxelizer: triangles firstTriangle .. + triangleCount (GpuScene::triangles),
    // its pass (0: every triangle, the small ones voxelized at once; 1: one work group per
    // listed large triangle), the columns above which a triangle is large, and the list's
    // entries (at most the device's work-group count per dispatch).
    SVOGI_UINT triangleCount;
    SVOGI_UINT firstTriangle;
    SVOGI_INT pass;
    SVOGI_UINT largeColumns;
    SVOGI_UINT largeCapacity;
    SVOGI_UINT pad0;  // std140 rounds the block up to 16 bytes
};

#ifndef __cplusplus
layout(std140, binding = SVOGI_VOXELIZE_PARAMS_BINDING) uniform VoxelizeBlock {
    VoxelizeParams uVoxelize;
};
#endif

#endif
