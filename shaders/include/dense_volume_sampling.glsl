// The dense volume's implementation of the cone-tracing sampling interface
// (cone_tracing.glsl): a mip-mapped RGBA16F 3D texture of premultiplied radiance and opacity
// over the grid of a VoxelGridMap (gpu/dense/dense_volume.hpp), and, when the volume is anisotropic,
// 6 directional textures for the levels above the finest (Crassin et al. 2011, section 5.2;
// gpu/dense/mip_filter.hpp gives their rule). Trilinear filtering inside a level, linear between
// levels (GL_LINEAR_MIPMAP_LINEAR); outside the grid the border is empty.
// Active only when the program defines SVOGI_VOLUME_DENSE.
#ifdef SVOGI_VOLUME_DENSE

// Units 0-9: material, shadow maps; 11-14: the G-buffer (cone_trace.comp.glsl).
layout(binding = 10) uniform sampler3D uRadianceVolume;
// Directional levels: texture level k = volume level k + 1, each what a ray travelling along
// that direction sees. Separate samplers, not an array: the face a cone picks varies between
// invocations, and sampler arrays may only be indexed dynamically uniformly.
layout(binding = 15) uniform sampler3D uVolumePosX;
layout(binding = 16) uniform sampler3D uVolumeNegX;
layout(binding = 17) uniform sampler3D uVolumePosY;
layout(binding = 18) uniform sampler3D uVolumeNegY;
layout(binding = 19) uniform sampler3D uVolumePosZ;
layout(binding = 20) uniform sampler3D uVolumeNegZ;
uniform int uVolumeAnisotropic;  // 1: the directional textures are bound and filtered
uniform vec3 uVolumeOrigin;      // world position of voxel (0, 0, 0)'s lower corner
uniform float uVolumeExtent;     // N h
uniform float uVolumeVoxelSize;  // h
uniform float uVolumeMaxLevel;   // log2(N)

// The directional value at texture lod `lod` for a cone travelling along unit `direction`:
// the faces facing the cone weighted by the squared direction cosines (which sum to 1), so
// that an axis-aligned cone sees exactly one face.
vec4 volumeSampleDirectional(vec3 g, float lod, vec3 direction) {
    vec3 w = direction * direction;
    vec4 x = direction.x > 0.0 ? textureLod(uVolumePosX, g, lod) : textureLod(uVolumeNegX, g, lod);
    vec4 y = direction.y > 0.0 ? textureLod(uVolumePosY, g, lod) : textureLod(uVolumeNegY, g, lod);
    vec4 z = direction.z > 0.0 ? textureLod(uVolumePosZ, g, lod) : textureLod(uVolumeNegZ, g, lod);
    return w.x * x + w.y * y + w.z * z;
}

// Premultiplied radiance and opacity at a (fractional) level as seen by a cone travelling
// along unit `direction`.
vec4 volumeSample(vec3 worldPosition, float level, vec3 direction) {
    vec3 g = (worldPosition - uVolumeOrigin) / uVolumeExtent;
    if (uVolumeAnisotropic == 0 || level <= 0.0) return textureLod(uRadianceVolume, g, level);
    if (level >= 1.0) return volumeSampleDirectional(g, level - 1.0, direction);
    // Between the finest level, isotropic, and the first directional one.
    return mix(textureLod(uRadianceVolume, g, 0.0), volumeSampleDirectional(g, 0.0, direction),
               level);
}

float volumeVoxelSize() { return uVolumeVoxelSize; }
float volumeMaxLevel() { return uVolumeMaxLevel; }

bool volumeContains(vec3 worldPosition) {
    vec3 g = (worldPosition - uVolumeOrigin) / uVolumeExtent;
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
    ivec3 v = ivec3(floor((worldPosition - uVolumeOrigin) / uVolumeExtent * vec3(size)));
    if (any(lessThan(v, ivec3(0))) || any(greaterThanEqual(v, size))) return vec4(0.0);
    return texelFetch(uRadianceVolume, v, level);
}
#endif  // SVOGI_VOLUME_DENSE
