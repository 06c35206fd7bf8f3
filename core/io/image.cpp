#include "core/io/image.hpp"

#include "core/error.hpp"
#include "core/io/image_codecs.hpp"
#include "core/output_files.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace svogi {

Image::Image(int width, int height, const glm::vec4& fill) : m_width(width), m_height(height) {
    SVOGI_CHECK(width > 0 && height > 0, "image size {}x{} is not positive", width, height);
    m_pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height), fill);
}

void Image::flipVertically() {
    for (int y = 0; y < m_height / 2; ++y)
        std::swap_ranges(
            m_pixels.begin() + static_cast<std::ptrdiff_t>(index(0, y)),
            m_pixels.begin() + static_cast<std::ptrdiff_t>(index(0, y + 1)),
            m_pixels.begin() + static_cast<std::ptrdiff_t>(index(0, m_height - 1 - y)));
}

bool Image::isFinite() const {
    return std::all_of(m_pixels.begin(), m_pixels.end(), [](const glm::vec4& p) {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
    });
}

float linearToSrgb(float linear) {
    if (!(linear > 0.0f))
        return 0.0f;  // also maps NaN to 0 rather than to an undefined byte
    const float c = std::min(linear, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
    if (!(encoded > 0.0f))
        return 0.0f;
    const float c = std::min(encoded, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return ext;
}

}  // namespace

Image readImage(const std::filesystem::path& path) {
    const image_codecs::Decoded<float> decoded = decodeFloatImage(path);
    const int width = decoded.width, height = decoded.height, channels = decoded.channels;
    const std::vector<float>& raw = decoded.pixels;
    const bool srgb = decoded.srgb;
    Image image(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float* src = &raw[(static_cast<size_t>(y) * static_cast<size_t>(width) +
                                     static_cast<size_t>(x)) *
                                    static_cast<size_t>(channels)];
            glm::vec4& dst = image.at(x, y);
            const int colour = channels >= 3 ? 3 : 1;  // grey images fill r, g and b
            for (int c = 0; c < 3; ++c) {
                const float v = src[colour == 3 ? c : 0];
                dst[c] = srgb ? srgbToLinear(v) : v;
            }
            if (channels == 4 || channels == 2)
                dst.w = src[channels - 1];
        }
    return image;
}

namespace {

// stb's PNG writer hands its bytes to this callback, in one or more pieces.
void appendBytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
}

}  // namespace

std::string encodeImage(const std::filesystem::path& path, const Image& image) {
    const FileLoc loc{path.string()};
    SVOGI_CHECK(!image.isEmpty(), "cannot write an empty image to {}", path.string());
    const std::string ext = lowerExtension(path);
    if (ext != ".exr" && ext != ".png")
        throw Error(loc, fmt::format("unknown image extension '{}' (expected .exr or .png)", ext));
    const int w = image.width(), h = image.height();
    if (ext == ".png") {
        std::vector<uint8_t> encoded(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
        for (size_t i = 0; i < image.pixels().size(); ++i) {
            const glm::vec4& p = image.pixels()[i];
            for (int c = 0; c < 3; ++c)
                encoded[i * 4 + static_cast<size_t>(c)] =
                    static_cast<uint8_t>(std::lround(linearToSrgb(p[c]) * 255.0f));
            encoded[i * 4 + 3] = static_cast<uint8_t>(
                std::lround(std::clamp(p.w > 0.0f ? p.w : 0.0f, 0.0f, 1.0f) * 255.0f));
        }
        return encodePng8(path, w, h, 4, encoded);
    }
    std::string bytes, why;
    if (imageCodecs().encodeExr(w, h, {"R", "G", "B", "A"}, image.data(), bytes, why) !=
        image_codecs::Status::Ok)
        throw Error(loc, why);
    return bytes;
}

std::string encodePng8(const std::filesystem::path& path, int width, int height, int channels,
                       const std::vector<uint8_t>& bytes) {
    SVOGI_CHECK(width > 0 && height > 0 && channels >= 1 && channels <= 4 &&
                    bytes.size() == static_cast<size_t>(width) * static_cast<size_t>(height) *
                                        static_cast<size_t>(channels),
                "{}: {} bytes for a {}x{} image of {} channels", path.string(), bytes.size(), width,
                height, channels);
    // Encoded in memory, and written by the caller with every write checked.
    std::string encoded;
    if (stbi_write_png_to_func(&appendBytes, &encoded, width, height, channels, bytes.data(),
                               width * channels) == 0)
        throw Error(FileLoc{path.string()}, "cannot encode PNG");
    return encoded;
}

void writeImage(const std::filesystem::path& path, const Image& image) {
    writeFileAtomically(path, encodeImage(path, image));
}

void writePng8(const std::filesystem::path& path, int width, int height, int channels,
               const std::vector<uint8_t>& bytes) {
    writeFileAtomically(path, encodePng8(path, width, height, channels, bytes));
}

}  // namespace svogi
