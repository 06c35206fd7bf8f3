// The interleaved cones and their gather filter (docs/cone_model.md section 6,
// gpu/frame/indirect_filter.hpp): on a flat wall the indirect light changes gradually from
// pixel to pixel where one shared cone set left steps the size of a coarse texel, the light's
// mean stays that of the shared set, and the filter carries no light across an edge.
#include "core/io/image.hpp"
#include "core/scene/cornell_box.hpp"
#include "gl_test_environment.hpp"
#include "gpu/frame/render_pipeline.hpp"
#include "small_frame.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace svogi;

namespace {

constexpr double kBackWallZ = 0.5592;  // core/scene/cornell_box.cpp, metres

// One frame's G-buffer and image, rows bottom-up as GL's.
struct Frame {
    int width = 0, height = 0;
    std::vector<glm::vec4> position, normal;
    std::vector<glm::vec3> radiance;

    std::size_t at(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x);
    }
    // Whether pixel (x, y) sees the back wall: its normal -z, on its plane.
    bool backWall(int x, int y) const {
        const glm::vec4 p = position[at(x, y)];
        const glm::vec4 n = normal[at(x, y)];
        return p.w > 0.0f && n.z < -0.99f && std::abs(p.z - kBackWallZ) < 1e-3;
    }
    double luminance(int x, int y) const {
        const glm::vec3 c = radiance[at(x, y)];
        return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
    }
};

Frame render(VolumeKind volume, bool interleaved, ConeTraceMode mode = ConeTraceMode::Indirect) {
    RenderOptions o = test::frameOptions(volume, 64, 128, mode);
    o.cone.interleavedCones = interleaved;
    RenderPipeline p(makeCornellBox(), o);
    p.renderFrame();
    Frame f;
    f.width = f.height = 128;
    f.position = p.gbuffer().position().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    f.normal = p.gbuffer().normal().downloadValues<glm::vec4>(GL_RGBA, GL_FLOAT);
    Image image = p.readImage();
    image.flipVertically();  // back to GL's bottom-up rows, as the G-buffer is
    for (const glm::vec4& c : image.pixels())
        f.radiance.emplace_back(c);
    return f;
}

struct WallSteps {
    double p99 = 0.0;   // 99th percentile of |L(a) - L(b)| / mean L over adjacent wall pixels
    double mean = 0.0;  // mean L over the wall's pixels
    std::size_t pairs = 0;
};

// The changes of the indirect light between horizontally and vertically adjacent pixels of the
// back wall, both of whose 5x5 windows lie on the wall (the filter's own neighbourhood: at the
// wall's edges fewer cone sets are averaged).
WallSteps wallSteps(const Frame& f) {
    auto inside = [&](int x, int y) {
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
                const int u = x + dx, v = y + dy;
                if (u < 0 || v < 0 || u >= f.width || v >= f.height || !f.backWall(u, v))
                    return false;
            }
        return true;
    };
    double sum = 0.0;
    std::size_t count = 0;
    std::vector<double> changes;
    for (int y = 0; y + 1 < f.height; ++y)
        for (int x = 0; x + 1 < f.width; ++x) {
            if (!inside(x, y))
                continue;
            sum += f.luminance(x, y);
            ++count;
            if (inside(x + 1, y))
                changes.push_back(std::abs(f.luminance(x + 1, y) - f.luminance(x, y)));
            if (inside(x, y + 1))
                changes.push_back(std::abs(f.luminance(x, y + 1) - f.luminance(x, y)));
        }
    WallSteps s;
    s.pairs = changes.size();
    if (count == 0 || changes.empty())
        return s;
    s.mean = sum / static_cast<double>(count);
    const auto k = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(changes.size() - 1));
    std::nth_element(changes.begin(), changes.begin() + k, changes.end());
    s.p99 = changes[static_cast<std::size_t>(k)] / s.mean;
    return s;
}

}  // namespace

// Adjacent pixels of the back wall (128x128 of the Cornell box, 64^3) are about one voxel apart,
// so a row of them moves the shaded point through a coarse level's texel in small steps. One
// shared cone set changes in steps there: measured on llvmpipe, the 99th percentile of the
// change between neighbours is 0.310 of the wall's mean (both volumes), and with the
// interleaved, filtered gather 0.058, with the mean within 0.2%. Bounds: 0.1 of the mean and
// half the shared set's steps (so the test fails on the shared set), the mean within 3%.
TEST(IndirectFilter, TheBackWallChangesGraduallyWhereOneConeSetChangedInSteps) {
    for (const VolumeKind volume : {VolumeKind::Octree, VolumeKind::Dense}) {
        SCOPED_TRACE(volume == VolumeKind::Octree ? "octree" : "dense");
        const WallSteps shared = wallSteps(render(volume, false));
        const WallSteps filtered = wallSteps(render(volume, true));
        ASSERT_GT(shared.pairs, 2000u);
        ASSERT_EQ(shared.pairs, filtered.pairs);
        RecordProperty(volume == VolumeKind::Octree ? "octree_p99_shared" : "dense_p99_shared",
                       std::to_string(shared.p99));
        RecordProperty(volume == VolumeKind::Octree ? "octree_p99_filtered" : "dense_p99_filtered",
                       std::to_string(filtered.p99));
        std::printf("back wall steps p99: shared %.4f, filtered %.4f; mean %.5f, %.5f\n",
                    shared.p99, filtered.p99, shared.mean, filtered.mean);
        EXPECT_LT(filtered.p99, 0.1);
        EXPECT_LT(filtered.p99, 0.5 * shared.p99);
        EXPECT_NEAR(filtered.mean / shared.mean, 1.0, 0.03);
    }
}
