// Voxel cone tracing, written once over a sampling interface (docs/architecture.md, step 6): the
// dense volume (dense_volume_sampling.glsl) and the octree (step 3) each implement, before
// including this file,
//   vec4  volumeSample(vec3 worldPosition, float level, vec3 direction);
//                        // premultiplied radiance and opacity at a fractional mip level, as
//                        // seen by a cone travelling along unit `direction` (an anisotropic
//                        // volume returns the view from that side; an isotropic one ignores it)
//   float volumeVoxelSize();  // finest voxel edge, world units
//   float volumeMaxLevel();   // coarsest mip level
//   bool  volumeContains(vec3 worldPosition);
//   bool  volumeEmptyBox(vec3 worldPosition, out vec3 lo, out vec3 hi);
//                        // true when the point lies in a region known to hold no geometry at
//                        // any level (the octree: a node without children), with its box in
//                        // the volume's own coordinates (the dense volume knows none: false)
//   bool  volumeSampleIsEmpty(vec3 worldPosition, float level, vec3 lo, vec3 hi);
//                        // true when volumeSample at that point and level reads only cells
//                        // inside that box, hence exactly 0
//
// A cone of full aperture theta from a surface point x0 with unit normal n leaves from
// origin = x0 + offset n along `direction` and is sampled at distances t with footprint diameter
// d = max(h, 2 t tan(theta / 2)), where h is the finest voxel size (a level-l voxel is h 2^l
// wide).
//
// The receiving surface's own voxels (docs/cone_model.md). Trilinear filtering at level l reads
// texels whose centres lie within one texel D = h 2^l of the sample, so a sample at height
// z = dot(p - x0, n) above the surface whose D is larger than about z reads the texels that hold
// the surface itself: a lit floor then lights itself (a plane alone gets 0.68 of its direct light
// as "indirect" light at 60 degrees) and shadows itself (rings on a grazing-lit floor). The
// surface's voxels have centres within h/2 |n|_1 of its tangent plane, a level-l texel's children
// lie within (D - h)/2 |n|_1 of its centre, and the texels read lie within D |n|_1 of the sample
// along n, so every texel a sample reads lies wholly in front of the surface's voxels when
//   D <= z / (1.5 |n|_1).
// A fractional level l blends levels floor(l) and ceil(l), so the bound holds for the coarser
// one: the sample's level is min(log2(d / h), floor(log2(max(h, z / (1.5 |n|_1)) / h))) and its
// diameter D = h 2^level: near the surface a cone is read at a finer level than its footprint
// (a narrower core of the cone), and the caller's offset of 1.5 |n|_1 h makes z >= 1.5 |n|_1 h,
// so that even level 0 does not read the surface.
//
// Steps. A sample reads the texel layer it lies in across the cone's dominant axis
// (cone_sample_rules.glsl), and the ray crosses one such layer every D / max|w_i| of its path.
// Samples are s = stepFactor D / max|w_i| apart, so each layer is read 1 / stepFactor times, and
// each sample's opacity is corrected for its share of the path, a' = 1 - (1 - a)^(s / D): a
// layer then counts once per texel of path through it, whatever the step factor (the indirect
// light of the bunny scene changes by 2% from step factor 0.25 to 1, against 21% with steps
// in footprint diameters). Samples are composited front to back: c += (1 - A) c',
// A += (1 - A) a'.
//
// Empty-space skipping (Crassin et al. 2011; uVolume.emptySpaceSkipping): a sample that reads 0 asks
// the volume for the empty region around it; later samples of the cone whose trilinear
// footprints (both mip levels they blend) lie inside that region are not taken, since they
// would read exactly 0: the result is bit-identical to the plain march, which keeps the same
// sample positions (the march still steps through the region; only the sampling is saved).
#include "../shared/bindings.h"
// The march's parameters (step factor, empty-space skipping, sample counting): `uVolume`.
#include "../shared/volume_sampling_params.h"

// Sample counts (ConeTraceOptions::countSamples, uVolume.countSamples): [0] samples taken,
// [1] samples skipped, added once per cone.
layout(std430, binding = SVOGI_CONE_SAMPLE_COUNT_BINDING) buffer ConeSampleCounts {
    uint coneSampleCounts[2];
};

