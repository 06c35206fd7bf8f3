// libsvogi_image_codecs: OpenImageIO behind the table of image_codecs_api.hpp, loaded by
// svogi_core only when an image other than an output PNG is read or written.

#include "core/io/image_codecs/image_codecs_api.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <memory>

namespace svogi::image_codecs {
namespace {

// Whether the file's colour channels are sRGB-encoded (8-bit formats) or linear (EXR, HDR).
bool isSrgbEncoded(const OIIO::ImageSpec& spec) {
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    if (!space.empty())
        return space == "sRGB" || space == "srgb_rec709_scene";
    return spec.format == OIIO::TypeDesc::UINT8 || spec.format == OIIO::TypeDesc::UINT16;
}

template <typename T>
Status read(const std::string& path, uint64_t maxPixels, int maxChannels, OIIO::TypeDesc type,
            bool unassociatedAlpha, Decoded<T>& out, std::string& error) {
    OIIO::ImageSpec config;
    if (unassociatedAlpha)
        config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
    if (!input) {
        error = OIIO::geterror();
        return Status::OpenFailed;
    }
    const OIIO::ImageSpec& spec = input->spec();
    out.width = spec.width;
    out.height = spec.height;
    out.channels = std::min(spec.nchannels, maxChannels);
    out.srgb = isSrgbEncoded(spec);
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 ||
        static_cast<uint64_t>(spec.width) * static_cast<uint64_t>(spec.height) > maxPixels)
        return Status::BadSize;
    out.channelNames.assign(spec.channelnames.begin(), spec.channelnames.begin() + out.channels);
    out.pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                      static_cast<size_t>(out.channels));
    if (!input->read_image(0, 0, 0, out.channels, type, out.pixels.data())) {
        error = input->geterror();
        return Status::DecodeFailed;
    }
    return Status::Ok;
}

Status readFloat(const std::string& path, uint64_t maxPixels, Decoded<float>& out,
                 std::string& error) {
    return read(path, maxPixels, 1 << 20, OIIO::TypeDesc::FLOAT, false, out, error);
}

Status read8(const std::string& path, uint64_t maxPixels, Decoded<uint8_t>& out,
             std::string& error) {
    // Straight alpha, as glTF and the renderer expect: OpenImageIO would premultiply PNGs.
    return read(path, maxPixels, 4, OIIO::TypeDesc::UINT8, true, out, error);
}

Status encodeExr(int width, int height, const std::vector<std::string>& channels,
                 const float* pixels, std::string& bytes, std::string& error) {
    const std::string name = "image.exr";  // the format comes from the extension
    std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(name);
    if (!output) {
        error = "cannot create image writer: " + OIIO::geterror();
        return Status::EncodeFailed;
    }
    if (!output->supports("ioproxy")) {
        error = "this OpenImageIO cannot encode .exr in memory";
        return Status::EncodeFailed;
    }
    OIIO::ImageSpec spec(width, height, static_cast<int>(channels.size()), OIIO::TypeDesc::FLOAT);
    spec.channelnames = channels;
    const auto indexOf = [&](const char* channel) {
        const auto found = std::find(channels.begin(), channels.end(), channel);
        return found == channels.end() ? -1 : static_cast<int>(found - channels.begin());
    };
    spec.alpha_channel = indexOf("A");
    spec.z_channel = indexOf("Z");
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("compression", "zip");
    // Encoded in memory: the caller writes the bytes with every write checked (OpenImageIO's
    // writers do not all report a full disk).
    OIIO::Filesystem::IOVecOutput memory;
    if (!output->set_ioproxy(&memory) || !output->open(name, spec) ||
        !output->write_image(OIIO::TypeDesc::FLOAT, pixels)) {
        error = "cannot encode image: " + output->geterror();
        return Status::EncodeFailed;
    }
    if (!output->close()) {
        error = "cannot finish image: " + output->geterror();
        return Status::EncodeFailed;
    }
    const std::vector<unsigned char>& encoded = memory.buffer();
    bytes.assign(encoded.begin(), encoded.end());
    return Status::Ok;
}

const Api kApi{kApiVersion, &readFloat, &read8, &encodeExr};

}  // namespace
}  // namespace svogi::image_codecs

extern "C" __attribute__((visibility("default"))) const svogi::image_codecs::Api*
svogi_image_codecs_api() {
    return &svogi::image_codecs::kApi;
}
