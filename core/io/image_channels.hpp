#pragma once
// Images of named channels, as compositing tools read EXR: "R", "G", "B", "A" for the beauty
// image, "layer.R" and so on for the others, "Z" for depth (OpenEXR's conventions). What
// `svogi render --aovs` writes (docs/usage.md#aovs), through the image-codec module.

#include "core/io/image.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace svogi {

struct ImageChannels {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;  ///< one per channel, in the file's order
    /// width * height * names.size() floats, interleaved, row 0 at the top.
    std::vector<float> values;

    /// Appends the first `count` channels of `image` (RGBA) as `prefix` + ".R", ".G", ...
    /// (`channelNames` gives the suffixes); the image must be width x height (the first one
    /// sets them).
    void add(const Image& image, const std::string& prefix,
             const std::vector<std::string>& channelNames);
    /// Appends every channel of `other` (of the same size, or this one empty).
    void append(const ImageChannels& other);
    /// The index of channel `name`; svogi::Error when there is none.
    std::size_t index(const std::string& name) const;
    /// Channel `name` as width * height floats, row 0 at the top.
    std::vector<float> channel(const std::string& name) const;
};

/// The bytes of a zip-compressed 32-bit float EXR of the channels (`path` names it in errors).
std::string encodeExrChannels(const std::filesystem::path& path, const ImageChannels& image);
/// Every channel of an EXR with its name. Throws svogi::Error naming the file.
ImageChannels readExrChannels(const std::filesystem::path& path);

}  // namespace svogi
