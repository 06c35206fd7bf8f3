#version 450 core
// Stage solid_voxelize, merge pass: ORs one mesh's inside bits (the scratch bit buffer, at
// SVOGI_SOLID_TARGET_BINDING, where the fill draw wrote them) into the result, so that
// overlapping meshes give the union of their solids, not the XOR of their crossings. One
// invocation per uint32 word of the layout in gpu/voxelize/solid_voxelize.hpp.
#include "shared/bindings.h"

layout(local_size_x = 64) in;

#include "dispatch_1d.glsl"

layout(std430, binding = SVOGI_SOLID_TARGET_BINDING) readonly buffer ScratchBits {
    uint scratchBits[];
};
layout(std430, binding = SVOGI_SOLID_RESULT_BINDING) buffer ResultBits {
    uint resultBits[];
};

// The words merged: `uSolid.wordCount`, a SolidVoxelizeParams.
#include "shared/solid_voxelize_params.h"

void main() {
    const uint i = linearInvocationIndex();
    if (i >= uSolid.wordCount) {
        return;
    }
    const uint bits = scratchBits[i];
    if (bits != 0u) {
        resultBits[i] |= bits;
    }
}
