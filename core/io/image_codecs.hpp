#pragma once
// The OpenImageIO codecs, loaded on first use: libsvogi_image_codecs is opened with dlopen the
// first time svogi reads an image or writes an EXR, so that a command that does neither does
// not bind OpenImageIO's ~240 libraries (0.27 s of every start-up). Output PNGs are encoded by
// stb (core/io/image.cpp) and never load the module.

#include "core/io/image_codecs/image_codecs_api.hpp"

#include <filesystem>

namespace svogi {

/// The module's table, loaded once (thread-safe). Looked up beside libsvogi_core first (an
/// installed tree), then at the path it was built to. Throws svogi::Error naming the file and
/// dlopen's reason when it cannot be loaded or is of another API version.
const image_codecs::Api& imageCodecs();

/// Every channel of an image file as floats, with the channels' names. Throws svogi::Error
/// naming the file when it is missing, cannot be read or decoded, or has no pixels.
image_codecs::Decoded<float> decodeFloatImage(const std::filesystem::path& path);

}  // namespace svogi
