#include "core/io/load_texture.hpp"

#include "core/error.hpp"
#include "core/io/image_codecs.hpp"
#include "core/io/load_common.hpp"
#include "core/io/text_reader.hpp"
#include "core/printable_text.hpp"
#include "core/stderr_capture.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>

namespace svogi {

namespace {

// Textures above this many pixels (16k x 16k) are refused rather than allocated.
constexpr size_t kMaxTexturePixels = size_t{1} << 28;

uint8_t to8Bit(const uint8_t* pixels, size_t index, int bits) {
    if (bits == 8)
        return pixels[index];
    uint16_t v = 0;
    std::memcpy(&v, pixels + 2 * index, 2);
    return static_cast<uint8_t>((uint32_t{v} * 255u + 32767u) / 65535u);
}

}  // namespace

std::vector<uint8_t> convertToRgba8(const uint8_t* pixels, int width, int height, int channels,
                                    int bitsPerChannel) {
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4 ||
        (bitsPerChannel != 8 && bitsPerChannel != 16))
        return {};
    const size_t count = static_cast<size_t>(width) * static_cast<size_t>(height);
    if (count > kMaxTexturePixels)
        return {};
    std::vector<uint8_t> rgba(count * 4);
    const size_t nc = static_cast<size_t>(channels);
    for (size_t p = 0; p < count; ++p) {
        uint8_t* out = &rgba[4 * p];
        const size_t in = p * nc;
        if (channels <= 2) {
            out[0] = out[1] = out[2] = to8Bit(pixels, in, bitsPerChannel);
            out[3] = channels == 2 ? to8Bit(pixels, in + 1, bitsPerChannel) : uint8_t{255};
        } else {
            for (size_t c = 0; c < 3; ++c)
                out[c] = to8Bit(pixels, in + c, bitsPerChannel);
            out[3] = channels == 4 ? to8Bit(pixels, in + 3, bitsPerChannel) : uint8_t{255};
        }
    }
    return rgba;
}

Texture loadTextureFile(const std::filesystem::path& path) {
    const FileLoc loc{path.string()};
    if (const auto why = whyNotAnInputFile(path))
        throw Error(loc, "texture " + *why);
    const image_codecs::Api& codecs = imageCodecs();  // loaded before stderr is captured
    // libpng prints its own errors and warnings; OpenImageIO reports the errors again, so the
    // printed text is dropped on failure and becomes one warning on success.
    StderrCapture libraryOutput;
    image_codecs::Decoded<uint8_t> decoded;
    std::string why;
    switch (codecs.read8(path.string(), kMaxTexturePixels, decoded, why)) {
        case image_codecs::Status::Ok:
            break;
        case image_codecs::Status::BadSize:
            throw Error(loc, fmt::format("texture has an unsupported size {}x{} with {} channels",
                                         decoded.width, decoded.height, decoded.channels));
        case image_codecs::Status::OpenFailed:
            throw Error(loc, fmt::format("cannot read texture: {}", printableText(why, 240)));
        default:
            throw Error(loc, fmt::format("cannot decode texture: {}", printableText(why, 240)));
    }
    if (const std::string printed = libraryOutput.text(); !printed.empty())
        spdlog::warn("{}: {}", loc.path,
                     printableText(trimBlanks(printed.substr(0, printed.find('\n'))), 240));
    Texture texture;
    texture.name = path.filename().string();
    texture.source = path;
    texture.width = decoded.width;
    texture.height = decoded.height;
    texture.rgba8 =
        convertToRgba8(decoded.pixels.data(), decoded.width, decoded.height, decoded.channels, 8);
    return texture;
}

}  // namespace svogi
