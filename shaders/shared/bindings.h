// Every binding point between svogi's C++ and its shaders (issue 27), in one place: the C++
// side binds with these names (gpu/), the GLSL side declares with them (shaders/). Only
// #defines: valid in both languages. C++ includes "shaders/shared/bindings.h"; GLSL gets it
// through scene_types.h, light_types.h or octree_types.h, or `#include "shared/bindings.h"` from
// a stage file (`"../shared/bindings.h"` from shaders/include/).
//
// A number may serve two stages that never run in one program (the node pool and the compute
// voxelizer's positions are both 5); within one program every name here is distinct. Image
// units (layout(binding = N, rgba16f) image3D) and the present pass's two samplers are local to
// one stage, bound and declared in one pair of files, and stay numbers there.
#ifndef SVOGI_BINDINGS_H
#define SVOGI_BINDINGS_H

// ---- Storage buffers (layout(std430, binding = ...)) ----------------------------------------
// The scene (gpu/scene/gpu_scene.hpp): materials, and the lights of every shading stage.
#define SVOGI_MATERIAL_BINDING 0
#define SVOGI_LIGHT_BINDING 1
// The triangles for the compute voxelizer (GpuScene::bindTrianglesForCompute).
#define SVOGI_SCENE_POSITION_BINDING 5
#define SVOGI_SCENE_NORMAL_BINDING 6
#define SVOGI_SCENE_UV_BINDING 7
#define SVOGI_SCENE_MATERIAL_ID_BINDING 8
#define SVOGI_SCENE_INDEX_BINDING 9
#define SVOGI_SCENE_VERTEX_EXTRAS_BINDING 11

// The dense voxelizer's sums and their overflow status (gpu/voxelize/voxelize.hpp).
#define SVOGI_VOXEL_ACCUMULATOR_BINDING 1
#define SVOGI_VOXEL_STATUS_BINDING 2
// The compute voxelizer's large triangles (gpu/voxelize/voxelize_compute.hpp).
#define SVOGI_LARGE_TRIANGLE_BINDING 10
// The solid voxelizer's parity target and merged result (gpu/voxelize/solid_voxelize.hpp).
#define SVOGI_SOLID_TARGET_BINDING 1
#define SVOGI_SOLID_RESULT_BINDING 2

// The storage reach probe's buffer (gpu/platform/storage_reach.hpp).
#define SVOGI_STORAGE_REACH_BINDING 0

// The cone trace's sample counts (gpu/frame/cone_trace.hpp, shaders/include/cone_tracing.glsl).
#define SVOGI_CONE_SAMPLE_COUNT_BINDING 2

// The octree (gpu/octree/): the fragment list and its counter, the node pool and its info.
#define SVOGI_FRAGMENT_LIST_BINDING 3
#define SVOGI_FRAGMENT_COUNTER_BINDING 4
#define SVOGI_NODE_POOL_BINDING 5
#define SVOGI_OCTREE_INFO_BINDING 6
// The dynamic insert's relayout target (octree_build).
#define SVOGI_RELAYOUT_TARGET_BINDING 7
// The leaves' sums and attributes (octree_leaves); the filter reads the normals there too.
#define SVOGI_LEAF_SUM_BINDING 7
#define SVOGI_LEAF_ALBEDO_BINDING 8
#define SVOGI_LEAF_NORMAL_BINDING 9
#define SVOGI_LEAF_EMISSION_BINDING 10
#define SVOGI_LEAF_STATUS_BINDING 11
// Each tile's parent cell (a node's cell is 2 x it + its octant), each node's brick pointer, and
// the brick counter (octree_cells).
#define SVOGI_TILE_CELL_BINDING 11
#define SVOGI_NODE_BRICK_BINDING 12
#define SVOGI_BRICK_COUNTER_BINDING 16
// The leaves' injected radiance (octree_inject).
#define SVOGI_LEAF_RADIANCE_BINDING 13
// The filter's values: the leaves' in, the nodes' and the directional ones out (octree_filter).
#define SVOGI_LEAF_VALUE_BINDING 13
#define SVOGI_NODE_VALUE_BINDING 14
#define SVOGI_DIRECTIONAL_VALUE_BINDING 15
// The bounce's direct light in and bounced light out, per leaf (octree_bounce).
#define SVOGI_LEAF_DIRECT_BINDING 13
#define SVOGI_LEAF_BOUNCED_BINDING 14

