#pragma once
// Where the test meshes are: the set-up unpacks Debian's libcgal-demo meshes into data/meshes/
// (git-ignored), so a test that needs one skips when it is absent, through
// SVOGI_SKIP_IF_MISSING_DATA: it skips on a user's checkout without the set-up, and fails under
// CI (CI=true), where the set-up has provided the data and a skip would pass a broken set-up
// green. Shared by every test binary (SVOGI_SOURCE_DIR comes from svogi_test_support).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <tuple>

namespace svogi::test {

/// data/meshes/<name>.off under the source folder.
inline std::filesystem::path testMeshPath(std::string_view name) {
    return std::filesystem::path(SVOGI_SOURCE_DIR) / "data" / "meshes" /
           (std::string(name) + ".off");
}

/// Whether missing test data fails a test rather than skips it, given the value of the CI
/// variable (null when unset): CI services set CI=true, and so do .ci/run and .ci/fresh_root.sh.
/// Unset, empty, "0" and "false" mean a user's machine, where the data may not be set up yet.
inline bool missingDataFails(const char* ciVariable) {
    if (ciVariable == nullptr)
        return false;
    const std::string_view value(ciVariable);
    return !value.empty() && value != "0" && value != "false" && value != "FALSE" &&
           value != "False";
}
inline bool missingDataFails() {
    return missingDataFails(std::getenv("CI"));
}

/// The meshes and resolutions the validation tests run on (the corpus and sizes).
inline constexpr const char* kTestMeshes[] = {"bunny00", "armadillo", "fandisk", "knot1"};
inline constexpr int kTestMeshResolutions[] = {32, 64};

/// gtest parameters (mesh, N) over that corpus, and their names ("bunny00_32").
inline auto testMeshParameters() {
    return ::testing::Combine(::testing::ValuesIn(kTestMeshes),
                              ::testing::ValuesIn(kTestMeshResolutions));
}
inline std::string testMeshParameterName(
    const ::testing::TestParamInfo<std::tuple<const char*, int>>& info) {
    return std::string(std::get<0>(info.param)) + "_" + std::to_string(std::get<1>(info.param));
}

}  // namespace svogi::test

/// Skips the test when `dataPath` (a test mesh, or a scene of ../shared) does not exist; under CI
/// (missingDataFails()) fails it instead, naming the path. For a test body or a fixture's SetUp.
#define SVOGI_SKIP_IF_MISSING_DATA(dataPath)                                                      \
    do {                                                                                          \
        const ::std::filesystem::path svogiTestData_(dataPath);                                   \
        if (!::std::filesystem::exists(svogiTestData_)) {                                         \
            if (::svogi::test::missingDataFails())                                                \
                FAIL() << svogiTestData_                                                          \
                       << " is missing, and under CI (CI is set) missing test data is a "         \
                          "failure: scripts/setup.sh unpacks data/meshes/, ../shared/scenes "     \
                          "is the project's shared folder beside the checkout";                   \
            GTEST_SKIP() << svogiTestData_ << " is absent (scripts/setup.sh unpacks the meshes)"; \
        }                                                                                         \
    } while (false)
