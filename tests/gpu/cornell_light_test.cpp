// The Cornell box's ceiling light is modelled once (core/scene/cornell_box.hpp): a spot whose
// intensity L A cos(angle) is the diffuse quad's, and a quad the camera sees but whose voxels
// carry no emission. Checked against a numerical integral over the quad emitter itself (direct
// light on the floor) and against the box without the quad's emission (indirect light).
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "small_frame.hpp"
#include "surface_pixels.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

using namespace svogi;

namespace {

constexpr double kPi = glm::pi<double>();

using test::SurfacePixel;
using test::surfacePixels;

const Mesh& lightQuad(const Scene& s) {
    const auto it = std::find_if(s.meshes.begin(), s.meshes.end(),
                                 [](const Mesh& m) { return m.name == "light"; });
    EXPECT_NE(it, s.meshes.end());
    return *it;
}

// Irradiance at `p` (normal +y) from the quad emitter of unit radiance facing down:
// E = integral of cos(receiver) cos(emitter) / r^2 over the quad, midpoint rule on a 128 x 128
// grid (the quad is 13 x 10.5 cm, at least 0.2 m from every floor point: error below 1e-5).
double quadIrradiance(const Bounds3f& quad, const glm::dvec3& p) {
    constexpr int kSteps = 128;
    const glm::dvec3 lo(quad.min), hi(quad.max);
    const double dx = (hi.x - lo.x) / kSteps, dz = (hi.z - lo.z) / kSteps;
    double e = 0.0;
    for (int i = 0; i < kSteps; ++i)
        for (int k = 0; k < kSteps; ++k) {
            const glm::dvec3 q(lo.x + (i + 0.5) * dx, lo.y, lo.z + (k + 0.5) * dz);
            const glm::dvec3 v = q - p;
            const double r2 = glm::dot(v, v);
            const double cosBoth = (v.y / std::sqrt(r2)) * (v.y / std::sqrt(r2));
            e += cosBoth / r2 * dx * dz;
        }
    return e;
}

RenderOptions options(ConeTraceMode mode, VolumeKind volume) {
    return test::frameOptions(volume, 64, 96, mode);
}

}  // namespace

// Unshadowed direct light (phong view) on the floor of the box without blocks, where every
// point sees the whole quad, against the quad emitter's own irradiance. The spot stands at the
// quad's centre, so what remains is the error of a point source for a 13 x 10.5 cm quad seen
// from 0.55 m: a point is brighter than the extended emitter by about A / (pi d^2), 1.4% right
// below it (a disc's E = pi L a^2 / (d^2 + a^2) against pi L a^2 / d^2). Measured on llvmpipe:
// at most 1.9% per pixel and channel, 1.1% on the floor's total. Bounds 2.5% and 1.5%; the
// earlier model (falloff cos^2 and 1 cm lower) was 18% too dark at the floor's corners.
TEST(CornellLight, DirectLightMatchesTheDiffuseQuadEmitter) {
    const Scene box = makeCornellBox(CornellBoxOptions{.blocks = false, .inserts = {}});
    const Mesh& quad = lightQuad(box);
    const Material& light = box.materials[quad.material];
    ASSERT_TRUE(light.isLightSurface);
    const Material& white = box.materials[box.meshes[0].material];
    ASSERT_EQ(box.meshes[0].name, "floor");

    RenderPipeline p(box, options(ConeTraceMode::Phong, VolumeKind::Dense));
    p.renderFrame();
    double worst = 0.0, sumSvogi = 0.0, sumReference = 0.0;
    std::size_t floorPixels = 0;
    for (const SurfacePixel& px : surfacePixels(p)) {
        if (px.normal.y < 0.99f || px.position.y > 0.01f)
            continue;
        ++floorPixels;
        const double e = quadIrradiance(quad.bounds(), glm::dvec3(px.position));
        for (int c = 0; c < 3; ++c) {
            const double want = white.baseColorFactor[c] / kPi * light.emission()[c] * e;
            worst = std::max(worst, std::abs(px.radiance[c] / want - 1.0));
            sumSvogi += px.radiance[c];
            sumReference += want;
        }
    }
    ASSERT_GT(floorPixels, 1000u);
    RecordProperty("worst_relative_error", std::to_string(worst));
    EXPECT_LT(worst, 0.025);
    EXPECT_NEAR(sumSvogi / sumReference, 1.0, 0.015);
}

