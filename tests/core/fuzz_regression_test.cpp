// The fuzz harnesses' seeds and findings (tests/fuzz/seeds/<format>/ and
// tests/fuzz/regressions/<format>/) through the loaders in the ordinary test build: each file
// keeps the loader contract (tests/fuzz/loader_contract.hpp). A finding that crashed or tripped a
// sanitizer fails here as it did under libFuzzer: the debug preset runs with ASan and UBSan.
#include "tests/core/loader_test_support.hpp"
#include "tests/fuzz/loader_contract.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace svogi {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(SVOGI_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> filesIn(const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file())
                files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string readBytes(const fs::path& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Every file of `kind` (seeds or regressions), written as the harness writes its input: alone in
// a folder, named input.<format>, so that what it refers to is not found.
void expectContractHolds(const std::string& kind, size_t minimumFiles) {
    size_t checked = 0;
    for (const std::string_view format : fuzz::kLoaderFormats) {
        for (const fs::path& file : filesIn(kFuzzDir / kind / format)) {
            const test::TempDir dir;
            const std::string bytes = readBytes(file);
            const fs::path input = dir.write("input." + std::string(format), bytes);
            const auto broken = fuzz::checkLoaderContract(input, format, bytes);
            EXPECT_FALSE(broken.has_value()) << file << ": " << broken.value_or("");
            ++checked;
        }
    }
    EXPECT_GE(checked, minimumFiles) << "files under " << kFuzzDir / kind;
}

TEST(FuzzCorpus, EverySeedKeepsTheLoaderContract) {
    // Each harness has at least one seed.
    for (const std::string_view format : fuzz::kLoaderFormats)
        EXPECT_FALSE(filesIn(kFuzzDir / "seeds" / format).empty()) << format;
    expectContractHolds("seeds", std::size(fuzz::kLoaderFormats));
}

TEST(FuzzCorpus, EveryFindingKeepsTheLoaderContract) {
    expectContractHolds("regressions", 0);
}

}  // namespace
}  // namespace svogi
