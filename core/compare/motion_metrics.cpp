#include "core/compare/motion_metrics.hpp"

#include "core/compare/sample_statistics.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace svogi {

double motionLuminance(const glm::vec4& rgba) {
    return 0.2126 * static_cast<double>(rgba.r) + 0.7152 * static_cast<double>(rgba.g) +
           0.0722 * static_cast<double>(rgba.b);
}

MotionMetrics measureMotion(std::span<const Image> frames, std::span<const std::uint8_t> staticMask,
                            const MotionMetricsOptions& options) {
    SVOGI_CHECK(frames.size() >= 2, "motion metric: {} frames (it needs two or more)",
                frames.size());
    const int width = frames[0].width();
    const int height = frames[0].height();
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    SVOGI_CHECK(pixels > 0, "motion metric: empty frames");
    SVOGI_CHECK(staticMask.size() == pixels, "motion metric: a mask of {} pixels for {}x{} frames",
                staticMask.size(), width, height);
    SVOGI_CHECK(options.changeThreshold >= 0.0 && std::isfinite(options.changeThreshold),
                "motion metric: change threshold {}", options.changeThreshold);

    // Luminance per frame and pixel, and the image mean over all of them.
    std::vector<std::vector<double>> luminance(frames.size());
    double sum = 0.0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const Image& image = frames[f];
        SVOGI_CHECK(image.width() == width && image.height() == height,
                    "motion metric: frame {} is {}x{}, frame 0 {}x{}", f, image.width(),
                    image.height(), width, height);
        SVOGI_CHECK(image.isFinite(), "motion metric: frame {} has a non-finite pixel", f);
        luminance[f].resize(pixels);
        for (std::size_t i = 0; i < pixels; ++i) {
            luminance[f][i] = motionLuminance(image.pixels()[i]);
            sum += luminance[f][i];
        }
    }

    MotionMetrics m;
    m.frames = static_cast<int>(frames.size());
    m.pixels = pixels;
    m.imageMean = sum / static_cast<double>(pixels * frames.size());
    if (!(m.imageMean > 0.0)) {
        // No scale to give the changes in, and no light that could change.
        m.staticPixels = static_cast<std::size_t>(
            std::count_if(staticMask.begin(), staticMask.end(), [](std::uint8_t v) { return v; }));
        m.note = "the frames are black (image mean 0)";
        return m;
    }

    const std::size_t steps = frames.size() - 1;
    const double threshold = options.changeThreshold * m.imageMean;
    std::vector<double> stepChanges;  // of the counted pixels, relative to the image mean
    for (std::size_t i = 0; i < pixels; ++i) {
        if (staticMask[i] == 0)
            continue;
        ++m.staticPixels;
        double path = 0.0;
        for (std::size_t k = 0; k < steps; ++k)
            path += std::abs(luminance[k + 1][i] - luminance[k][i]);
        if (!(path > threshold))
            continue;
        ++m.changingPixels;
        m.pathSum += path;
        m.endToEndSum += std::abs(luminance[steps][i] - luminance[0][i]);
        for (std::size_t k = 0; k < steps; ++k)
            stepChanges.push_back(std::abs(luminance[k + 1][i] - luminance[k][i]) / m.imageMean);
    }
    if (m.changingPixels == 0) {
        m.note = "no static pixel changes";
        return m;
    }
    m.maxStep = *std::max_element(stepChanges.begin(), stepChanges.end());
    m.p99Step = quantile(std::move(stepChanges), 0.99);
    if (m.endToEndSum > 0.0)
        m.pathRatio = m.pathSum / m.endToEndSum;
    else
        m.note = "the static pixels change but end where they began (no end-to-end change)";
    return m;
}

