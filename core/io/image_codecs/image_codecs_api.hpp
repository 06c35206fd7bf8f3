#pragma once
// The table of functions that the image-codec module (libsvogi_image_codecs, OpenImageIO)
// gives svogi_core, which loads it with dlopen on the first image that needs it
// (core/io/image_codecs.hpp). Why a module: Debian's OpenImageIO pulls in about 240 shared
// libraries (OpenCV, FFmpeg, GDAL, DCMTK, ...) whose symbol binding cost every svogi command
// 0.27 s at start-up, even one that reads no image; PNG output goes through stb instead.
// Module and core are built together by one compiler, so C++ types cross the boundary.

#include <cstdint>
#include <string>
#include <vector>

namespace svogi::image_codecs {

/// Bump when the table's layout changes: core refuses a module of another version.
inline constexpr int kApiVersion = 2;

/// Pixels of one decoded image, row 0 at the top, `channels` values a pixel.
template <typename T>
struct Decoded {
    int width = 0;
    int height = 0;
    int channels = 0;
    /// Colour channels are sRGB-encoded (8- and 16-bit formats) rather than linear (EXR, HDR).
    bool srgb = false;
    std::vector<std::string> channelNames;  ///< the file's, one per channel kept
    std::vector<T> pixels;
};

/// How a call ended; for anything but Ok, `error` holds the library's text (empty for
/// BadSize, whose width, height and channels are filled in).
enum class Status { Ok, OpenFailed, BadSize, DecodeFailed, EncodeFailed };

struct Api {
    int version = kApiVersion;
    /// Decodes any format OpenImageIO reads to float, every channel, alpha as the format
    /// stores it by OpenImageIO's rules (PNG premultiplied). BadSize when a size is
    /// not positive or width * height exceeds `maxPixels` (checked before allocating).
    Status (*readFloat)(const std::string& path, uint64_t maxPixels, Decoded<float>& out,
                        std::string& error);
    /// Decodes to 8 bits a channel (at most 4 channels kept), alpha left unassociated.
    Status (*read8)(const std::string& path, uint64_t maxPixels, Decoded<uint8_t>& out,
                    std::string& error);
    /// Encodes float pixels of the named channels (interleaved, row 0 at the top) as a
    /// zip-compressed 32-bit float EXR, in memory; "A" is its alpha and "Z" its depth channel.
    Status (*encodeExr)(int width, int height, const std::vector<std::string>& channels,
                        const float* pixels, std::string& bytes, std::string& error);
};

}  // namespace svogi::image_codecs

/// The module's one exported symbol.
extern "C" const svogi::image_codecs::Api* svogi_image_codecs_api();
