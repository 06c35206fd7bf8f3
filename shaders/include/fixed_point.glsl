// The fixed-point sums of the voxelizer's quantisation (core/reference/cpu_voxelizer.hpp: albedo and
// opacity in units of 1/255, normals as round((n + 1) * 511), emission in 64-bit (low, high)
// words of the scene's emission unit) turned back into values. Shared by the dense resolve
// (voxelize_resolve.comp.glsl) and the octree's leaf resolve (octree_leaves_resolve.comp.glsl)
// so that a leaf and the dense voxel of the same fragments come out of the same arithmetic.
// The host may define the scales (kVoxelAlbedoScale, kVoxelNormalScale); these are their values.
#ifndef SVOGI_VOXEL_ALBEDO_SCALE
#define SVOGI_VOXEL_ALBEDO_SCALE 255
#endif
#ifndef SVOGI_VOXEL_NORMAL_SCALE
#define SVOGI_VOXEL_NORMAL_SCALE 511
#endif

// Mean albedo and opacity of `count` (> 0) fragments from their sums in 1/255 units.
vec4 fixedPointMeanAlbedo(uvec4 sums, uint count) {
    return vec4(sums) / (float(SVOGI_VOXEL_ALBEDO_SCALE) * float(count));
}

// Mean unit normal (w = 1) of `count` (> 0) fragments from their round((n + 1) 511) sums.
// Opposite normals can cancel: such a voxel has no mean direction and gets xyz = 0.
vec4 fixedPointMeanNormal(uvec3 sums, uint count) {
    const vec3 mean = vec3(sums) / (float(SVOGI_VOXEL_NORMAL_SCALE) * float(count)) - 1.0;
    const float length2 = dot(mean, mean);
    return vec4(length2 > 1e-12 ? mean * inversesqrt(length2) : vec3(0.0), 1.0);
}

// Mean emission of one channel from its 64-bit sum (low, high) in units of `unit`, clamped to
// the largest half (65504) so that an RGBA16F store never gives infinity (a material above it
// is refused before the frame, render_pipeline.cpp, so only round-off can reach it).
float fixedPointMeanEmission(uint low, uint high, float unit, uint count) {
    return min((float(high) * 4294967296.0 + float(low)) * (unit / float(count)), 65504.0);
}
