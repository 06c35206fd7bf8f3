#version 450 core
// The storage reach probe (gpu/platform/storage_reach.hpp): one invocation writes a marker into
// the last word of the bound buffer, where an indexed write past GL_MAX_SHADER_STORAGE_BLOCK_SIZE
// lands on a device that addresses the whole binding; the array's length as the shader sees it
// into word 0; and the word the host wrote before the last into word 1 (a load as far out). The
// host reads them back without a shader in the way (glGetBufferSubData).
#include "shared/bindings.h"

layout(local_size_x = 1) in;

// Words 2 and 3 hold, from the host, the last word's index and the marker to store there (the
// probe's parameters ride in its buffer: a uniform block for two words would be all overhead).
layout(std430, binding = SVOGI_STORAGE_REACH_BINDING) buffer ProbeWords {
    uint probeWords[];
};

void main() {
    const uint last = probeWords[2];
    probeWords[0] = uint(probeWords.length());
    probeWords[1] = probeWords[last - 1u];  // a load as far out as the store
    probeWords[last] = probeWords[3];
}
