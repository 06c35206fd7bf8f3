#pragma once
// A linear float RGBA image, and reading and writing it: EXR keeps linear float values
// exactly; PNG is 8-bit sRGB-encoded (docs/architecture.md, Conventions).

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace svogi {

class Image {
  public:
    Image() = default;
    /// A width x height image filled with `fill`.
    Image(int width, int height, const glm::vec4& fill = glm::vec4(0.0f));

    int width() const { return m_width; }
    int height() const { return m_height; }
    bool isEmpty() const { return m_pixels.empty(); }
    /// Pixel (x, y), y = 0 the top row.
    glm::vec4& at(int x, int y) { return m_pixels[index(x, y)]; }
    const glm::vec4& at(int x, int y) const { return m_pixels[index(x, y)]; }
    /// Row-major RGBA floats, top row first: width * height * 4 values.
    float* data() { return &m_pixels.data()->x; }
    const float* data() const { return &m_pixels.data()->x; }
    const std::vector<glm::vec4>& pixels() const { return m_pixels; }

    /// Reverses the row order (GL reads the bottom row first).
    void flipVertically();
    /// True when no channel of any pixel is NaN or infinite.
    bool isFinite() const;

  private:
    size_t index(int x, int y) const {
        return static_cast<size_t>(y) * static_cast<size_t>(m_width) + static_cast<size_t>(x);
    }
    int m_width = 0;
    int m_height = 0;
    std::vector<glm::vec4> m_pixels;
};

/// sRGB transfer function (IEC 61966-2-1), per channel, input clamped to [0, 1].
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

/// Reads .exr (linear, float or half), .png (sRGB, decoded to linear) and whatever else
/// OpenImageIO reads. Missing alpha becomes 1. Throws svogi::Error naming the file.
Image readImage(const std::filesystem::path& path);
/// Writes by extension: .exr as 32-bit float RGBA (bit-exact round trip), .png as 8-bit
/// sRGB RGBA (alpha stored linearly). Makes missing folders; the file is written as
/// core/output_files.hpp writes outputs (a temporary renamed when complete, every write
/// checked), so a failure leaves no partial file. Throws svogi::Error naming the file.
void writeImage(const std::filesystem::path& path, const Image& image);
/// The bytes writeImage would write to `path` (the format from its extension), for a command
/// that writes several outputs together (OutputFiles).
std::string encodeImage(const std::filesystem::path& path, const Image& image);
/// Writes width * height pixels of `channels` bytes (1 grey, 3 RGB, 4 RGBA; row 0 at the top)
/// as a PNG exactly as given: colour already sRGB-encoded, alpha linear. Written as writeImage
/// writes. Throws on failure.
void writePng8(const std::filesystem::path& path, int width, int height, int channels,
               const std::vector<uint8_t>& bytes);
/// The PNG bytes writePng8 would write (`path` only names the image in errors).
std::string encodePng8(const std::filesystem::path& path, int width, int height, int channels,
                       const std::vector<uint8_t>& bytes);

}  // namespace svogi