struct ConeResult {
    vec3 radiance;     // composited premultiplied radiance
    float opacity;     // accumulated opacity A in [0, 1]
    float occlusion;   // opacity weighted by 1 / (1 + t / falloffDistance), for AO
};

// |n|_1: how many voxels thick, along n, a surface of normal n is in the voxel grid.
float surfaceLayerVoxels(vec3 n) {
    return abs(n.x) + abs(n.y) + abs(n.z);
}

ConeResult traceCone(vec3 surfacePoint, vec3 normal, float offset, vec3 direction, float aperture,
                     float maxDistance, float falloffDistance) {
    float h = volumeVoxelSize();
    float tanHalf = tan(0.5 * aperture);
    float maxLevel = volumeMaxLevel();
    vec3 origin = surfacePoint + offset * normal;
    float surfaceReach = 1.0 / (1.5 * surfaceLayerVoxels(normal));
    // The ray's path between two texel layers across its dominant axis, in texels
    // (cone_sample_rules.glsl): samples stepFactor of it apart read each layer 1 / stepFactor
    // times.
    vec3 absDirection = abs(direction);
    float layerSpacing = 1.0 / max(absDirection.x, max(absDirection.y, absDirection.z));
    ConeResult r = ConeResult(vec3(0.0), 0.0, 0.0);
    // The last empty region met (none yet: an inverted box).
    vec3 emptyLo = vec3(1.0), emptyHi = vec3(0.0);
    uint taken = 0u, skipped = 0u;
    // Start one voxel out: the caller has already offset the origin along the normal.
    float t = h;
    while (t < maxDistance && r.opacity < 0.995) {
        float footprint = max(h, 2.0 * t * tanHalf);
        vec3 p = origin + t * direction;
        float height = dot(p - surfacePoint, normal);
        // A fractional level blends two levels: the coarser one must keep off the surface too.
        float levelCap = floor(log2(max(height * surfaceReach, h) / h));
        float level = min(log2(footprint / h), levelCap);
        float diameter = h * exp2(level);
        float step = uVolume.stepFactor * diameter * layerSpacing;
        if (level > maxLevel) break;
        if (!volumeContains(p)) break;
        if (uVolume.emptySpaceSkipping != 0 && volumeSampleIsEmpty(p, level, emptyLo, emptyHi)) {
            ++skipped;
            t += step;
            continue;
        }
        ++taken;
        vec4 s = volumeSample(p, level, direction);
        if (s.a <= 0.0 && uVolume.emptySpaceSkipping != 0 && !volumeEmptyBox(p, emptyLo, emptyHi)) {
            emptyLo = vec3(1.0);
            emptyHi = vec3(0.0);
        }
        if (s.a > 0.0) {
            float a = 1.0 - pow(1.0 - min(s.a, 1.0), step / diameter);
            vec3 c = s.rgb * (a / s.a);
            float w = 1.0 - r.opacity;
            r.radiance += w * c;
            r.occlusion += w * a / (1.0 + t / falloffDistance);
            r.opacity += w * a;
        }
        t += step;
    }
    if (uVolume.countSamples != 0) {
        atomicAdd(coneSampleCounts[0], taken);
        atomicAdd(coneSampleCounts[1], skipped);
    }
    return r;
}

// Visibility in [0, 1] along a cone towards a point `distance` away (soft shadows).
// The cone stops where its samples' trilinear reach (about one footprint diameter, 2 t
// tan(aperture/2)) would touch the light's end: t + d <= distance. Otherwise the last samples
// pick up whatever surrounds the light (the ceiling around a ceiling light), with an opacity
// that depends on the step's phase, which shows as rings of shadow around the light.
float traceVisibility(vec3 surfacePoint, vec3 normal, float offset, vec3 direction,
                      float aperture, float distance) {
    float reach = distance / (1.0 + 2.0 * tan(0.5 * aperture));
    ConeResult r = traceCone(surfacePoint, normal, offset, direction, aperture, reach, 1.0);
    return 1.0 - r.opacity;
}
