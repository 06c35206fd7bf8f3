#include "core/io/image_channels.hpp"

#include "core/error.hpp"
#include "core/io/image_codecs.hpp"

#include <algorithm>

namespace svogi {

void ImageChannels::add(const Image& image, const std::string& prefix,
                        const std::vector<std::string>& channelNames) {
    SVOGI_CHECK(!channelNames.empty() && channelNames.size() <= 4,
                "a layer takes 1 to 4 channels of an RGBA image, not {}", channelNames.size());
    if (names.empty()) {
        width = image.width();
        height = image.height();
    }
    SVOGI_CHECK(image.width() == width && image.height() == height,
                "layer '{}' is {}x{}, the others {}x{}", prefix, image.width(), image.height(),
                width, height);
    const std::size_t before = names.size(), after = before + channelNames.size();
    for (const std::string& c : channelNames)
        names.push_back(prefix.empty() ? c : prefix + "." + c);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> merged(pixels * after);
    const float* rgba = image.data();
    for (std::size_t p = 0; p < pixels; ++p) {
        std::copy_n(values.data() + p * before, before, merged.data() + p * after);
        std::copy_n(rgba + p * 4, channelNames.size(), merged.data() + p * after + before);
    }
    values = std::move(merged);
}

void ImageChannels::append(const ImageChannels& other) {
    if (names.empty()) {
        *this = other;
        return;
    }
    SVOGI_CHECK(other.width == width && other.height == height,
                "channels of {}x{} appended to {}x{}", other.width, other.height, width, height);
    const std::size_t a = names.size(), b = other.names.size();
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> merged(pixels * (a + b));
    for (std::size_t p = 0; p < pixels; ++p) {
        std::copy_n(values.data() + p * a, a, merged.data() + p * (a + b));
        std::copy_n(other.values.data() + p * b, b, merged.data() + p * (a + b) + a);
    }
    names.insert(names.end(), other.names.begin(), other.names.end());
    values = std::move(merged);
}

std::size_t ImageChannels::index(const std::string& name) const {
    const auto found = std::find(names.begin(), names.end(), name);
    SVOGI_CHECK(found != names.end(), "the image has no channel '{}'", name);
    return static_cast<std::size_t>(found - names.begin());
}

std::vector<float> ImageChannels::channel(const std::string& name) const {
    const std::size_t c = index(name), n = names.size();
    std::vector<float> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t p = 0; p < out.size(); ++p)
        out[p] = values[p * n + c];
    return out;
}

std::string encodeExrChannels(const std::filesystem::path& path, const ImageChannels& image) {
    SVOGI_CHECK(!image.names.empty() && image.width > 0 && image.height > 0,
                "{}: no channels to write", path.string());
    std::string bytes, why;
    if (imageCodecs().encodeExr(image.width, image.height, image.names, image.values.data(), bytes,
                                why) != image_codecs::Status::Ok)
        throw Error(FileLoc{path.string()}, why);
    return bytes;
}

ImageChannels readExrChannels(const std::filesystem::path& path) {
    image_codecs::Decoded<float> decoded = decodeFloatImage(path);
    ImageChannels out;
    out.width = decoded.width;
    out.height = decoded.height;
    out.names = std::move(decoded.channelNames);
    out.values = std::move(decoded.pixels);
    return out;
}

}  // namespace svogi
