// libFuzzer harness for one scene loader: tests/fuzz/CMakeLists.txt builds one binary per
// format, with SVOGI_FUZZ_FORMAT set to its extension, and scripts/fuzz.sh runs them. Each
// input is written to a file of that extension and loaded through the same entry point that
// `svogi scene` uses; the contract checked is tests/fuzz/loader_contract.hpp. A broken contract
// aborts, so libFuzzer keeps the input as a finding, as it does a crash, a sanitizer report, a
// hang (-timeout) or an allocation past -rss_limit_mb.
#include "tests/fuzz/loader_contract.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#ifndef SVOGI_FUZZ_FORMAT
#error "SVOGI_FUZZ_FORMAT (the file extension without the dot, e.g. \"obj\") must be defined"
#endif

namespace {

// One file per process (fuzzers may run side by side), in a directory of its own, so that the
// files an input refers to are looked up next to it and never found.
const std::filesystem::path& inputPath() {
    static const std::filesystem::path path = [] {
        const std::filesystem::path dir =
            std::filesystem::temp_directory_path() / ("svogi_fuzz_" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        return dir / (std::string("input.") + SVOGI_FUZZ_FORMAT);
    }();
    return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    {
        std::ofstream f(inputPath(), std::ios::binary | std::ios::trunc);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    if (const auto broken =
            svogi::fuzz::checkLoaderContract(inputPath(), SVOGI_FUZZ_FORMAT, bytes)) {
        std::fprintf(stderr, "svogi fuzz finding: %s\n", broken->c_str());
        std::abort();
    }
    return 0;
}