// The quad's voxels carry no emission: the indirect term of the box equals that of the same box
// with the quad's emission removed: bit for bit through the dense volume. Through the octree
// the tiles and bricks are placed by atomic counters, so with several llvmpipe threads their
// places in the pools change from run to run and trilinear weights round differently: on
// llvmpipe with 2 to 16 threads the two frames differ by at most 1.8e-4 in a pixel (of a
// brightest pixel of 1.03) and 1.3e-6 on average (of a mean of 0.031); with one thread they are
// equal. Bounds 1e-3 of the brightest pixel and 1e-4 of the mean. Counting the quad twice had
// doubled the term. The camera still sees the quad emit.
TEST(CornellLight, IndirectTermHoldsNoLightEmission) {
    const Scene box = makeCornellBox();
    Scene dark = box;
    Material& quadMaterial = dark.materials[lightQuad(dark).material];
    quadMaterial.emissiveFactor = glm::vec3(0.0f);
    quadMaterial.isLightSurface = false;
    for (const VolumeKind volume : {VolumeKind::Dense, VolumeKind::Octree}) {
        SCOPED_TRACE(volume == VolumeKind::Dense ? "dense" : "octree");
        RenderPipeline a(box, options(ConeTraceMode::Indirect, volume));
        a.renderFrame();
        RenderPipeline b(dark, options(ConeTraceMode::Indirect, volume));
        b.renderFrame();
        const Image ia = a.readImage(), ib = b.readImage();
        double mean = 0.0;
        for (const glm::vec4& px : ia.pixels())
            mean += px.x;
        EXPECT_GT(mean / static_cast<double>(ia.pixels().size()), 0.005) << "no indirect light";
        float largest = 0.0f, brightest = 0.0f;
        double meanDifference = 0.0;
        for (std::size_t i = 0; i < ia.pixels().size(); ++i) {
            const float d = glm::length(ia.pixels()[i] - ib.pixels()[i]);
            largest = std::max(largest, d);
            brightest = std::max(brightest, glm::length(ia.pixels()[i]));
            meanDifference += d;
        }
        meanDifference /= static_cast<double>(ia.pixels().size());
        if (volume == VolumeKind::Dense) {
            EXPECT_TRUE(ia.pixels() == ib.pixels()) << "largest difference " << largest;
        } else {
            EXPECT_LT(largest, 1e-3f * brightest);
            EXPECT_LT(meanDifference, 1e-4 * mean / static_cast<double>(ia.pixels().size()));
        }
    }

    RenderPipeline gi(box, options(ConeTraceMode::Gi, VolumeKind::Dense));
    gi.renderFrame();
    const glm::vec3 radiance = box.materials[lightQuad(box).material].emission();
    const Bounds3f quad = lightQuad(box).bounds();
    std::size_t quadPixels = 0;
    for (const SurfacePixel& px : surfacePixels(gi)) {
        const glm::vec3 q = px.position;
        if (q.y < quad.max.y - 1e-4f || px.normal.y > -0.99f || q.x < quad.min.x ||
            q.x > quad.max.x || q.z < quad.min.z || q.z > quad.max.z)
            continue;
        ++quadPixels;
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(px.radiance[c], 0.999f * radiance[c]);
            EXPECT_LE(px.radiance[c], 1.1f * radiance[c]);
        }
    }
    EXPECT_GT(quadPixels, 4u);
}
