#include "core/library_errors.hpp"

namespace svogi {

std::string plainFilesystemError(const std::filesystem::filesystem_error& e) {
    std::string what = e.what();
    const std::string prefix = "filesystem error: ";
    if (what.rfind(prefix, 0) == 0)
        what.erase(0, prefix.size());
    // The library appends " [path1]" and " [path2]"; the paths lead the line instead.
    if (!e.path1().empty())
        if (const std::size_t bracket = what.find(" [" + e.path1().string() + "]");
            bracket != std::string::npos)
            what.erase(bracket);
    if (what.empty())
        what = e.code().message();
    std::string paths = e.path1().string();
    if (!e.path2().empty())
        paths += " -> " + e.path2().string();
    return paths.empty() ? what : paths + ": " + what;
}

}  // namespace svogi
