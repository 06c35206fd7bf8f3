#pragma once
// Where the code of a running svogi library lies on disk, so that an installed tree finds its
// own files (the image-codec module, the shaders) beside itself rather than where it was built.

#include <filesystem>

namespace svogi {

/// The folder of the shared object (or executable) whose code holds `address`, from the dynamic
/// loader (dladdr); empty when the loader does not know it.
std::filesystem::path folderOfCodeAt(const void* address);

}  // namespace svogi
