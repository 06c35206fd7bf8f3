#include "core/image.hpp"

#include "core/error.hpp"
#include "core/output_files.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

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

// Whether the file's colour channels are sRGB-encoded (8-bit formats) or linear (EXR, HDR).
bool isSrgbEncoded(const OIIO::ImageSpec& spec) {
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    if (!space.empty())
        return space == "sRGB" || space == "srgb_rec709_scene";
    return spec.format == OIIO::TypeDesc::UINT8 || spec.format == OIIO::TypeDesc::UINT16;
}

}  // namespace

Image readImage(const std::filesystem::path& path) {
    const FileLoc loc{path.string()};
    if (!std::filesystem::exists(path))
        throw Error(loc, "image file not found");
    auto input = OIIO::ImageInput::open(path.string());
    if (!input)
        throw Error(loc, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(loc, fmt::format("image has no pixels ({}x{}x{})", spec.width, spec.height,
                                     spec.nchannels));
    const int channels = spec.nchannels;
    std::vector<float> raw(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                           static_cast<size_t>(channels));
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data()))
        throw Error(loc, "cannot decode image: " + input->geterror());
    const bool srgb = isSrgbEncoded(spec);
    Image image(spec.width, spec.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* src = &raw[(static_cast<size_t>(y) * static_cast<size_t>(spec.width) +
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

// The file's bytes as OpenImageIO encodes them, in memory: the caller writes them to disk with
// every write checked (OpenImageIO's PNG writer does not report a full disk).
std::string encodeInMemory(const FileLoc& loc, const std::string& ext, const OIIO::ImageSpec& spec,
                           OIIO::TypeDesc type, const void* pixels) {
    const std::string name = "image" + ext;  // the format comes from the extension
    auto output = OIIO::ImageOutput::create(name);
    if (!output)
        throw Error(loc, "cannot create image writer: " + OIIO::geterror());
    if (!output->supports("ioproxy"))
        throw Error(loc, fmt::format("this OpenImageIO cannot encode {} in memory", ext));
    OIIO::Filesystem::IOVecOutput memory;
    if (!output->set_ioproxy(&memory) || !output->open(name, spec) ||
        !output->write_image(type, pixels))
        throw Error(loc, "cannot encode image: " + output->geterror());
    if (!output->close())
        throw Error(loc, "cannot finish image: " + output->geterror());
    const std::vector<unsigned char>& bytes = memory.buffer();
    return std::string(bytes.begin(), bytes.end());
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
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("compression", "zip");
    return encodeInMemory(loc, ext, spec, OIIO::TypeDesc::FLOAT, image.data());
}

std::string encodePng8(const std::filesystem::path& path, int width, int height, int channels,
                       const std::vector<uint8_t>& bytes) {
    SVOGI_CHECK(width > 0 && height > 0 && channels >= 1 && channels <= 4 &&
                    bytes.size() == static_cast<size_t>(width) * static_cast<size_t>(height) *
                                        static_cast<size_t>(channels),
                "{}: {} bytes for a {}x{} image of {} channels", path.string(), bytes.size(), width,
                height, channels);
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    return encodeInMemory(FileLoc{path.string()}, ".png", spec, OIIO::TypeDesc::UINT8,
                          bytes.data());
}

void writeImage(const std::filesystem::path& path, const Image& image) {
    writeFileAtomically(path, encodeImage(path, image));
}

void writePng8(const std::filesystem::path& path, int width, int height, int channels,
               const std::vector<uint8_t>& bytes) {
    writeFileAtomically(path, encodePng8(path, width, height, channels, bytes));
}

}  // namespace svogi
