#version 450 core
// Stage voxelize, vertex shader: world position to continuous grid coordinates
// g = (p - origin) * (1 / h) (core/grid/voxel_grid_map.hpp); everything else passes through. The
// geometry shader does the projection, so gl_Position is left unused.
//
// `precise`: one rounded subtraction and one rounded multiplication, no fused multiply-add, so
// that the CPU reference can reproduce g bit for bit (core/reference/cpu_voxelizer.hpp,
// floatGridCoordinates) and both put a surface lying on a voxel face on the same side.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_material;
layout(location = 4) in vec2 a_uv1;
layout(location = 5) in vec4 a_color;
layout(location = 6) in vec4 a_tangent;

// The grid and the output: `uVoxelize`, a VoxelizeParams.
#include "shared/voxelize_params.h"

out VoxelizeVertex {
    vec3 gridPosition;
    vec3 normal;
    vec2 uv;
    vec2 uv1;
    vec4 color;
    vec4 tangent;
    flat uint material;
}
v_out;

void main() {
    precise vec3 difference = a_position - uVoxelize.gridOrigin;
    precise vec3 gridPosition = difference * uVoxelize.inverseVoxelSize;
    v_out.gridPosition = gridPosition;
    v_out.normal = a_normal;
    v_out.uv = a_uv;
    v_out.uv1 = a_uv1;
    v_out.color = a_color;
    v_out.tangent = a_tangent;
    v_out.material = a_material;
    gl_Position = vec4(v_out.gridPosition, 1.0);
}
