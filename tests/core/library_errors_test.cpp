// The standard library's filesystem errors as svogi prints them: the path first, the cause in
// plain words, none of the library's prefix or brackets.
#include "core/library_errors.hpp"

#include <gtest/gtest.h>

#include <system_error>

namespace fs = std::filesystem;

TEST(LibraryErrors, FilesystemErrorLeadsWithThePathAndKeepsTheCause) {
    const fs::filesystem_error e("cannot create directories", fs::path("/no/such/out"),
                                 std::make_error_code(std::errc::permission_denied));
    const std::string text = svogi::plainFilesystemError(e);
    EXPECT_EQ(text.rfind("/no/such/out: ", 0), 0u) << text;
    EXPECT_NE(text.find("cannot create directories"), std::string::npos) << text;
    EXPECT_NE(text.find(std::make_error_code(std::errc::permission_denied).message()),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("filesystem error"), std::string::npos) << text;
    EXPECT_EQ(text.find('['), std::string::npos) << text;
}

TEST(LibraryErrors, FilesystemErrorWithTwoPathsNamesBoth) {
    const fs::filesystem_error e("cannot rename", fs::path("a.tmp"), fs::path("a.png"),
                                 std::make_error_code(std::errc::no_space_on_device));
    const std::string text = svogi::plainFilesystemError(e);
    EXPECT_EQ(text.rfind("a.tmp -> a.png: cannot rename", 0), 0u) << text;
    EXPECT_EQ(text.find('['), std::string::npos) << text;
}

TEST(LibraryErrors, FilesystemErrorWithoutAPathIsTheCause) {
    const fs::filesystem_error e("cannot get current path",
                                 std::make_error_code(std::errc::no_such_file_or_directory));
    const std::string text = svogi::plainFilesystemError(e);
    EXPECT_EQ(text.rfind("cannot get current path", 0), 0u) << text;
    EXPECT_EQ(text.find("filesystem error"), std::string::npos) << text;
}
