#version 450
// Stage octree_inject (gpu/octree/octree_inject.hpp): outgoing radiance of every octree leaf from its
// static attributes (OctreeLeavesStage), the lights and their shadow maps, with the dense
// injection's shading (include/voxel_lighting.glsl) at the centre of the leaf's cell; stored
// premultiplied by opacity, one vec4 per leaf slot. Empty leaves get 0.
// Bindings: shared/bindings.h. Defines from the host: SVOGI_HAS_EMISSION when the leaves have
// emission.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#include "include/dispatch_1d.glsl"
#include "include/voxel_lighting.glsl"
#include "include/packed_attributes.glsl"

layout(std430, binding = SVOGI_LEAF_ALBEDO_BINDING) readonly buffer LeafAlbedo {
    uint leafAlbedo[];  // packUnorm4x8: rgb albedo, a opacity
};
layout(std430, binding = SVOGI_LEAF_NORMAL_BINDING) readonly buffer LeafNormal {
    uint leafNormal[];  // packLeafNormal
};
#ifdef SVOGI_HAS_EMISSION
layout(std430, binding = SVOGI_LEAF_EMISSION_BINDING) readonly buffer LeafEmission {
    uvec2 leafEmission[];  // packLeafEmission
};
#endif
#define SVOGI_TILE_CELL_ACCESS readonly
#include "include/octree_tile_cells.glsl"
layout(std430, binding = SVOGI_LEAF_RADIANCE_BINDING) writeonly buffer LeafRadiance {
    uvec2 leafRadiance[];  // packLeafRadiance
};

// The leaves written: cells in [uLighting.regionLo, uLighting.regionHi); the others are kept.

void main() {
    const uint leaf = linearInvocationIndex();
    if (leaf >= uLighting.leafCount) return;
    // unpackUnorm4x8 gives x / 255, what the dense RGBA8 imageLoad returns.
    const vec4 albedo = unpackUnorm4x8(leafAlbedo[leaf]);
    uvec3 voxel;
    const bool hasCell = octreeNodeCell(uLighting.firstLeafNode + leaf, voxel);
    // A leaf whose cell lies outside the region keeps its radiance; a slot without a cell is
    // written 0 below, as in a full run.
    const bool outside = any(lessThan(voxel, uvec3(uLighting.regionLo))) ||
                         any(greaterThanEqual(voxel, uvec3(uLighting.regionHi)));
    if (hasCell && outside) return;
    if (albedo.a <= 0.0 || !hasCell) {
        leafRadiance[leaf] = uvec2(0u);
        return;
    }
#ifdef SVOGI_HAS_EMISSION
    const vec3 emission = unpackLeafEmission(leafEmission[leaf]);
#else
    const vec3 emission = vec3(0.0);
#endif
    const vec3 p = uLighting.gridOrigin.xyz + (vec3(voxel) + 0.5) * uLighting.voxelSize;
    leafRadiance[leaf] = packLeafRadiance(
        shadeVoxel(p, unpackLeafNormal(leafNormal[leaf]).xyz, albedo.rgb, albedo.a, emission));
}
