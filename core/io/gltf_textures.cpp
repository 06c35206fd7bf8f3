#include "core/io/gltf_textures.hpp"

#include "core/io/load_gltf_model.hpp"
#include "core/io/load_texture.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <limits>
#include <string_view>

namespace svogi {

namespace {

// "image/ktx2" from "data:image/ktx2;base64,...", or "" when the URI names no type.
std::string_view dataUriMediaType(std::string_view uri) {
    uri.remove_prefix(5);  // "data:"
    return uri.substr(0, std::min(uri.find(';'), uri.find(',')));
}

}  // namespace

int GltfTextureDecoder::textureFor(int gltfTexture) {
    const auto cached = m_indices.find(gltfTexture);
    if (cached != m_indices.end())
        return cached->second;
    if (gltfTexture < 0 || static_cast<size_t>(gltfTexture) >= m_model.textures.size())
        m_reader.fail(fmt::format("texture {} does not exist ({} textures)", gltfTexture,
                                  m_model.textures.size()));
    const int source = m_model.textures[static_cast<size_t>(gltfTexture)].source;
    int index = -1;
    if (source < 0) {
        // Only KTX2 or WebP sources (extensions): nothing tinygltf can decode.
        spdlog::warn("{}: texture {} has no PNG or JPEG source; it is ignored", m_path.string(),
                     gltfTexture);
    } else {
        if (static_cast<size_t>(source) >= m_model.images.size())
            m_reader.fail(fmt::format("texture {}: image {} does not exist", gltfTexture, source));
        index = static_cast<int>(m_textures.size());
        m_textures.push_back(decode(gltfTexture, source));
    }
    m_indices.emplace(gltfTexture, index);
    return index;
}

Texture GltfTextureDecoder::decode(int gltfTexture, int imageIndex) const {
    const tinygltf::Image& image = m_model.images[static_cast<size_t>(imageIndex)];
    const bool isDataUri = image.uri.rfind("data:", 0) == 0;
    const bool isFile = !image.uri.empty() && !isDataUri;
    const std::string label =
        isFile ? fmt::format("image {} '{}'", imageIndex, printableText(image.uri))
               : fmt::format("image {}", imageIndex);
    // tinygltf keeps a data: URI of a type it does not know (image/ktx2, image/webp) as the
    // uri without data, as it does an external image it could not read.
    if (image.image.empty() && isDataUri)
        m_reader.fail(fmt::format(
            "texture {}: {} is a data: URI of type '{}', which svogi cannot decode (PNG and "
            "JPEG are supported)",
            gltfTexture, label, printableText(dataUriMediaType(image.uri), 60)));
    if (image.image.empty())
        m_reader.fail(fmt::format("texture {}: {} could not be loaded (file not found or empty)",
                                  gltfTexture, label));
    tinygltf::Image decoded;
    const unsigned char* pixels = image.image.data();
    if (image.as_is) {
        std::string err, warn;
        if (image.image.size() > static_cast<size_t>(std::numeric_limits<int>::max()) ||
            !tinygltf::LoadImageData(&decoded, imageIndex, &err, &warn, 0, 0, image.image.data(),
                                     static_cast<int>(image.image.size()), nullptr))
            m_reader.fail(
                fmt::format("texture {}: cannot decode {}: {}", gltfTexture, label,
                            err.empty() ? std::string("unknown format") : firstErrorLine(err)));
        pixels = decoded.image.data();
    } else {
        decoded.width = image.width;
        decoded.height = image.height;
        decoded.component = image.component;
        decoded.bits = image.bits;
    }
    Texture t;
    t.name = !image.name.empty() ? image.name
             : isFile            ? image.uri
                                 : fmt::format("image{}", imageIndex);
    if (isFile)
        t.source = m_path.parent_path() / image.uri;
    t.width = decoded.width;
    t.height = decoded.height;
    t.rgba8 =
        convertToRgba8(pixels, decoded.width, decoded.height, decoded.component, decoded.bits);
    if (t.rgba8.empty())
        m_reader.fail(fmt::format(
            "texture {}: {} has an unsupported layout ({}x{}, {} channels of {} bits)", gltfTexture,
            label, decoded.width, decoded.height, decoded.component, decoded.bits));
    return t;
}

}  // namespace svogi
