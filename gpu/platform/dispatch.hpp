#pragma once
// One-dimensional compute work (one invocation per fragment, per node, ...) over a
// two-dimensional grid of work groups: a dispatch may have at most
// GL_MAX_COMPUTE_WORK_GROUP_COUNT groups per dimension, 65,535 on llvmpipe (and the GL
// minimum), which one row of 64-wide groups exhausts at 4.2 million invocations. The grid is
// rows of at most that many groups; the shader side, shaders/include/dispatch_1d.glsl,
// reconstructs the 1-D index with linearInvocationIndex(), and every such shader must skip the
// indices beyond its count (the last row is only partly used).

#include "gpu/platform/shader_program.hpp"

#include <glm/vec3.hpp>

#include <cstdint>

namespace svogi {

/// The groups of a 2-D dispatch covering `invocations` invocations of a 1-D local size
/// `localSize`: x = min(groups, maxGroupsX), y = ceil(groups / x), z = 1; (0, 0, 0) for no
/// invocations. Throws svogi::Error when y exceeds maxGroupsY or the grid's indices would not
/// fit 32 bits.
glm::uvec3 dispatchGrid1d(std::uint64_t invocations, std::uint32_t localSize,
                          std::uint32_t maxGroupsX = 65535, std::uint32_t maxGroupsY = 65535);

/// dispatchGrid1d with this device's GL_MAX_COMPUTE_WORK_GROUP_COUNT (x and y, each capped at
/// 65,535, the GL minimum, so that results do not depend on the device's shape).
glm::uvec3 deviceDispatchGrid1d(std::uint64_t invocations, std::uint32_t localSize);

/// Dispatches `program` (a compute program with local size (x, 1, 1)) over `invocations`
/// 1-D invocations with deviceDispatchGrid1d; nothing for zero invocations.
void dispatch1d(const ShaderProgram& program, std::uint64_t invocations);

}  // namespace svogi
