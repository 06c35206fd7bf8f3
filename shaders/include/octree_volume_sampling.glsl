// The sparse voxel octree's implementation of the cone-tracing sampling interface
// (cone_tracing.glsl; docs/octree.md, "Cone tracing"): the node pool (SSBO, descended from the
// root) and the brick pool (RGBA16F 3D texture, one 3x3x3 brick per node at texel
// 3 (n % B, (n / B) % B, n / B^2), linear filtering; gpu/octree/octree_bricks.hpp) over the grid of a
// VoxelGridMap. Mip level m of the interface is octree level L - 1 - m (m = 0: the leaves).
// A sample at fractional level m descends once to the coarser of octree levels L-1-floor(m) and
// L-1-ceil(m), samples that node's brick, goes one level deeper and samples again, then blends
// the two linearly by fract(m): trilinear inside a brick, linear across levels, which is the
// dense texture's GL_LINEAR_MIPMAP_LINEAR (a brick reproduces its level's dense trilinear
// function inside the node, docs/octree.md). Where the descent meets a node without children
// the value is 0 (empty space); the dense texture would still blend in the neighbouring cells
// there (up to half a cell of that level beyond geometry), the one place the two differ.
// Anisotropic (uOctreeAnisotropic = 1): above the leaves a sample reads the node's directional
// bricks instead (gpu/octree/octree_bricks.hpp), the three faces the cone's direction sees weighted by
// the squared direction cosines, as dense_volume_sampling.glsl does; the leaves stay isotropic,
// as the dense finest level does, so between mip 0 and 1 the two blend in the same way.
// Active only when the program defines SVOGI_VOLUME_OCTREE (includes are expanded textually
// whether or not the define is set, hence the guard around everything).
#ifdef SVOGI_VOLUME_OCTREE
#include "../shared/octree_types.h"

// Read only: its own block, not octree_common.glsl's, which also declares the build's writable
// info buffer and needs the 1-D dispatch helpers.
layout(std430, binding = SVOGI_NODE_POOL_BINDING) readonly buffer OctreeSamplingNodePool {
    uint octreeSamplingNodeChild[];
};
// Unit 10, where the dense program has its radiance texture (the octree program does not bind
// the dense textures); units 0-9: material, shadow maps; 11-14: the G-buffer.
layout(binding = 10) uniform sampler3D uBrickPool;
uniform vec3 uVolumeOrigin;      // world position of voxel (0, 0, 0)'s lower corner
uniform float uVolumeExtent;     // N h
uniform float uVolumeVoxelSize;  // h
uniform float uVolumeMaxLevel;   // log2(N) = L - 1
uniform int uOctreeLevelCount;   // L
uniform uint uBrickPoolBricks;   // B, bricks per axis of the pool
// The directional bricks: brick d * uOctreeInteriorNodes + node of a pool of uDirectionalBricks
// per axis; unit 15, where the dense program has its first directional texture.
layout(binding = 15) uniform sampler3D uDirectionalBrickPool;
uniform int uOctreeAnisotropic;
uniform uint uOctreeInteriorNodes;
uniform uint uDirectionalBricks;

const uint kOctreeSamplingNoNode = 0xFFFFFFFFu;

// The node of octree level `level` that holds finest voxel v (descending from the root), or
// kOctreeSamplingNoNode when a node on the way has no children.
uint octreeSamplingDescend(uvec3 v, uint startNode, uint startLevel, uint level) {
    const uint log2N = uint(uOctreeLevelCount - 1);
    uint node = startNode;
    for (uint l = startLevel; l < level; ++l) {
        const uint child = octreeSamplingNodeChild[node] & SVOGI_NODE_CHILD_MASK;
        if (child == 0u) return kOctreeSamplingNoNode;
        const uvec3 bit = (v >> (log2N - 1u - l)) & 1u;
        node = child + (bit.x | (bit.y << 1u) | (bit.z << 2u));
    }
    return node;
}

// Texel coordinate of brick `index`'s origin in a pool of b bricks per axis.
vec3 octreeBrickOriginIn(uint index, uint b) {
    return 3.0 * vec3(uvec3(index % b, (index / b) % b, index / (b * b)));
}

// Texel coordinate of node n's brick origin in the (isotropic) pool.
vec3 octreeBrickOrigin(uint node) { return octreeBrickOriginIn(node, uBrickPoolBricks); }

// The texel position inside a node's brick of grid position g (finest voxels) on octree level
// `level`: brickOrigin + 1/2 + 2 f, f the position inside the node in [0, 1]^3, maps the
// node's lower corner, centre and upper corner onto the brick's texel centres 0, 1 and 2.
vec3 octreeBrickOffset(vec3 g, uint level) {
    const float cellSize = exp2(float(uint(uOctreeLevelCount - 1) - level));  // finest voxels
    const vec3 f = clamp(g / cellSize - floor(g / cellSize), 0.0, 1.0);
    return 0.5 + 2.0 * f;
}

