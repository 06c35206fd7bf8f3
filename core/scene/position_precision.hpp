#pragma once
// Whether float32 positions can hold a scene where it lies. svogi keeps positions as float in
// world space (Mesh::positions, the G-buffer, the voxelizer, the shadow maps), so a scene far
// from the origin has lost its detail at load: at 1e6 m floats are 6 cm apart. Measured on a
// 2 m room under the default sun (64^3, 64x64; the stability table in docs/testing.md): it renders
// as at the origin to the fourth decimal of its mean at 1e3 m, with the grazing faces' shadows
// wrong at 1e4 m (1/3 of a shadow-map texel), 0.04 instead of 0.125 mean at 1e5 m, and black at
// 1e6 m.

#include "core/scene/bounds.hpp"

#include <optional>
#include <string>

namespace svogi {

/// The spacing of float32 values at `x`: the distance from |x| to the next float above it.
double floatSpacingAt(double x);

/// The finest length a frame resolves, with what it is ("a voxel at 64^3").
struct ResolvedLength {
    double metres = 0.0;
    std::string what;
};

/// The sizes float32 geometry can have anywhere in svogi, whatever the frame: a scene's
/// coordinates must lie within kMaxCoordinateMetres of the origin, and its largest extent must
/// be at least kMinExtentMetres. The pipeline multiplies lengths in float (squared distances,
/// a directional light's 1e30 "far away" distance, shadow-map depths), so both ends fail long
/// before float's own range. Measured on a 1 m quad-and-triangle scaled by k under the default
/// sun (render --res 16 --size 16x16, image mean; 0.0679 at k = 1): the same mean from 1e-11 to
/// 1e9, 0.0652 at 3e9, black (direct light 0) from 5e9, and at 1e20 and above no image ("camera
/// looks at its own position"); 0.2567 at 1e-12. The limits keep a factor of 10 from each
/// failure.
inline constexpr double kMaxCoordinateMetres = 1e9;
inline constexpr double kMinExtentMetres = 1e-10;

/// Why float32 positions cannot hold a scene within `bounds` (coordinates too large or the
/// whole scene too small, with its size and the limit), or nothing when they can. An empty
/// bounds (no geometry) is another error's and gives nothing here.
std::optional<std::string> whyOutsideFloatRange(const Bounds3f& bounds);

/// Throws svogi::Error when float32 positions within `bounds` are more than 1/16 of `finest`
/// apart; the message gives the distance, the spacing there, and how near the origin the scene
/// must be for this frame.
void checkPositionPrecision(const Bounds3f& bounds, const ResolvedLength& finest);

}  // namespace svogi
