#include "gpu/platform/dispatch.hpp"

#include "core/error.hpp"

#include <algorithm>

namespace svogi {

glm::uvec3 dispatchGrid1d(std::uint64_t invocations, std::uint32_t localSize,
                          std::uint32_t maxGroupsX, std::uint32_t maxGroupsY) {
    SVOGI_CHECK(localSize > 0 && maxGroupsX > 0 && maxGroupsY > 0,
                "dispatch: local size {} and group limits {} x {} must be positive", localSize,
                maxGroupsX, maxGroupsY);
    if (invocations == 0)
        return glm::uvec3(0u);
    const std::uint64_t groups = (invocations + localSize - 1) / localSize;
    const std::uint64_t x = std::min<std::uint64_t>(groups, maxGroupsX);
    const std::uint64_t y = (groups + x - 1) / x;
    SVOGI_CHECK(y <= maxGroupsY,
                "dispatch: {} invocations need {} x {} work groups of {}, over the device's {} "
                "groups in y (GL_MAX_COMPUTE_WORK_GROUP_COUNT)",
                invocations, x, y, localSize, maxGroupsY);
    // linearInvocationIndex() is a uint: every invocation of the grid must have its own.
    SVOGI_CHECK(x * y * localSize <= (std::uint64_t{1} << 32),
                "dispatch: {} invocations (a {} x {} grid of {}) exceed 32-bit indices",
                invocations, x, y, localSize);
    return {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), 1u};
}

glm::uvec3 deviceDispatchGrid1d(std::uint64_t invocations, std::uint32_t localSize) {
    GLint maxX = 0, maxY = 0;
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &maxX);
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 1, &maxY);
    const auto cap = [](GLint v) {
        return static_cast<std::uint32_t>(std::clamp<GLint>(v, 1, 65535));
    };
    return dispatchGrid1d(invocations, localSize, cap(maxX), cap(maxY));
}

void dispatch1d(const ShaderProgram& program, std::uint64_t invocations) {
    const glm::ivec3 local = program.workGroupSize();
    SVOGI_CHECK(local.x > 0 && local.y == 1 && local.z == 1,
                "dispatch: program '{}' has local size {}x{}x{}, not a 1-D compute program",
                program.label(), local.x, local.y, local.z);
    if (invocations == 0)
        return;
    program.dispatch(deviceDispatchGrid1d(invocations, static_cast<std::uint32_t>(local.x)));
}

}  // namespace svogi
