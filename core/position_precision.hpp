#pragma once
// Whether float32 positions can hold a scene where it lies. svogi keeps positions as float in
// world space (Mesh::positions, the G-buffer, the voxelizer, the shadow maps), so a scene far
// from the origin has lost its detail at load: at 1e6 m floats are 6 cm apart. Measured on a
// 2 m room under the default sun (64^3, 64x64; the stability table in the README): it renders
// as at the origin to the fourth decimal of its mean at 1e3 m, with the grazing faces' shadows
// wrong at 1e4 m (1/3 of a shadow-map texel), 0.04 instead of 0.125 mean at 1e5 m, and black at
// 1e6 m.

#include "core/bounds.hpp"

#include <string>

namespace svogi {

/// The spacing of float32 values at `x`: the distance from |x| to the next float above it.
double floatSpacingAt(double x);

/// The finest length a frame resolves, with what it is ("a voxel at 64^3").
struct ResolvedLength {
    double metres = 0.0;
    std::string what;
};

/// Throws svogi::Error when float32 positions within `bounds` are more than 1/16 of `finest`
/// apart; the message gives the distance, the spacing there, and how near the origin the scene
/// must be for this frame.
void checkPositionPrecision(const Bounds3f& bounds, const ResolvedLength& finest);

}  // namespace svogi
