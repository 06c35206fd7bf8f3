// core/output_files: the checks a command's outputs get before any work (OutputPlan) and the way
// they are written (OutputFiles): whole or not at all, every failure reported with its cause.
#include "core/output_files.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace fs = std::filesystem;
using svogi::OutputFiles;
using svogi::OutputPlan;

namespace {

// A fresh, empty folder per test.
fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() /
                         ("svogi_output_files_test_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

void put(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

// Every name in the folder, recursively (temporaries start with a dot: they are listed too).
std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        names.insert(e.path().lexically_relative(dir).string());
    return names;
}

// The message of the svogi::Error that `f` throws, or "" when it throws none.
template <typename F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const svogi::Error& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST(OutputFiles, ResolvedPathTreatsDotAndLinksAsTheSameFile) {
    const fs::path dir = freshDir("resolve");
    put(dir / "a.obj", "v 0 0 0\n");
    fs::create_symlink(dir / "a.obj", dir / "link.json");
    const fs::path a = svogi::resolvedPath(dir / "a.obj");
    EXPECT_EQ(svogi::resolvedPath(dir / "." / "a.obj"), a);
    EXPECT_EQ(svogi::resolvedPath(dir / "sub" / ".." / "a.obj"), a);
    EXPECT_EQ(svogi::resolvedPath(dir / "link.json"), a);
    EXPECT_NE(svogi::resolvedPath(dir / "b.obj"), a);
}

TEST(OutputFiles, PlanRefusesAnOutputThatIsAnInputOrAnotherOutput) {
    const fs::path dir = freshDir("plan");
    put(dir / "scene.obj", "v 0 0 0\n");
    fs::create_symlink("scene.obj", dir / "link.json");
    for (const fs::path& alias : {dir / "scene.obj", dir / "." / "scene.obj", dir / "link.json"}) {
        OutputPlan plan;
        plan.addInput(dir / "scene.obj");
        plan.addOutputFile("--report", alias);
        const std::string e = errorOf([&] { plan.check(); });
        EXPECT_TRUE(contains(e, "--report") && contains(e, "input")) << alias << ": " << e;
    }
    OutputPlan same;
    same.addOutputFile("--out", dir / "a.png");
    same.addOutputFile("--report", dir / "." / "a.png");
    const std::string e = errorOf([&] { same.check(); });
    EXPECT_TRUE(contains(e, "--report") && contains(e, "--out")) << e;

    OutputPlan distinct;  // and an input that is a built-in scene's name is no file
    distinct.addInput("cornell");
    distinct.addInput(dir / "scene.obj");
    distinct.addOutputFile("--out", dir / "a.png");
    distinct.addOutputFile("--report", dir / "a.json");
    EXPECT_EQ(errorOf([&] { distinct.check(); }), "");
}

TEST(OutputFiles, PlanAppliesOneFolderRuleToFilesAndFolders) {
    const fs::path dir = freshDir("folders");
    put(dir / "afile", "x");
    put(dir / "scene.obj", "v 0 0 0\n");
    // Missing folders are fine for either kind (they are made when written) ...
    OutputPlan missing;
    missing.addOutputFile("--out", dir / "new" / "deeper" / "a.png");
    missing.addOutputFolder("--images", dir / "new2" / "deeper");
    EXPECT_EQ(errorOf([&] { missing.check(); }), "");
    EXPECT_FALSE(fs::exists(dir / "new")) << "check() makes nothing";
    // ... a file where a folder is needed is refused for either kind, naming it.
    for (const bool folder : {false, true}) {
        OutputPlan blocked;
        if (folder)
            blocked.addOutputFolder("--mitsuba", dir / "afile" / "m");
        else
            blocked.addOutputFile("--vdb", dir / "afile" / "x.vdb");
        const std::string e = errorOf([&] { blocked.check(); });
        EXPECT_TRUE(contains(e, "afile") && contains(e, "not a folder")) << e;
    }
    OutputPlan folderIsFile;
    folderIsFile.addOutputFolder("--images", dir / "afile");
    EXPECT_TRUE(contains(errorOf([&] { folderIsFile.check(); }), "not a folder"));
    OutputPlan fileIsFolder;
    fileIsFolder.addOutputFile("--out", dir);
    EXPECT_TRUE(contains(errorOf([&] { fileIsFolder.check(); }), "is a folder"));
    OutputPlan holdsInput;
    holdsInput.addInput(dir / "scene.obj");
    holdsInput.addOutputFolder("--mitsuba", dir / ".");
    EXPECT_TRUE(contains(errorOf([&] { holdsInput.check(); }), "holds the input"));
}

TEST(OutputFiles, NothingChangesUntilCommit) {
    const fs::path dir = freshDir("uncommitted");
    put(dir / "old.txt", "old bytes");
    {
        OutputFiles files;
        files.write(dir / "old.txt", "new bytes");
        files.write(dir / "made" / "deeper" / "b.txt", "b");
        EXPECT_EQ(read(dir / "old.txt"), "old bytes");
        EXPECT_FALSE(fs::exists(dir / "made" / "deeper" / "b.txt"));
    }  // a run that failed: never committed
    EXPECT_EQ(read(dir / "old.txt"), "old bytes");
    EXPECT_EQ(entries(dir), std::set<std::string>{"old.txt"})
        << "no temporary and no folder made for the run is left";
}

TEST(OutputFiles, CommitPutsEveryFileInPlaceWhole) {
    const fs::path dir = freshDir("commit");
    put(dir / "old.txt", "old bytes, longer than the new ones");
    put(dir / "real.json", "real");
    fs::create_symlink("real.json", dir / "link.json");
    const std::string big(3 << 20, 'x');
    {
        OutputFiles files;
        files.write(dir / "old.txt", "new");
        files.write(dir / "sub" / "big.bin", big);
        files.write(dir / "link.json", "through the link");
        files.commit();
    }
    EXPECT_EQ(read(dir / "old.txt"), "new");
    EXPECT_EQ(read(dir / "sub" / "big.bin"), big);
    EXPECT_TRUE(fs::is_symlink(dir / "link.json")) << "the link is kept, its file replaced";
    EXPECT_EQ(read(dir / "real.json"), "through the link");
    EXPECT_EQ(entries(dir),
              (std::set<std::string>{"old.txt", "sub", "sub/big.bin", "real.json", "link.json"}));
    // A new file gets the mode the umask allows, as a file opened by any tool would.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    struct stat s {};
    ASSERT_EQ(::stat((dir / "sub" / "big.bin").c_str(), &s), 0);
    EXPECT_EQ(s.st_mode & 0777, 0666 & ~mask);
}

TEST(OutputFiles, AFullDeviceFailsWithItsCauseAndNothingElseIsPutInPlace) {
    const fs::path dir = freshDir("full");
    fs::create_symlink("/dev/full", dir / "full.json");
    put(dir / "image.png", "old image");
    OutputFiles files;
    files.write(dir / "image.png", "new image");
    files.write(dir / "full.json", "{}\n");
    const std::string e = errorOf([&] { files.commit(); });
    EXPECT_TRUE(contains(e, (dir / "full.json").string())) << e;
    EXPECT_TRUE(contains(e, "No space left on device")) << e;
    EXPECT_EQ(read(dir / "image.png"), "old image") << "the other output was not put in place";
    EXPECT_EQ(errorOf([] { svogi::writeFileAtomically("/dev/full", "x"); }),
              "/dev/full: cannot write: No space left on device");
}

TEST(OutputFiles, AFullDeviceIsReportedForAFileOfAFailedCommitToo) {
    const fs::path dir = freshDir("full_after");
    fs::create_symlink("/dev/full", dir / "full.json");
    {
        OutputFiles files;
        files.write(dir / "a.txt", "a");
        files.write(dir / "full.json", "{}\n");
        EXPECT_THROW(files.commit(), svogi::Error);
    }
    EXPECT_EQ(entries(dir), std::set<std::string>{"full.json"}) << "no temporary is left";
}

TEST(OutputFiles, WriteWithGivesTheWriterATemporaryOfTheSameExtension) {
    const fs::path dir = freshDir("with");
    {
        OutputFiles files;
        files.writeWith(dir / "volume.vdb", [&](const fs::path& temporary) {
            EXPECT_EQ(temporary.extension(), ".vdb");
            EXPECT_EQ(temporary.parent_path(), svogi::resolvedPath(dir));
            put(temporary, "volume");
        });
        EXPECT_FALSE(fs::exists(dir / "volume.vdb"));
        files.commit();
    }
    EXPECT_EQ(read(dir / "volume.vdb"), "volume");
    // The writer's own error names the target, not the temporary, and nothing is left.
    {
        OutputFiles files;
        const std::string e = errorOf([&] {
            files.writeWith(dir / "bad.vdb", [](const fs::path& temporary) {
                throw svogi::Error(svogi::FileLoc{temporary.string()}, "cannot write: broken");
            });
        });
        EXPECT_EQ(e, (dir / "bad.vdb").string() + ": cannot write: broken");
    }
    EXPECT_EQ(entries(dir), std::set<std::string>{"volume.vdb"});
}

TEST(OutputFiles, AWorkFolderThisRunMadeIsRemovedWholeWhenItFails) {
    const fs::path dir = freshDir("work");
    {
        OutputFiles files;
        files.createWorkFolder(dir / "images" / "run");
        put(dir / "images" / "run" / "slice.png", "written by the run's own code");
    }
    EXPECT_FALSE(fs::exists(dir / "images"));
    fs::create_directories(dir / "kept");
    put(dir / "kept" / "older.png", "from an earlier run");
    {
        OutputFiles files;
        files.createWorkFolder(dir / "kept");  // it was there: not this run's to remove
    }
    EXPECT_EQ(read(dir / "kept" / "older.png"), "from an earlier run");
}
