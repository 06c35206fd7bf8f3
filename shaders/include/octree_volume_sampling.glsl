// The sparse voxel octree's implementation of the cone-tracing sampling interface
// (cone_tracing.glsl; docs/octree.md, "Cone tracing"): the node pool (SSBO, descended from the
// root) and the brick pool (3D texture, 3x3x3 bricks at texel 3 (t % B, (t / B) % B,
// t / B^2), linear filtering; gpu/octree/octree_filter.hpp) over the grid of a VoxelGridMap.
// The pools are RGBA16F, or with uVolume.compactBricks = 1 RGB9_E5 radiance beside an R16
// opacity pool of the same layout (gpu/octree/brick_pool.hpp), filtered at the same coordinate.
// Mip level m of the interface has the cells of octree level L - 1 - m (m = 0: the leaves), and
// lives in the bricks of their parents, octree level L - 2 - m (the root's virtual parent,
// brick 0, for m = L - 1): its texel centres are the centres of the node's child cells and of
// the first ones beyond its upper faces, and every node whose window holds anything has one
// (empty nodes just below geometry too), found through the node's brick pointer. So a
// sample of mip m shifts its position down by half a cell of m, descends to the node of level
// L - 2 - m that holds the shifted point, and filters its brick at 1/2 + 2 f (f the shifted
// point's position inside the node): hardware trilinear filtering inside the brick is then the
// dense level's own trilinear function. A fractional m samples floor(m) and ceil(m) and blends
// them linearly by fract(m), each at the centre of the sample's texel layer across the cone's
// dominant axis (cone_sample_rules.glsl), as the dense volume does.
// Where the shifted point's node has no brick (the descent meets a node without children, or a
// node whose window is empty) the value is 0, as the dense texture's is there: the build's
// brick-support margin makes every node whose window holds geometry exist (core/reference/cpu_octree.hpp),
// so the two volumes agree everywhere up to RGBA16F rounding.
// Anisotropic (uVolume.anisotropic = 1): above mip 0 a sample reads the directional bricks
// instead, the three faces the cone's direction sees blended by directionalBlend, as
// dense_volume_sampling.glsl does; mip 0 (the leaves) stays isotropic, as the dense finest
// level does.
// Active only when the program defines SVOGI_VOLUME_OCTREE (includes are expanded textually
// whether or not the define is set, hence the guard around everything).
// Outside the guard: the include is expanded once per program, and both volumes use it.
#include "../shared/bindings.h"
// Outside the #ifdef: the include expander expands a file once, where it first meets it.
#include "../shared/volume_sampling_params.h"

#include "cone_sample_rules.glsl"
#ifdef SVOGI_VOLUME_OCTREE
#include "../shared/octree_types.h"

// Read only: its own block, not octree_common.glsl's, which also declares the build's writable
// info buffer and needs the 1-D dispatch helpers.
layout(std430, binding = SVOGI_NODE_POOL_BINDING) readonly buffer OctreeSamplingNodePool {
    uint octreeSamplingNodeChild[];
};
// The brick pointer of every node above the leaves (0: none; gpu/octree/octree_cells.hpp).
layout(std430, binding = SVOGI_NODE_BRICK_BINDING) readonly buffer OctreeSamplingNodeBricks {
    uint octreeSamplingNodeBrick[];
};
// At the unit where the dense program has its radiance texture (the octree program does not bind
// the dense textures).
layout(binding = SVOGI_VOLUME_RADIANCE_UNIT) uniform sampler3D uBrickPool;
// The grid (maxLevel = L - 1), the level count L, the pools' sizes and uVolume.anisotropic
// come from shared/volume_sampling_params.h, included above.
// The directional bricks: brick d * uVolume.directionalStride + t of a pool of
// uVolume.directionalBricks per axis, at the unit where the dense program has its first
// directional texture.
layout(binding = SVOGI_VOLUME_DIRECTIONAL_UNIT) uniform sampler3D uDirectionalBrickPool;
// The compact format's opacity pools (uVolume.compactBricks = 1).
layout(binding = SVOGI_OCTREE_BRICK_OPACITY_UNIT) uniform sampler3D uBrickOpacity;
layout(binding = SVOGI_OCTREE_DIRECTIONAL_OPACITY_UNIT) uniform sampler3D uDirectionalOpacity;

const uint kOctreeSamplingNoNode = 0xFFFFFFFFu;

