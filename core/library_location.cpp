#include "core/library_location.hpp"

#include <dlfcn.h>

namespace svogi {

std::filesystem::path folderOfCodeAt(const void* address) {
    Dl_info info{};
    if (dladdr(address, &info) == 0 || info.dli_fname == nullptr)
        return {};
    return std::filesystem::path(info.dli_fname).parent_path();
}

}  // namespace svogi
