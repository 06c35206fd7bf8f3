#include "core/io/gltf_topology.hpp"

#include <fmt/format.h>

namespace svogi {

namespace {

constexpr int kTriangles = 4;
constexpr int kTriangleStrip = 5;
constexpr int kTriangleFan = 6;

void addUnlessRepeated(std::vector<uint32_t>& out, uint32_t a, uint32_t b, uint32_t c) {
    if (a == b || b == c || a == c)
        return;
    out.insert(out.end(), {a, b, c});
}

}  // namespace

bool isTriangleMode(int mode) {
    return mode == kTriangles || mode == kTriangleStrip || mode == kTriangleFan;
}

std::string gltfModeName(int mode) {
    static const char* const kNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                         "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    if (mode >= 0 && mode < 7)
        return kNames[mode];
    return fmt::format("unknown mode {}", mode);
}

std::vector<uint32_t> triangleListIndices(int mode, const std::vector<uint32_t>& v) {
    if (mode == kTriangles)
        return v;
    std::vector<uint32_t> out;
    if (v.size() < 3 || !isTriangleMode(mode))
        return out;
    const size_t triangles = v.size() - 2;
    out.reserve(3 * triangles);
    for (size_t i = 0; i < triangles; ++i) {
        if (mode == kTriangleStrip)
            addUnlessRepeated(out, v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]);
        else
            addUnlessRepeated(out, v[i + 1], v[i + 2], v[0]);
    }
    return out;
}

}  // namespace svogi
