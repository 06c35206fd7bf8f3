#include "core/scene/position_precision.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace svogi {

double floatSpacingAt(double x) {
    const double a = std::abs(x);
    // Normal floats: 2^(e - 23) for a in [2^e, 2^(e+1)); below the normal range, 2^-149.
    return a < 0x1p-126 ? 0x1p-149 : std::ldexp(1.0, std::ilogb(a) - 23);
}

std::optional<std::string> whyOutsideFloatRange(const Bounds3f& bounds) {
    if (bounds.isEmpty())
        return std::nullopt;
    const glm::dvec3 lo(bounds.min), hi(bounds.max);
    const double farthest = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                                      std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
    const glm::dvec3 extent = hi - lo;
    const double largest = std::max({extent.x, extent.y, extent.z});
    if (farthest > kMaxCoordinateMetres)
        return fmt::format(
            "the geometry reaches {:.3g} m from the origin (extent {:.3g} x {:.3g} x {:.3g} m), "
            "beyond the {:.0g} m that svogi's float32 positions handle: scale the scene down "
            "(e.g. to metres)",
            farthest, extent.x, extent.y, extent.z, kMaxCoordinateMetres);
    // An extent of 0 is a point or a set of degenerate triangles: the geometry audit's to name.
    if (largest > 0.0 && largest < kMinExtentMetres)
        return fmt::format(
            "the geometry is only {:.3g} m across (extent {:.3g} x {:.3g} x {:.3g} m), below the "
            "{:.0g} m that svogi's float32 positions handle: scale the scene up (e.g. to metres)",
            largest, extent.x, extent.y, extent.z, kMinExtentMetres);
    return std::nullopt;
}

void checkPositionPrecision(const Bounds3f& bounds, const ResolvedLength& finest) {
    if (bounds.isEmpty() || !(finest.metres > 0.0))
        return;
    const glm::dvec3 lo(bounds.min), hi(bounds.max);
    const double farthest = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                                      std::abs(hi.x), std::abs(hi.y), std::abs(hi.z)});
    const double allowed = finest.metres / 16.0;
    const double spacing = floatSpacingAt(farthest);
    if (spacing <= allowed)
        return;
    // Below 2^(ilogb(allowed) + 24) the spacing is at most `allowed`.
    const double limit = std::ldexp(1.0, std::ilogb(allowed) + 24);
    throw Error(fmt::format(
        "the scene lies up to {:.6g} m from the origin, where float32 positions are {:.3g} m "
        "apart, {:.3g} of {} ({:.3g} m): svogi keeps positions as float in world space, so move "
        "the scene to within {:.3g} m of the origin",
        farthest, spacing, spacing / finest.metres, finest.what, finest.metres, limit));
}

}  // namespace svogi
