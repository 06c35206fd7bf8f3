// One-dimensional work over a two-dimensional dispatch (gpu/platform/dispatch.hpp): a dispatch has at
// most 65,535 work groups per dimension on some devices (llvmpipe), so a list of more than
// 65,535 * local size items is covered by rows of groups. Row y of the grid continues where
// row y - 1 ended; the last row runs past the count, so callers skip indices >= their count.
// Needs a compute shader with a one-dimensional local size (y = z = 1), declared before this
// include (gl_WorkGroupSize is undeclared until the local size is).

uint linearInvocationIndex() {
    return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * (gl_NumWorkGroups.x *
                                                                gl_WorkGroupSize.x);
}
