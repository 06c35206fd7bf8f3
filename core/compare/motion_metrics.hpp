#pragma once
// The motion metric of issue 26 (docs/dynamic_objects.md, "Measuring motion"): how gradually the
// light on static geometry changes while a dynamic object moves in small steps. For a sequence
// of frames L_0 .. L_{K-1} (luminance) of one fixed camera and the pixels that see the same
// static surface in every frame:
//  - the path ratio: sum over pixels and steps of |L_{k+1} - L_k| over the sum over pixels of
//    |L_{K-1} - L_0|. A change that is monotonic in every pixel gives exactly 1, and the
//    triangle inequality keeps it >= 1; light that goes back and forth as voxels switch gives
//    more.
//  - the per-step change: |L_{k+1} - L_k| of each counted pixel and step, over the image mean,
//    as its 99th percentile and its largest value.
// Plain CPU code on core Images; no GL.

#include "core/io/image.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace svogi {

/// Rec. 709 luminance of a pixel's RGB (the weights tools/svogi_reference/image_error.py uses).
double motionLuminance(const glm::vec4& rgba);

struct MotionMetricsOptions {
    /// A static pixel counts when the sum of its per-step changes exceeds this fraction of the
    /// image mean. The sum, not the end-to-end change: a pixel whose light goes up and comes
    /// back is exactly the back-and-forth the ratio measures, and an end-to-end threshold would
    /// drop it. 1e-3 lies far above float round-off (about 1e-7 of a value) and far below the
    /// 1% step target, so it only keeps pixels that do not change at all out of the count.
    double changeThreshold = 1e-3;
};

struct MotionMetrics {
    int frames = 0;
    std::size_t pixels = 0;          ///< per frame
    std::size_t staticPixels = 0;    ///< pixels the mask lets through
    std::size_t changingPixels = 0;  ///< static pixels whose light changes (the counted ones)
    /// Mean luminance over every pixel of every frame (the block's and the static ones): the
    /// scale the per-step changes are given in.
    double imageMean = 0.0;
    /// Over the counted pixels, in luminance: sum over steps of |dL|, and of |L_last - L_first|.
    double pathSum = 0.0;
    double endToEndSum = 0.0;
    /// pathSum / endToEndSum; empty when no counted pixel changes from the first to the last
    /// frame (then `note` says why), never a division by zero.
    std::optional<double> pathRatio;
    /// The 99th percentile (type 7, numpy's default rule) and the largest of the per-step
    /// per-pixel changes of the counted pixels, over imageMean; 0 when no pixel counts.
    double p99Step = 0.0;
    double maxStep = 0.0;
    /// Empty, or why a figure is absent ("no static pixel changes", ...).
    std::string note;
};

/// The metrics of `frames` (at least two, all of one size, finite) over the pixels whose
/// `staticMask` entry is non-zero (row-major, width * height, the images' order). Throws
/// svogi::Error for fewer than two frames, a size or mask mismatch, or a non-finite pixel.
MotionMetrics measureMotion(std::span<const Image> frames, std::span<const std::uint8_t> staticMask,
                            const MotionMetricsOptions& options = {});

/// The G-buffer of one frame, as a motion measurement needs it: per pixel (row-major, top row
/// first) the world position seen, w > 0.5 where a surface is seen; and the dynamic meshes'
/// triangles of that frame, three world positions each.
struct MotionFrameGeometry {
    std::vector<glm::vec4> positions;
    std::vector<glm::vec3> dynamicTriangles;
};

/// The pixels of static geometry: seen in every frame, at the same position in every frame
/// (within `tolerance`, world units), and farther than `tolerance` from every dynamic triangle
/// of every frame. The last rule removes what the dynamic meshes cover in any frame, also where
/// their surface happens to pass through the same point in every frame (a face moving within
/// its own plane); the second removes pixels whose visible surface changes for any other
/// reason. 1 for a static pixel, 0 otherwise. Throws svogi::Error for no frames or frames of
/// different sizes.
std::vector<std::uint8_t> staticGeometryMask(std::span<const MotionFrameGeometry> frames,
                                             double tolerance);

/// Distance from `p` to the triangle (a, b, c) (a degenerate triangle: to its segments).
double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c);

}  // namespace svogi
