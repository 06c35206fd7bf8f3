// The module's entry: svogi::Error becomes svogi.Error (a RuntimeError) with the text the
// command line prints after "svogi: error: ", and settings are named as the keyword arguments
// that carry them (res=3), as the command line names them as flags.
#include "core/error.hpp"
#include "core/error_line.hpp"
#include "core/setting_names.hpp"
#include "python/bindings.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <string>

namespace svogi::python {

std::string keywordOf(std::string_view settingKey) {
    std::string keyword(settingKey);
    std::replace(keyword.begin(), keyword.end(), '-', '_');
    return keyword;
}

std::string settingKeyOf(std::string_view keyword) {
    std::string key(keyword);
    std::replace(key.begin(), key.end(), '_', '-');
    return key;
}

namespace {

// "res", "3" -> "res=3", "step-factor" -> "step_factor".
std::string keywordName(std::string_view key, std::string_view value) {
    const std::string name = keywordOf(key);
    return value.empty() ? name : name + "=" + std::string(value);
}

}  // namespace
}  // namespace svogi::python

PYBIND11_MODULE(svogi, m) {
    namespace py = pybind11;
    using namespace svogi::python;
    m.doc() = "svogi: voxel cone tracing over a sparse voxel octree or a dense volume";
    m.attr("__version__") = SVOGI_VERSION;

    static py::exception<svogi::Error> error(m, "Error", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const svogi::Error& e) {
            error(svogi::errorLine(e.what()).c_str());
        }
    });
    // For the life of the module: the namer is process-wide, and Python drives the library from
    // one thread at a time (the GIL).
    static const svogi::SettingNamerScope namer(keywordName);
    // The library's log lines go to stderr, as the command line's do: a script's stdout is its
    // own (a table, a CSV).
    if (!spdlog::get("svogi"))
        spdlog::set_default_logger(spdlog::stderr_color_mt("svogi"));

    bindScene(m);
    bindRenderer(m);
    bindImages(m);
#ifdef SVOGI_HAVE_VALIDATION
    bindVoxels(m);
#endif
}
