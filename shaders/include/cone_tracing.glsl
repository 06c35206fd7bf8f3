// Voxel cone tracing, written once over a sampling interface (DESIGN.md, shaders/): the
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
// A cone of full aperture theta from `origin` along `direction` is sampled at distances t
// with footprint diameter d = max(h, 2 t tan(theta / 2)) at mip level log2(d / h), where h
// is the finest voxel size (a level-l voxel is h 2^l wide). Samples are d * uStepFactor
// apart; each sample's opacity is corrected for that spacing, a' = 1 - (1 - a)^uStepFactor,
// so that a step of a whole voxel counts the voxel once whatever the step factor. Samples
// are composited front to back: c += (1 - A) c', A += (1 - A) a'.
//
// Empty-space skipping (Crassin et al. 2011; uEmptySpaceSkipping): a sample that reads 0 asks
// the volume for the empty region around it; later samples of the cone whose trilinear
// footprints (both mip levels they blend) lie inside that region are not taken, since they
// would read exactly 0: the result is bit-identical to the plain march, which keeps the same
// sample positions (the march still steps through the region; only the sampling is saved).

uniform float uStepFactor;  // sample spacing in footprint diameters (0.5 = two per voxel)
uniform int uEmptySpaceSkipping;  // 1: skip the samples of known empty regions
// Sample counts (ConeTraceOptions::countSamples): [0] samples taken, [1] samples skipped, added
// once per cone.
uniform int uCountSamples;
layout(std430, binding = 2) buffer ConeSampleCounts {
    uint coneSampleCounts[2];
};

struct ConeResult {
    vec3 radiance;     // composited premultiplied radiance
    float opacity;     // accumulated opacity A in [0, 1]
    float occlusion;   // opacity weighted by 1 / (1 + t / falloffDistance), for AO
};

ConeResult traceCone(vec3 origin, vec3 direction, float aperture, float maxDistance,
                     float falloffDistance) {
    float h = volumeVoxelSize();
    float tanHalf = tan(0.5 * aperture);
    float maxLevel = volumeMaxLevel();
    ConeResult r = ConeResult(vec3(0.0), 0.0, 0.0);
    // The last empty region met (none yet: an inverted box).
    vec3 emptyLo = vec3(1.0), emptyHi = vec3(0.0);
    uint taken = 0u, skipped = 0u;
    // Start one voxel out: the caller has already offset the origin along the normal.
    float t = h;
    while (t < maxDistance && r.opacity < 0.995) {
        float diameter = max(h, 2.0 * t * tanHalf);
        float level = log2(diameter / h);
        if (level > maxLevel) break;
        vec3 p = origin + t * direction;
        if (!volumeContains(p)) break;
        if (uEmptySpaceSkipping != 0 && volumeSampleIsEmpty(p, level, emptyLo, emptyHi)) {
            ++skipped;
            t += diameter * uStepFactor;
            continue;
        }
        ++taken;
        vec4 s = volumeSample(p, level, direction);
        if (s.a <= 0.0 && uEmptySpaceSkipping != 0 && !volumeEmptyBox(p, emptyLo, emptyHi)) {
            emptyLo = vec3(1.0);
            emptyHi = vec3(0.0);
        }
        if (s.a > 0.0) {
            float a = 1.0 - pow(1.0 - min(s.a, 1.0), uStepFactor);
            vec3 c = s.rgb * (a / s.a);
            float w = 1.0 - r.opacity;
            r.radiance += w * c;
            r.occlusion += w * a / (1.0 + t / falloffDistance);
            r.opacity += w * a;
        }
        t += diameter * uStepFactor;
    }
    if (uCountSamples != 0) {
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
float traceVisibility(vec3 origin, vec3 direction, float aperture, float distance) {
    float reach = distance / (1.0 + 2.0 * tan(0.5 * aperture));
    ConeResult r = traceCone(origin, direction, aperture, reach, 1.0);
    return 1.0 - r.opacity;
}
