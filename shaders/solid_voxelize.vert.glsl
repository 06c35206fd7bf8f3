#version 450 core
// Stage solid_voxelize, vertex shader: world position to continuous grid coordinates
// g = (p - origin) * (1 / h), computed as in voxelize.vert.glsl (`precise`: one rounded
// subtraction and one rounded multiplication, no fused multiply-add), so that both stages see a
// vertex at the same grid point. The geometry shader does the projection.

layout(location = 0) in vec3 a_position;

// The grid: `uSolid`, a SolidVoxelizeParams.
#include "shared/solid_voxelize_params.h"

out SolidVoxelizeVertex {
    vec3 gridPosition;
}
v_out;

void main() {
    precise vec3 difference = a_position - uSolid.gridOrigin;
    precise vec3 gridPosition = difference * uSolid.inverseVoxelSize;
    v_out.gridPosition = gridPosition;
    gl_Position = vec4(gridPosition, 1.0);
}
