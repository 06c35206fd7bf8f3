// loadTextureFile on a corrupt PNG: one svogi::Error naming the file, and nothing printed by
// the libraries underneath (libpng wrote "libpng error: ..." to stderr itself, so the user saw
// two error lines; found by the command-level fuzz, scripts/fuzz_cli.py).

#include "core/io/load_texture.hpp"
#include "core/error.hpp"
#include "loader_test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace svogi {
namespace {

// tests/fuzz/seeds/png/rgba_2x2.png with the first row's filter byte (inside the deflate
// stream) flipped: libpng reports "bad adaptive filter value".
const unsigned char kBadFilterPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72,
    0xb6, 0x0d, 0x24, 0x00, 0x00, 0x00, 0x12, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xff,
    0xcf, 0xc0, 0xf0, 0x1f, 0x08, 0x1b, 0x18, 0x60, 0x0c, 0x00, 0x40, 0x57, 0x06, 0xfb, 0xac,
    0x0e, 0x17, 0x5a, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

TEST(LoadTexture, CorruptPngIsOneErrorAndNothingOnStderr) {
    test::TempDir dir;
    const auto path = dir.write(
        "bad.png",
        std::string_view(reinterpret_cast<const char*>(kBadFilterPng), sizeof(kBadFilterPng)));
    testing::internal::CaptureStderr();
    std::string what;
    try {
        loadTextureFile(path);
    } catch (const Error& e) {
        what = e.what();
    }
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_NE(what.find(path.string() + ": cannot decode texture"), std::string::npos) << what;
    EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace svogi
