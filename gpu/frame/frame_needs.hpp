#pragma once
// What one frame's image reads (docs/stage_plan.md): RenderPipeline runs, allocates and traces
// only this, and its stage plan says why it left the rest out. Each rule keeps the image the
// same bit for bit (tests/gpu/stage_plan_test.cpp compares every one with the full plan):
// - voxels: every mode but phong, and direct with shadow maps or no shadows, reads the volume;
// - radiance: mode ao reads only opacity, which the injection writes without any light;
// - shadow maps: read by an injection with shadows, and by direct light with map shadows;
// - direct light (and its shadow cones or map lookups): shown by gi, direct and phong only;
// - diffuse cones (indirect diffuse and AO): shown by gi, indirect and ao only;
// - the specular cone: shown by gi and specular, for glossy materials only;
// - emission: only for emissive materials;
// - mip levels: only up to the coarsest one a cone of the frame can read
// (core/grid/cone_reach.hpp). A full plan (RenderOptions::skipUnneeded false) needs everything, as
// a check of the rules.

#include "core/scene/scene.hpp"
#include "gpu/volume/cone_options.hpp"
#include "gpu/volume/voxel_lighting.hpp"

namespace svogi {

struct FrameNeeds {
    bool voxels = true;
    bool radiance = true;
    bool shadowMaps = true;
    bool directLight = true;
    bool shadowCones = true;
    bool diffuseCones = true;
    bool specularCone = true;
    bool glossy = true;
    bool emission = true;
    /// Mip levels 0 .. coarsestLevel are read (volume levels, the dense mip chain's numbering).
    int coarsestLevel = 0;
};

/// The needs of a frame of `scene` with these options, over a volume of `levels` mip levels
/// whose finest voxel is voxelSize and whose side is extent (world units).
FrameNeeds frameNeeds(const Scene& scene, const ConeTraceOptions& cone,
                      const InjectLightOptions& inject, bool skipUnneeded, int levels,
                      double voxelSize, double extent);

}  // namespace svogi
