#version 450 core
// Stage "voxel_bounce" (gpu/dense/dense_bounce.hpp, gpu/octree/octree_bounce.hpp): one more bounce of light in the voxels.
// Each occupied voxel (dense) or leaf (octree) gathers the filtered radiance around it with the
// camera's diffuse cones, from its surface along its mean normal (diffuse_gather.glsl), and
// stores its direct radiance plus what a diffuse surface of its albedo sends back:
//   out = direct + (albedo * gather * opacity, 0)      (premultiplied, as the injection's)
// The volume kind is chosen by a define (SVOGI_VOLUME_DENSE or SVOGI_VOLUME_OCTREE).
#include "shared/bindings.h"

#include "orthonormal_basis.glsl"
#include "dense_volume_sampling.glsl"
#include "octree_volume_sampling.glsl"
#include "cone_tracing.glsl"
#include "diffuse_gather.glsl"

// The gather's cones and the voxels: `uBounce`, a VoxelBounceParams.
#include "shared/voxel_bounce_params.h"

// What a voxel at `centre` with mean normal `normal` (not unit: opposite normals cancel) and
// albedo (a = opacity) sends back of the light around it. The voxel's surface lies up to half
// its layer in front of its centre, so the gather starts from there (cone_tracing.glsl keeps
// the cones off that surface's voxels).
vec4 bounce(vec3 centre, vec3 normal, vec4 albedo) {
    if (albedo.a <= 0.0 || dot(normal, normal) < 0.25) return vec4(0.0);
    const vec3 n = normalize(normal);
    const float layer = surfaceLayerVoxels(n);
    const vec3 surface = centre + 0.5 * layer * uVolume.voxelSize * n;
    const vec4 gathered =
        gatherDiffuse(surface, n, uBounce.coneOffset * layer, uBounce.coneCount, uBounce.aperture,
                      uBounce.tilt, uBounce.maxDistance, uBounce.aoDistance, 0.0);
    return vec4(albedo.rgb * gathered.rgb * albedo.a, 0.0);
}

#ifdef SVOGI_VOLUME_DENSE
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(binding = 0, rgba16f) uniform readonly image3D uDirect;    // the injected level 0
layout(binding = 1, rgba8) uniform readonly image3D uAlbedo;      // rgb albedo, a opacity
layout(binding = 2, rgba16f) uniform readonly image3D uNormal;    // xyz normal, w occupied
layout(binding = 3, rgba16f) uniform writeonly image3D uBounced;  // the new level 0

void main() {
    const ivec3 voxel = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(voxel, ivec3(uBounce.resolution)))) return;
    const vec4 direct = imageLoad(uDirect, voxel);
    const vec4 albedo = imageLoad(uAlbedo, voxel);
    const vec3 centre = uVolume.origin + (vec3(voxel) + 0.5) * uVolume.voxelSize;
    imageStore(uBounced, voxel, direct + bounce(centre, imageLoad(uNormal, voxel).xyz, albedo));
}
#endif

#ifdef SVOGI_VOLUME_OCTREE
layout(local_size_x = 64) in;
#include "dispatch_1d.glsl"
#include "packed_attributes.glsl"

layout(std430, binding = SVOGI_LEAF_ALBEDO_BINDING) readonly buffer LeafAlbedo {
    uint leafAlbedo[];  // packUnorm4x8: rgb albedo, a opacity
};
layout(std430, binding = SVOGI_LEAF_NORMAL_BINDING) readonly buffer LeafNormal {
    uint leafNormal[];  // packLeafNormal
};
#define SVOGI_TILE_CELL_ACCESS readonly
#include "include/octree_tile_cells.glsl"
layout(std430, binding = SVOGI_LEAF_DIRECT_BINDING) readonly buffer LeafDirect {
    uvec2 leafDirect[];  // the injected leaf radiance (packLeafRadiance)
};
layout(std430, binding = SVOGI_LEAF_BOUNCED_BINDING) writeonly buffer LeafBounced {
    uvec2 leafBounced[];  // the filter's new input (packLeafRadiance)
};

void main() {
    const uint leaf = linearInvocationIndex();
    if (leaf >= uBounce.leafCount) return;
    const uvec2 directWords = leafDirect[leaf];
    uvec3 voxel;
    const bool hasCell = octreeNodeCell(uBounce.firstLeafNode + leaf, voxel);
    const vec4 albedo = unpackUnorm4x8(leafAlbedo[leaf]);
    if (!hasCell || albedo.a <= 0.0) {
        leafBounced[leaf] = directWords;
        return;
    }
    const vec3 centre = uVolume.origin + (vec3(voxel) + 0.5) * uVolume.voxelSize;
    leafBounced[leaf] = packLeafRadiance(unpackLeafRadiance(directWords) +
                                         bounce(centre, unpackLeafNormal(leafNormal[leaf]).xyz, albedo));
}
#endif