double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
    const auto segment = [&p](const glm::dvec3& s, const glm::dvec3& e) {
        const glm::dvec3 d = e - s;
        const double length2 = glm::dot(d, d);
        const double t = length2 > 0.0 ? std::clamp(glm::dot(p - s, d) / length2, 0.0, 1.0) : 0.0;
        return glm::length(p - (s + t * d));
    };
    const glm::dvec3 ab = b - a;
    const glm::dvec3 ac = c - a;
    const glm::dvec3 n = glm::cross(ab, ac);
    const double area2 = glm::dot(n, n);
    const double edges = std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(c - b, c - b)});
    if (!(area2 > 1e-24 * edges * edges))  // degenerate: a segment or a point
        return std::min({segment(a, b), segment(b, c), segment(c, a)});
    // The projection onto the plane inside the triangle: the distance to the plane; outside
    // it the nearest point lies on an edge.
    const glm::dvec3 q = p - (glm::dot(p - a, n) / area2) * n;
    const double u = glm::dot(glm::cross(b - q, c - q), n);
    const double v = glm::dot(glm::cross(c - q, a - q), n);
    const double w = glm::dot(glm::cross(a - q, b - q), n);
    if (u >= 0.0 && v >= 0.0 && w >= 0.0)
        return std::abs(glm::dot(p - a, n)) / std::sqrt(area2);
    return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

std::vector<std::uint8_t> staticGeometryMask(std::span<const MotionFrameGeometry> frames,
                                             double tolerance) {
    SVOGI_CHECK(!frames.empty(), "static geometry mask: no frames");
    SVOGI_CHECK(tolerance >= 0.0 && std::isfinite(tolerance), "static geometry mask: tolerance {}",
                tolerance);
    const std::size_t pixels = frames[0].positions.size();
    for (std::size_t f = 0; f < frames.size(); ++f) {
        SVOGI_CHECK(frames[f].positions.size() == pixels,
                    "static geometry mask: frame {} has {} pixels, frame 0 {}", f,
                    frames[f].positions.size(), pixels);
        SVOGI_CHECK(frames[f].dynamicTriangles.size() % 3 == 0,
                    "static geometry mask: frame {} has {} triangle corners", f,
                    frames[f].dynamicTriangles.size());
    }
    // Each frame's dynamic triangles' box, grown by the tolerance: most pixels are outside it.
    std::vector<glm::dvec3> boxMin(frames.size()), boxMax(frames.size());
    for (std::size_t f = 0; f < frames.size(); ++f) {
        boxMin[f] = glm::dvec3(std::numeric_limits<double>::infinity());
        boxMax[f] = -boxMin[f];
        for (const glm::vec3& corner : frames[f].dynamicTriangles) {
            boxMin[f] = glm::min(boxMin[f], glm::dvec3(corner));
            boxMax[f] = glm::max(boxMax[f], glm::dvec3(corner));
        }
        boxMin[f] -= glm::dvec3(tolerance);
        boxMax[f] += glm::dvec3(tolerance);
    }
    std::vector<std::uint8_t> mask(pixels, 0);
    for (std::size_t i = 0; i < pixels; ++i) {
        const glm::vec4& first = frames[0].positions[i];
        bool isStatic = true;
        for (std::size_t f = 0; f < frames.size() && isStatic; ++f) {
            const glm::vec4& seen = frames[f].positions[i];
            if (!(seen.w > 0.5f) || glm::length(glm::dvec3(seen) - glm::dvec3(first)) > tolerance) {
                isStatic = false;
                break;
            }
            const glm::dvec3 p(seen);
            if (glm::any(glm::lessThan(p, boxMin[f])) || glm::any(glm::greaterThan(p, boxMax[f])))
                continue;
            const std::vector<glm::vec3>& t = frames[f].dynamicTriangles;
            for (std::size_t k = 0; k + 2 < t.size(); k += 3)
                if (pointTriangleDistance(p, t[k], t[k + 1], t[k + 2]) <= tolerance) {
                    isStatic = false;
                    break;
                }
        }
        mask[i] = isStatic ? 1 : 0;
    }
    return mask;
}

}  // namespace svogi
