#pragma once
// Input text quoted in a message: a loader's error or warning that echoes what the file says
// (a keyword, a token, a name) must not print a binary file's control bytes or broken UTF-8
// to the user's terminal, nor a line of megabytes.

#include <cstddef>
#include <string>
#include <string_view>

namespace svogi {

/// `text` as it may appear in a message: control bytes (below 0x20, and 0x7f) and bytes that
/// are not part of valid UTF-8 become "\xNN", valid UTF-8 is kept, and past `maxBytes` bytes of
/// input the rest is elided as "...".
std::string printableText(std::string_view text, size_t maxBytes = 80);

}  // namespace svogi