// The directional value of an interior node: the faces a cone along unit `direction` sees,
// weighted by the squared direction cosines (which sum to 1).
vec4 octreeSampleDirectional(uint node, vec3 g, uint level, vec3 direction) {
    const vec3 offset = octreeBrickOffset(g, level);
    const float size = 3.0 * float(uDirectionalBricks);
    const uint n = uOctreeInteriorNodes;
    const vec3 w = direction * direction;
    const uint dx = direction.x > 0.0 ? 0u : 1u;
    const uint dy = direction.y > 0.0 ? 2u : 3u;
    const uint dz = direction.z > 0.0 ? 4u : 5u;
    const vec4 x = textureLod(uDirectionalBrickPool,
                              (octreeBrickOriginIn(dx * n + node, uDirectionalBricks) + offset) / size, 0.0);
    const vec4 y = textureLod(uDirectionalBrickPool,
                              (octreeBrickOriginIn(dy * n + node, uDirectionalBricks) + offset) / size, 0.0);
    const vec4 z = textureLod(uDirectionalBrickPool,
                              (octreeBrickOriginIn(dz * n + node, uDirectionalBricks) + offset) / size, 0.0);
    return w.x * x + w.y * y + w.z * z;
}

// Trilinear sample of `node`'s brick at grid position g (finest voxels) on octree level
// `level`: texel brickOrigin + 1/2 + 2 f, f the position inside the node in [0, 1]^3, maps the
// node's lower corner, centre and upper corner onto the brick's texel centres 0, 1 and 2.
vec4 octreeSampleBrick(uint node, vec3 g, uint level) {
    if (node == kOctreeSamplingNoNode) return vec4(0.0);
    const vec3 t = octreeBrickOrigin(node) + octreeBrickOffset(g, level);
    return textureLod(uBrickPool, t / (3.0 * float(uBrickPoolBricks)), 0.0);
}

// What a cone along `direction` sees of `node` at octree level `level`: the directional bricks
// above the leaves when the octree is anisotropic, else the isotropic brick.
vec4 octreeSampleNode(uint node, vec3 g, uint level, vec3 direction) {
    if (node == kOctreeSamplingNoNode) return vec4(0.0);
    if (uOctreeAnisotropic != 0 && level < uint(uOctreeLevelCount - 1))
        return octreeSampleDirectional(node, g, level, direction);
    return octreeSampleBrick(node, g, level);
}

// Premultiplied radiance and opacity at a (fractional) mip level, as seen by a cone along unit
// `direction` (used only when the octree is anisotropic).
vec4 volumeSample(vec3 worldPosition, float level, vec3 direction) {
    const float maxLevel = float(uOctreeLevelCount - 1);
    const float m = clamp(level, 0.0, maxLevel);
    const vec3 g = (worldPosition - uVolumeOrigin) / uVolumeVoxelSize;
    const uint n = 1u << uint(uOctreeLevelCount - 1);
    if (any(lessThan(g, vec3(0.0))) || any(greaterThanEqual(g, vec3(float(n)))))
        return vec4(0.0);
    const uvec3 v = min(uvec3(g), uvec3(n - 1u));
    const float mFloor = floor(m);
    // Octree levels: coarse from ceil(m), fine from floor(m) (equal when m is whole).
    const uint coarseLevel = uint(maxLevel - ceil(m));
    const uint fineLevel = uint(maxLevel - mFloor);
    const uint coarseNode = octreeSamplingDescend(v, 0u, 0u, coarseLevel);
    const vec4 coarse = octreeSampleNode(coarseNode, g, coarseLevel, direction);
    const float w = m - mFloor;
    if (fineLevel == coarseLevel) return coarse;
    // One level deeper from the coarse node (an absent coarse node has no children either).
    const uint fineNode = coarseNode == kOctreeSamplingNoNode
                              ? kOctreeSamplingNoNode
                              : octreeSamplingDescend(v, coarseNode, coarseLevel, fineLevel);
    const vec4 fine = octreeSampleNode(fineNode, g, fineLevel, direction);
    return mix(fine, coarse, w);
}

float volumeVoxelSize() { return uVolumeVoxelSize; }
float volumeMaxLevel() { return uVolumeMaxLevel; }

bool volumeContains(vec3 worldPosition) {
    vec3 g = (worldPosition - uVolumeOrigin) / uVolumeExtent;
    return all(greaterThanEqual(g, vec3(0.0))) && all(lessThan(g, vec3(1.0)));
}

// The node's own value (no filtering) at an integer mip level, for the voxel view: the centre
// texel (1, 1, 1) of its brick, which is the node value; 0 where the node is absent.
vec4 volumeFetchVoxel(vec3 worldPosition, int level) {
    const int maxLevel = uOctreeLevelCount - 1;
    if (level < 0 || level > maxLevel || !volumeContains(worldPosition)) return vec4(0.0);
    const uint n = 1u << uint(maxLevel);
    const uvec3 v =
        min(uvec3((worldPosition - uVolumeOrigin) / uVolumeVoxelSize), uvec3(n - 1u));
    const uint node = octreeSamplingDescend(v, 0u, 0u, uint(maxLevel - level));
    if (node == kOctreeSamplingNoNode) return vec4(0.0);
    return texelFetch(uBrickPool, ivec3(octreeBrickOrigin(node)) + ivec3(1), 0);
}
#endif  // SVOGI_VOLUME_OCTREE
