#pragma once
// Text of errors that the standard library raises, made into svogi's one plain line: the path
// first, then the cause, without the library's prefix and brackets (main's last-resort catch,
// tools/main.cpp, for a std::filesystem call that no check of svogi's caught first).

#include <filesystem>
#include <string>

namespace svogi {

/// "filesystem error: cannot create directories: Permission denied [a/b]" becomes
/// "a/b: cannot create directories: Permission denied" (both paths, "a -> b", when there are
/// two); the error code's message when the text is empty.
std::string plainFilesystemError(const std::filesystem::filesystem_error& e);

}  // namespace svogi
