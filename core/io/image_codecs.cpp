#include "core/io/image_codecs.hpp"

#include "core/error.hpp"
#include "core/library_location.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace svogi {
namespace {

constexpr const char* kModuleFile = "libsvogi_image_codecs.so";

const image_codecs::Api& loadModule() {
    std::vector<std::filesystem::path> candidates;
    // Beside libsvogi_core first: an installed tree's own module.
    if (const std::filesystem::path beside =
            folderOfCodeAt(reinterpret_cast<const void*>(&imageCodecs));
        !beside.empty())
        candidates.push_back(beside / kModuleFile);
    candidates.emplace_back(SVOGI_IMAGE_CODECS_BUILT_PATH);
    std::string reasons;
    for (const std::filesystem::path& path : candidates) {
        std::error_code ignored;
        if (!std::filesystem::exists(path, ignored))
            continue;
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            reasons += fmt::format(" {}: {};", path.string(), dlerror());
            continue;
        }
        using Entry = const image_codecs::Api* (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(handle, "svogi_image_codecs_api"));
        const image_codecs::Api* api = entry != nullptr ? entry() : nullptr;
        if (api == nullptr || api->version != image_codecs::kApiVersion)
            throw Error(FileLoc{path.string()},
                        fmt::format("image-codec module is not of API version {} (a stale "
                                    "build?): rebuild svogi",
                                    image_codecs::kApiVersion));
        return *api;  // the handle stays open for the life of the process
    }
    throw Error(FileLoc{candidates.front().string()},
                fmt::format("cannot load the image-codec module (OpenImageIO), needed to read "
                            "images and write EXR:{}",
                            reasons.empty() ? " not found; rebuild or reinstall svogi" : reasons));
}

}  // namespace

const image_codecs::Api& imageCodecs() {
    static std::once_flag once;
    static const image_codecs::Api* api = nullptr;
    std::call_once(once, [] { api = &loadModule(); });
    return *api;
}

image_codecs::Decoded<float> decodeFloatImage(const std::filesystem::path& path) {
    const FileLoc loc{path.string()};
    if (!std::filesystem::exists(path))
        throw Error(loc, "image file not found");
    image_codecs::Decoded<float> decoded;
    std::string why;
    switch (imageCodecs().readFloat(path.string(), UINT64_MAX, decoded, why)) {
        case image_codecs::Status::Ok:
            return decoded;
        case image_codecs::Status::BadSize:
            throw Error(loc, fmt::format("image has no pixels ({}x{}x{})", decoded.width,
                                         decoded.height, decoded.channels));
        case image_codecs::Status::OpenFailed:
            throw Error(loc, "cannot read image: " + why);
        default:
            throw Error(loc, "cannot decode image: " + why);
    }
}

}  // namespace svogi
