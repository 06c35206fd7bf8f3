#pragma once
// The glTF JSON checked before tinygltf sees it (internal to core/): tinygltf converts every
// JSON value into its own tree recursively, so a file of a few hundred kilobytes that nests
// arrays 100,000 deep (for example in `extras`) runs the stack out; and a malformed file
// would reach the user as nlohmann's "[json.exception.parse_error.101] ..." text.

#include "core/error.hpp"

#include <cstddef>
#include <string_view>

namespace svogi {

/// Deepest nesting of arrays and objects a glTF file may have. glTF itself needs about ten
/// levels (extensions and extras a few more); Debian's tinygltf 2.7 loads 12,000 nested arrays
/// on an 8 MiB stack and crashes at 15,000 (measured), so this leaves a wide margin both ways,
/// even for a thread with a 1 MiB stack.
inline constexpr size_t kMaxGltfJsonNesting = 1000;

/// Throws Error(loc, ...) when `json` is not valid JSON ("not valid JSON at byte N (line L,
/// column C): cause", with the input it quotes made printable) or nests arrays and objects
/// deeper than `maxNesting`. The check is one pass without recursion and keeps no values.
void checkGltfJson(const FileLoc& loc, std::string_view json,
                   size_t maxNesting = kMaxGltfJsonNesting);

}  // namespace svogi
