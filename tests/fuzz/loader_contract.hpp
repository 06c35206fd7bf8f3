#pragma once
// The contract every loader keeps (core/io/scene_loader.hpp), as one check shared by the fuzz
// harnesses (tests/fuzz/fuzz_loader.cpp) and the regression test over their seeds and findings
// (tests/core/fuzz_regression_test.cpp): loading a file either gives a scene that passes
// Scene::validate(), or throws an svogi::Error that names an input file (this one, or a file it
// refers to, such as a missing texture) and is not an internal SVOGI_CHECK.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace svogi::fuzz {

/// The formats with a harness: the loaders' file extensions, without the dot.
inline constexpr std::string_view kLoaderFormats[] = {"obj",  "mtl", "off", "ply",
                                                      "gltf", "glb", "png"};

/// Loads `path` (whose bytes are `data`) with the loader of `format` ("obj", "mtl", ...: the
/// extension without the dot) and returns how the contract was broken, or nothing when it held.
/// A crash, a sanitizer report or a hang is not caught here: it ends the process, which is how
/// libFuzzer and ctest see it.
std::optional<std::string> checkLoaderContract(const std::filesystem::path& path,
                                               std::string_view format, std::string_view data);

}  // namespace svogi::fuzz
