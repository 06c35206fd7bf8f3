// The dense volume's implementation of the cone-tracing sampling interface
// (cone_tracing.glsl): a mip-mapped RGBA16F 3D texture of premultiplied radiance and opacity
// over the grid of a VoxelGridMap (gpu/voxelize/dense_volume.hpp), and, when the volume is anisotropic,
// 6 directional textures for the levels above the finest (Crassin et al. 2011, section 5.2;
// gpu/dense/mip_filter.hpp gives their rule). Trilinear filtering inside a level, linear between
// levels, each level read at the centre of the sample's texel layer across the cone's dominant
// axis and the directional faces blended (cone_sample_rules.glsl); outside the grid the border
// is empty.
// Active only when the program defines SVOGI_VOLUME_DENSE.
#include "../shared/bindings.h"
// Outside the #ifdef: the include expander expands a file once, where it first meets it.
#include "../shared/volume_sampling_params.h"
// Outside the guard: the include is expanded once per program, and both volumes use it.
#include "cone_sample_rules.glsl"
#ifdef SVOGI_VOLUME_DENSE

// Units: shared/bindings.h (the G-buffer, shadow maps and materials take the others).
layout(binding = SVOGI_VOLUME_RADIANCE_UNIT) uniform sampler3D uRadianceVolume;
// Directional levels: texture level k = volume level k + 1, each what a ray travelling along
// that direction sees. Separate samplers, not an array: the face a cone picks varies between
// invocations, and sampler arrays may only be indexed dynamically uniformly.
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT + 0) uniform sampler3D uVolumePosX;
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT + 1) uniform sampler3D uVolumeNegX;
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT + 2) uniform sampler3D uVolumePosY;
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT + 3) uniform sampler3D uVolumeNegY;
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT + 4) uniform sampler3D uVolumePosZ;
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT + 5) uniform sampler3D uVolumeNegZ;
// The grid and uVolume.anisotropic (1: the directional textures are bound and filtered) come
// from shared/volume_sampling_params.h, included above.

// The directional value at texture lod `lod` for a cone travelling along unit `direction`:
// the faces facing the cone blended by directionalBlend, and at the first kSidedLevels volume
// levels with the opposite faces' side of the edge-on views (cone_sample_rules.glsl).
vec4 volumeSampleDirectional(vec3 g, float lod, vec3 direction) {
    vec4 x = direction.x > 0.0 ? textureLod(uVolumePosX, g, lod) : textureLod(uVolumeNegX, g, lod);
    vec4 y = direction.y > 0.0 ? textureLod(uVolumePosY, g, lod) : textureLod(uVolumeNegY, g, lod);
    vec4 z = direction.z > 0.0 ? textureLod(uVolumePosZ, g, lod) : textureLod(uVolumeNegZ, g, lod);
    if (lod >= float(kSidedLevels)) return directionalBlend(x, y, z, direction);
    vec4 ox = direction.x > 0.0 ? textureLod(uVolumeNegX, g, lod) : textureLod(uVolumePosX, g, lod);
    vec4 oy = direction.y > 0.0 ? textureLod(uVolumeNegY, g, lod) : textureLod(uVolumePosY, g, lod);
    vec4 oz = direction.z > 0.0 ? textureLod(uVolumeNegZ, g, lod) : textureLod(uVolumePosZ, g, lod);
    return directionalBlendSided(x, y, z, ox, oy, oz, direction);
}
// One whole level `lod` as a cone along `direction` reads it (cone_sample_rules.glsl): at the
// centre of the texel layer along the cone's dominant axis, isotropic at level 0 or without
// directional levels, else the directional faces blended.
vec4 volumeSampleLevel(vec3 g, int lod, vec3 direction) {
    // A texel of level lod is 2^(lod - log2 N) of the volume's normalised extent.
    const vec3 c = coneLayerCentre(g, exp2(float(lod) - uVolume.maxLevel), direction);
    if (uVolume.anisotropic == 0 || lod == 0) return textureLod(uRadianceVolume, c, float(lod));
    return volumeSampleDirectional(c, float(lod - 1), direction);
}

// Premultiplied radiance and opacity at a (fractional) level as seen by a cone travelling
// along unit `direction`: the two whole levels around it blended linearly.
vec4 volumeSample(vec3 worldPosition, float level, vec3 direction) {
    vec3 g = (worldPosition - uVolume.origin) / uVolume.extent;
    const float m = clamp(level, 0.0, uVolume.maxLevel);
    const int fine = int(floor(m));
    const float w = m - float(fine);
    const vec4 f = volumeSampleLevel(g, fine, direction);
    if (w == 0.0) return f;
    return mix(f, volumeSampleLevel(g, fine + 1, direction), w);
}

float volumeVoxelSize() { return uVolume.voxelSize; }
float volumeMaxLevel() { return uVolume.maxLevel; }

bool volumeContains(vec3 worldPosition) {
    vec3 g = (worldPosition - uVolume.origin) / uVolume.extent;
    return all(greaterThanEqual(g, vec3(0.0))) && all(lessThan(g, vec3(1.0)));
}

// The dense volume keeps no record of empty space: no region to skip.
bool volumeEmptyBox(vec3 worldPosition, out vec3 lo, out vec3 hi) {
    lo = vec3(1.0);
    hi = vec3(0.0);
    return false;
}

bool volumeSampleIsEmpty(vec3 worldPosition, float level, vec3 lo, vec3 hi) { return false; }

// The voxel itself (no filtering) at an integer level, for the voxel view (isotropic).
vec4 volumeFetchVoxel(vec3 worldPosition, int level) {
    ivec3 size = textureSize(uRadianceVolume, level);
    ivec3 v = ivec3(floor((worldPosition - uVolume.origin) / uVolume.extent * vec3(size)));
    if (any(lessThan(v, ivec3(0))) || any(greaterThanEqual(v, size))) return vec4(0.0);
    return texelFetch(uRadianceVolume, v, level);
}
#endif  // SVOGI_VOLUME_DENSE
