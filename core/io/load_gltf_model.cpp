#include "core/io/load_gltf_model.hpp"

#include "core/error.hpp"
#include "core/io/load_gltf_json_check.hpp"
#include "core/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

namespace svogi {

std::string firstErrorLine(const std::string& text) {
    constexpr size_t kMaxLength = 240;
    std::string_view line = std::string_view(text).substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
        line.remove_suffix(1);
    return printableText(line, kMaxLength);
}

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;

uint32_t readU32(const std::string& bytes, size_t offset) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;  // GLB is little-endian, as every platform svogi builds for
}

// Checks the GLB container (glTF 2.0, 4.4) before tinygltf sees it: tinygltf 2.7 does not
// count the 8-byte BIN chunk header against the file length, so a truncated file would make
// it read past the end.
void checkGlbContainer(const FileLoc& loc, const std::string& bytes) {
    const size_t size = bytes.size();
    if (size < 20)
        throw Error(loc,
                    fmt::format("truncated .glb file: {} bytes, the header alone takes 20", size));
    const uint32_t length = readU32(bytes, 8);
    if (length > size)
        throw Error(loc, fmt::format("truncated .glb file: the header declares {} bytes but the "
                                     "file has {}",
                                     length, size));
    const uint64_t jsonEnd = 20 + uint64_t{readU32(bytes, 12)};
    if (readU32(bytes, 16) != kGlbChunkJson)
        throw Error(loc, "malformed .glb file: the first chunk is not JSON");
    if (jsonEnd > length)
        throw Error(loc, fmt::format("truncated .glb file: the JSON chunk ends at byte {} of {}",
                                     jsonEnd, length));
    if (jsonEnd < length) {
        if (jsonEnd + 8 > length)
            throw Error(loc, "truncated .glb file: the BIN chunk header is cut off");
        const uint64_t binEnd =
            jsonEnd + 8 + uint64_t{readU32(bytes, static_cast<size_t>(jsonEnd))};
        if (binEnd > length)
            throw Error(loc, fmt::format("truncated .glb file: the BIN chunk ends at byte {} of {}",
                                         binEnd, length));
    }
}

// tinygltf image callback. Images are kept encoded (only those a material's texture uses
// are decoded, later), and an image in a bufferView is checked to lie inside its buffer, which
// tinygltf 2.7 does not check before handing over the pointer.
bool keepEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int,
                      int, const unsigned char* bytes, int size, void* user) {
    const auto* model = static_cast<const tinygltf::Model*>(user);
    if (image->bufferView >= 0) {
        // tinygltf has checked that the view and its buffer exist.
        const tinygltf::BufferView& bv = model->bufferViews[static_cast<size_t>(image->bufferView)];
        const size_t bufferSize = model->buffers[static_cast<size_t>(bv.buffer)].data.size();
        if (bv.byteOffset > bufferSize || bv.byteLength > bufferSize - bv.byteOffset ||
            bv.byteLength > static_cast<size_t>(std::numeric_limits<int>::max())) {
            if (err)
                *err += fmt::format("image {}: bufferView {} is out of bounds of its buffer\n",
                                    index, image->bufferView);
            return false;
        }
    }
    if (size < 0)
        return false;
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

}  // namespace

tinygltf::Model parseGltfModel(const std::filesystem::path& path, const std::string& bytes) {
    const FileLoc loc{path.string()};
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw Error(loc, "file is too large for glTF (4 GiB or more)");
    const bool binary = bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic;
    if (!binary && path.extension() == ".glb")
        throw Error(loc, "not a binary glTF file: the 'glTF' magic is missing");

    tinygltf::Model model;
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(keepEncodedImage, &model);
    std::string err, warn;
    const std::string baseDir = path.parent_path().string();
    const auto size = static_cast<unsigned int>(bytes.size());
    bool ok = false;
    if (binary) {
        checkGlbContainer(loc, bytes);
        checkGltfJson(loc, std::string_view(bytes).substr(20, readU32(bytes, 12)));
        ok = gltf.LoadBinaryFromMemory(&model, &err, &warn,
                                       reinterpret_cast<const unsigned char*>(bytes.data()), size,
                                       baseDir);
    } else {
        checkGltfJson(loc, bytes);
        ok = gltf.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, baseDir);
    }
    // A data: URI image of a type tinygltf does not know (image/ktx2, image/webp) is taken for
    // a file name: "File not found : data:image/ktx2;base64,..." and then "Failed to load
    // external 'uri' for image[N] ...". Those two lines are left out; the texture decoder says
    // in its own words what the image is, if a texture uses it (core/io/gltf_textures.cpp).
    size_t start = 0;
    bool skipFailedLoad = false;
    while (start < warn.size()) {
        const size_t end = std::min(warn.find('\n', start), warn.size());
        const std::string_view line = std::string_view(warn).substr(start, end - start);
        start = end + 1;
        if (line.starts_with("File not found : data:")) {
            skipFailedLoad = true;
            continue;
        }
        if (std::exchange(skipFailedLoad, false) &&
            line.starts_with("Failed to load external 'uri' for image["))
            continue;
        if (!line.empty())
            spdlog::warn("{}: {}", loc.path, printableText(line, 240));
    }
    if (!ok)
        throw Error(loc, err.empty() ? std::string("cannot parse glTF") : firstErrorLine(err));
    return model;
}

}  // namespace svogi