// ---- Uniform buffers (layout(std140, binding = ...)) ---------------------------------------
// A stage's parameters as one struct shared with C++ (cone_trace_params.h), checked against the
// program's layout when it links (ShaderProgram::checkUniformBlock).
#define SVOGI_CONE_TRACE_PARAMS_BINDING 0
#define SVOGI_INDIRECT_FILTER_PARAMS_BINDING 1
#define SVOGI_VOXEL_LIGHTING_PARAMS_BINDING 2
#define SVOGI_OCTREE_FILTER_PARAMS_BINDING 3
#define SVOGI_OCTREE_LEVEL_PARAMS_BINDING 4
#define SVOGI_OCTREE_LEAVES_PARAMS_BINDING 5
#define SVOGI_OCTREE_BUILD_PARAMS_BINDING 6
#define SVOGI_OCTREE_RELAYOUT_PARAMS_BINDING 7
#define SVOGI_MIP_FILTER_PARAMS_BINDING 8
#define SVOGI_VOLUME_SAMPLING_PARAMS_BINDING 9
#define SVOGI_VOXEL_BOUNCE_PARAMS_BINDING 10
#define SVOGI_VOXELIZE_PARAMS_BINDING 11
#define SVOGI_VOXELIZE_RESOLVE_PARAMS_BINDING 12
#define SVOGI_SOLID_VOXELIZE_PARAMS_BINDING 13
#define SVOGI_CAMERA_PARAMS_BINDING 14
#define SVOGI_SHADOW_MAP_PARAMS_BINDING 15
#define SVOGI_PRESENT_PARAMS_BINDING 16

// ---- Texture units (sampler bindings) -----------------------------------------------------
// The scene's textures (scene_types.h): base colours sRGB-decoded, data textures as stored.
#define SVOGI_BASE_COLOR_UNIT 0
#define SVOGI_LINEAR_TEXTURE_UNIT 30
// The shadow maps (light_types.h): compare samplers for the lookups, and the raw depths of
// the same textures for the soft shadows; the cube maps take SVOGI_MAX_CUBE_SHADOW_MAPS units
// from each start.
#define SVOGI_PLANAR_SHADOW_UNIT 1
#define SVOGI_CUBE_SHADOW_UNIT 2
#define SVOGI_PLANAR_DEPTH_UNIT 21
#define SVOGI_CUBE_DEPTH_UNIT 22
// The volume the cones sample (the sampling interface of cone_tracing.glsl): the dense
// radiance or the octree's brick pool, and the directional levels from
// SVOGI_VOLUME_DIRECTIONAL_UNIT (the dense volume's six, +x -x +y -y +z -z; the octree's one
// directional brick pool).
#define SVOGI_VOLUME_RADIANCE_UNIT 10
#define SVOGI_VOLUME_DIRECTIONAL_UNIT 15
// The octree's compact brick format keeps the opacity in pools of their own (brick_pool.hpp):
// the isotropic pool's and the directional pool's. The numbers of two of the dense volume's
// directional textures (15 to 20), which the octree's programs do not declare.
#define SVOGI_OCTREE_BRICK_OPACITY_UNIT 16
#define SVOGI_OCTREE_DIRECTIONAL_OPACITY_UNIT 17
// The G-buffer (gpu/scene/gbuffer.hpp), read by the cone trace and the indirect filter.
#define SVOGI_GBUFFER_POSITION_UNIT 11
#define SVOGI_GBUFFER_NORMAL_UNIT 12
#define SVOGI_GBUFFER_BASE_COLOR_UNIT 13
#define SVOGI_GBUFFER_EMISSION_UNIT 14
// The indirect filter's inputs: the cone trace's diffuse gather, the temporal history and the
// previous frame's positions (gpu/frame/indirect_filter.hpp).
#define SVOGI_GATHER_UNIT 15
#define SVOGI_HISTORY_UNIT 16
#define SVOGI_PREVIOUS_POSITION_UNIT 17

#endif