// The node of octree level `level` that holds finest voxel v (descending from the root), or
// kOctreeSamplingNoNode when a node on the way has no children.
uint octreeSamplingDescend(uvec3 v, uint startNode, uint startLevel, uint level) {
    const uint log2N = uint(uVolume.octreeLevelCount - 1);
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

// A pool's filtered value at normalised coordinate `t`: its RGBA, or the compact format's
// radiance and its opacity pool's value at the same coordinate (filtering is linear, so this is
// the filtered RGBA of the same texels).
vec4 octreeFilterPool(sampler3D colour, sampler3D opacity, vec3 t) {
    const vec4 c = textureLod(colour, t, 0.0);
    if (uVolume.compactBricks == 0) return c;
    return vec4(c.rgb, textureLod(opacity, t, 0.0).r);
}

// Directional face `face` (0..5: +x, -x, +y, -y, +z, -z) of brick `tile` at texel offset
// `offset` inside the brick.
vec4 octreeDirectionalFace(uint face, uint tile, vec3 offset) {
    const uint index = face * uVolume.directionalStride + tile;
    const vec3 t = octreeBrickOriginIn(index, uVolume.directionalBricks) + offset;
    return octreeFilterPool(uDirectionalBrickPool, uDirectionalOpacity,
                            t / (3.0 * float(uVolume.directionalBricks)));
}

// What a cone along `direction` sees of brick `tile` (isotropic, or the three faces of its
// directional bricks blended by directionalBlend, cone_sample_rules.glsl, and with `sided` the
// opposite faces' side of the edge-on views, directionalBlendSided) at texel offset `offset`
// inside the brick, with the lookup's border weight.
vec4 octreeSampleBrick(uint tile, vec3 offset, float weight, bool directional, bool sided,
                       vec3 direction) {
    if (!directional) {
        const vec3 t = octreeBrickOriginIn(tile, uVolume.brickPoolBricks) + offset;
        return weight *
               octreeFilterPool(uBrickPool, uBrickOpacity, t / (3.0 * float(uVolume.brickPoolBricks)));
    }
    const uint dx = direction.x > 0.0 ? 0u : 1u;
    const uint dy = direction.y > 0.0 ? 2u : 3u;
    const uint dz = direction.z > 0.0 ? 4u : 5u;
    const vec4 x = octreeDirectionalFace(dx, tile, offset);
    const vec4 y = octreeDirectionalFace(dy, tile, offset);
    const vec4 z = octreeDirectionalFace(dz, tile, offset);
    // The border weight applies to each face before the (non-linear) blend, as the dense
    // texture's border does.
    if (!sided) return directionalBlend(weight * x, weight * y, weight * z, direction);
    // The opposite faces: face d ^ 1 (+x <-> -x, and so on).
    const vec4 ox = octreeDirectionalFace(dx ^ 1u, tile, offset);
    const vec4 oy = octreeDirectionalFace(dy ^ 1u, tile, offset);
    const vec4 oz = octreeDirectionalFace(dz ^ 1u, tile, offset);
    return directionalBlendSided(weight * x, weight * y, weight * z, weight * ox, weight * oy,
                                 weight * oz, direction);
}

// The brick holding mip level `mip` (whole) at grid position g (finest voxels): the shifted
// point's voxel and the level of the bricks' nodes (-1: the root's virtual parent, brick 0), the
// texel offset inside the brick, the weight towards the grid's lower border, and, once
// octreeResolveBrick has descended, the brick (0 with weight 0 where the node has none).
struct OctreeBrickLookup {
    uvec3 voxel;
    int level;
    vec3 offset;
    float weight;
    uint tile;
};

OctreeBrickLookup octreeBrickLattice(vec3 g, int mip) {
    const int log2N = uVolume.octreeLevelCount - 1;
    const float cell = exp2(float(mip));  // finest voxels per cell of the mip
    // The brick lattice lies on the mip's cell centres: shift by half a cell.
    const vec3 shifted = g - 0.5 * cell;
    const vec3 below = min(shifted, vec3(0.0)) / cell;  // in (-1/2, 0] per axis
    OctreeBrickLookup result;
    result.weight = (1.0 + below.x) * (1.0 + below.y) * (1.0 + below.z);
    const vec3 p = max(shifted, vec3(0.0));
    const float nodeSize = 2.0 * cell;
    const vec3 f = p / nodeSize - floor(p / nodeSize);
    // At f = 0 (and near 1) the normalised coordinate's rounding, about 1e-5 texel in a pool of
    // a few hundred texels, can give the next brick in the pool that weight (llvmpipe filters
    // with fp32 weights; GPUs quantise them to 8 bits and give it none). A guard band would
    // move every border sample instead; the sampling tests bound this effect.
    result.offset = 0.5 + 2.0 * f;
    result.level = log2N - 1 - mip;
    result.voxel = min(uvec3(p), uvec3((1u << uint(log2N)) - 1u));
    result.tile = 0u;
    return result;
}

// The descent restarts from the deepest common ancestor of the last one (Crassin et al.'s
// consecutive samples): gOctreePath[l] is the node of level l on the way to gOctreePathVoxel,
// valid for l <= gOctreePathDepth (level 0 is the root, node 0). Per invocation, so each
// shading invocation's cones reuse their own last path; any query is answered correctly, the
// cache only saves the reads above the common ancestor.
uint gOctreePath[SVOGI_MAX_LEVELS + 1u];
uvec3 gOctreePathVoxel = uvec3(0u);
int gOctreePathDepth = 0;

// The node of octree level `level` that holds finest voxel v, or kOctreeSamplingNoNode when a
// node on the way has no children: the same answer as octreeSamplingDescend from the root.
uint octreeCachedDescend(uvec3 v, int level) {
    const int log2N = uVolume.octreeLevelCount - 1;
    const uvec3 differing = v ^ gOctreePathVoxel;
    const uint x = max(differing.x, max(differing.y, differing.z));
    // Levels 0 .. sameUpTo hold the same nodes for both voxels.
    const int sameUpTo = x == 0u ? log2N : log2N - 1 - findMSB(x);
    const int start = min(min(sameUpTo, gOctreePathDepth), level);
    uint node = start == 0 ? 0u : gOctreePath[start];
    if (start == level) return node;
    for (int l = start; l < level; ++l) {
        const uint child = octreeSamplingNodeChild[node] & SVOGI_NODE_CHILD_MASK;
        if (child == 0u) {
            gOctreePathVoxel = v;
            gOctreePathDepth = l;
            return kOctreeSamplingNoNode;
        }
        const uvec3 bit = (v >> uint(log2N - 1 - l)) & 1u;
        node = child + (bit.x | (bit.y << 1u) | (bit.z << 2u));
        gOctreePath[l + 1] = node;
    }
    gOctreePathVoxel = v;
    gOctreePathDepth = level;
    return node;
}

// The brick of a lookup from octreeBrickLattice (0 with weight 0 where its node has none).
void octreeResolveBrick(inout OctreeBrickLookup brick) {
    if (brick.level < 0) return;  // the root's virtual parent: brick 0
    const uint node = octreeCachedDescend(brick.voxel, brick.level);
    brick.tile = node == kOctreeSamplingNoNode ? 0u : octreeSamplingNodeBrick[node];
    if (brick.tile == 0u) brick.weight = 0.0;
}

// What a cone along `direction` sees of a resolved lookup of whole mip level `mip`.
vec4 octreeSampleLookup(OctreeBrickLookup brick, int mip, vec3 direction) {
    if (brick.weight == 0.0) return vec4(0.0);
    const bool directional = uVolume.anisotropic != 0 && mip > 0;
    return octreeSampleBrick(brick.tile, brick.offset, brick.weight, directional,
                             mip <= kSidedLevels, direction);
}

// Premultiplied radiance and opacity at a (fractional) mip level, as seen by a cone along unit
// `direction` (used only when the octree is anisotropic).
vec4 volumeSample(vec3 worldPosition, float level, vec3 direction) {
    const float maxLevel = float(uVolume.octreeLevelCount - 1);
    const float m = clamp(level, 0.0, maxLevel);
    const vec3 g = (worldPosition - uVolume.origin) / uVolume.voxelSize;
    const float n = exp2(maxLevel);
    if (any(lessThan(g, vec3(0.0))) || any(greaterThanEqual(g, vec3(n)))) return vec4(0.0);
    const int mFine = int(floor(m));
    const float w = m - float(mFine);
    // Each level at the centre of its texel layer along the cone (cone_sample_rules.glsl). The
    // coarse level first: the fine one's path then mostly continues it.
    OctreeBrickLookup coarse =
        octreeBrickLattice(coneLayerCentre(g, exp2(float(mFine + 1)), direction), mFine + 1);
    if (w > 0.0) octreeResolveBrick(coarse);
    OctreeBrickLookup fine = octreeBrickLattice(coneLayerCentre(g, exp2(float(mFine)), direction), mFine);
    octreeResolveBrick(fine);
    const vec4 f = octreeSampleLookup(fine, mFine, direction);
    if (w == 0.0) return f;
    return mix(f, octreeSampleLookup(coarse, mFine + 1, direction), w);
}

float volumeVoxelSize() { return uVolume.voxelSize; }
float volumeMaxLevel() { return uVolume.maxLevel; }

bool volumeContains(vec3 worldPosition) {
    vec3 g = (worldPosition - uVolume.origin) / uVolume.extent;
    return all(greaterThanEqual(g, vec3(0.0))) && all(lessThan(g, vec3(1.0)));
}

// The empty region around a point, in finest voxels: the node without children where the
// descent from the root stops (above the leaf level), whose region holds no geometry, so every
// cell inside it is 0 at every level (cone_tracing.glsl's empty-space skipping).
bool volumeEmptyBox(vec3 worldPosition, out vec3 lo, out vec3 hi) {
    lo = vec3(1.0);
    hi = vec3(0.0);
    if (!volumeContains(worldPosition)) return false;
    const int log2N = uVolume.octreeLevelCount - 1;
    const uint n = 1u << uint(log2N);
    const uvec3 v =
        min(uvec3((worldPosition - uVolume.origin) / uVolume.voxelSize), uvec3(n - 1u));
    // A descent that stops records the level of the node without children.
    if (octreeCachedDescend(v, log2N) != kOctreeSamplingNoNode) return false;  // a leaf
    const uint size = n >> uint(gOctreePathDepth);  // the empty node's edge, finest voxels
    lo = vec3((v / size) * size);
    hi = lo + float(size);
    return true;
}

// Whether volumeSample(worldPosition, level) reads only cells inside the box [lo, hi) (finest
// voxels, from volumeEmptyBox): at each of the two mips it blends, the 2x2x2 cells its trilinear
// filter weights are those from floor(g / s - 1/2) (s the mip's cell edge), the same cells the
// shifted brick lookup filters, so if they all lie in the box the sample is exactly 0.
bool volumeSampleIsEmpty(vec3 worldPosition, float level, vec3 lo, vec3 hi) {
    const float maxLevel = float(uVolume.octreeLevelCount - 1);
    const float m = clamp(level, 0.0, maxLevel);
    const vec3 g = (worldPosition - uVolume.origin) / uVolume.voxelSize;
    for (int k = 0; k < 2; ++k) {
        const float s = exp2(k == 0 ? floor(m) : ceil(m));
        const vec3 first = floor(g / s - 0.5) * s;  // lower corner of the first cell
        if (any(lessThan(first, lo)) || any(greaterThan(first + 2.0 * s, hi))) return false;
    }
    return true;
}

// A cell's own value (no filtering) at an integer mip level, for the voxel view: its texel in
// its parent's brick (the octant's), 0 where the cell has no node.
vec4 volumeFetchVoxel(vec3 worldPosition, int level) {
    const int maxLevel = uVolume.octreeLevelCount - 1;
    if (level < 0 || level > maxLevel || !volumeContains(worldPosition)) return vec4(0.0);
    const uint n = 1u << uint(maxLevel);
    const uvec3 v =
        min(uvec3((worldPosition - uVolume.origin) / uVolume.voxelSize), uvec3(n - 1u));
    uint tile = 0u;  // the root's virtual parent
    uvec3 octant = uvec3(0u);
    if (level < maxLevel) {
        const uint parentLevel = uint(maxLevel - level - 1);
        const uint parent = octreeSamplingDescend(v, 0u, 0u, parentLevel);
        if (parent == kOctreeSamplingNoNode) return vec4(0.0);
        tile = octreeSamplingNodeBrick[parent];
        if (tile == 0u) return vec4(0.0);
        octant = (v >> uint(level)) & 1u;
    }
    const ivec3 texel = ivec3(octreeBrickOriginIn(tile, uVolume.brickPoolBricks)) + ivec3(octant);
    const vec4 c = texelFetch(uBrickPool, texel, 0);
    return uVolume.compactBricks == 0 ? c : vec4(c.rgb, texelFetch(uBrickOpacity, texel, 0).r);
}
#endif  // SVOGI_VOLUME_OCTREE
