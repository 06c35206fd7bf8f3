// SVOGI_SKIP_IF_MISSING_DATA (tests/test_meshes.hpp): a test whose mesh or scene is missing
// skips on a user's machine and fails under CI (CI=true), so a broken set-up cannot pass green.
#include "tests/test_meshes.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace {

// Sets CI for one test and puts the old value back (each test runs in its own process under
// ctest, but not under a plain run of the binary).
class ScopedCi {
  public:
    explicit ScopedCi(const char* value) {
        if (const char* old = std::getenv("CI"))
            m_old = old;
        if (value != nullptr)
            setenv("CI", value, 1);
        else
            unsetenv("CI");
    }
    ~ScopedCi() {
        if (m_old)
            setenv("CI", m_old->c_str(), 1);
        else
            unsetenv("CI");
    }
    ScopedCi(const ScopedCi&) = delete;
    ScopedCi& operator=(const ScopedCi&) = delete;

  private:
    std::optional<std::string> m_old;
};

void requireAMissingMesh() {
    SVOGI_SKIP_IF_MISSING_DATA(svogi::test::testMeshPath("no-such-mesh-for-this-test"));
}

void requireThisSourceTree() {
    SVOGI_SKIP_IF_MISSING_DATA(std::filesystem::path(SVOGI_SOURCE_DIR) / "CMakeLists.txt");
}

}  // namespace

TEST(MissingTestData, OnlyASetCiVariableMakesItAFailure) {
    using svogi::test::missingDataFails;
    EXPECT_FALSE(missingDataFails(nullptr));
    EXPECT_FALSE(missingDataFails(""));
    EXPECT_FALSE(missingDataFails("0"));
    EXPECT_FALSE(missingDataFails("false"));
    EXPECT_FALSE(missingDataFails("False"));
    EXPECT_TRUE(missingDataFails("true"));
    EXPECT_TRUE(missingDataFails("1"));
    EXPECT_TRUE(missingDataFails("yes"));
}

// What `check` reports to gtest, intercepted so that this test neither fails nor skips.
void intercept(void (*check)(), ::testing::TestPartResultArray* results) {
    const ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, results);
    check();
}

TEST(MissingTestData, UnderCiAMissingPathFailsNamingIt) {
    const ScopedCi ci("true");
    ::testing::TestPartResultArray results;
    intercept(requireAMissingMesh, &results);
    ASSERT_EQ(results.size(), 1);
    EXPECT_TRUE(results.GetTestPartResult(0).fatally_failed());
    EXPECT_NE(std::string(results.GetTestPartResult(0).message())
                  .find("no-such-mesh-for-this-test.off\" is missing"),
              std::string::npos)
        << results.GetTestPartResult(0).message();
}

TEST(MissingTestData, WithoutCiAMissingPathSkips) {
    const ScopedCi ci(nullptr);
    ::testing::TestPartResultArray results;
    intercept(requireAMissingMesh, &results);
    ASSERT_EQ(results.size(), 1);
    EXPECT_TRUE(results.GetTestPartResult(0).skipped());
    EXPECT_NE(std::string(results.GetTestPartResult(0).message())
                  .find("no-such-mesh-for-this-test.off\" is absent"),
              std::string::npos)
        << results.GetTestPartResult(0).message();
}

TEST(MissingTestData, UnderCiPresentDataReportsNothing) {
    const ScopedCi ci("true");
    ::testing::TestPartResultArray results;
    intercept(requireThisSourceTree, &results);
    EXPECT_EQ(results.size(), 0);
}
