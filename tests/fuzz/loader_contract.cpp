#include "tests/fuzz/loader_contract.hpp"

#include "core/error.hpp"
#include "core/io/load_mtl.hpp"
#include "core/io/load_texture.hpp"
#include "core/io/scene_loader.hpp"

#include <exception>

namespace svogi::fuzz {

namespace {

void load(const std::filesystem::path& path, std::string_view format) {
    if (format == "mtl") {
        Scene scene;
        ObjMaterials materials{scene, {}, {}};
        loadMtl(path, materials);
    } else if (format == "png") {
        (void)loadTextureFile(path);
    } else {
        const Scene scene = loadScene(path);
        scene.validate();  // a loaded scene has passed it: this must not throw
    }
}

// An error names an input file: this one, or one whose name the input contains.
bool namesAnInput(const Error& e, const std::filesystem::path& path, std::string_view data) {
    if (!e.input() || e.input()->path.empty())
        return false;
    const std::filesystem::path named = e.input()->path;
    if (named == path)
        return true;
    const std::string name = named.filename().string();
    return !name.empty() && data.find(name) != std::string_view::npos;
}

}  // namespace

std::optional<std::string> checkLoaderContract(const std::filesystem::path& path,
                                               std::string_view format, std::string_view data) {
    try {
        load(path, format);
    } catch (const Error& e) {
        if (!e.failedCheck().empty())
            return "an internal check failed: " + std::string(e.what()) + " (" + e.failedCheck() +
                   ")";
        if (!namesAnInput(e, path, data))
            return "the error names no input file: " + std::string(e.what());
    } catch (const std::exception& e) {
        return "not an svogi::Error: " + std::string(e.what());
    }
    return std::nullopt;
}

}  // namespace svogi::fuzz
