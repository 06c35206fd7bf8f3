#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace svogi::clitest {

namespace fs = std::filesystem;

fs::path tempDir() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("svogi_cli_test_" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

std::string readFile(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

namespace {

// Every report and bench record a CLI test writes is kept for docs.report_schemas, which checks
// each against its schema in docs/schemas (tests/CMakeLists.txt): named after the test and the
// run, so that a failure says which test wrote it.
void keepReportsFor(const std::vector<std::string>& args) {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    if (test == nullptr)
        return;
    static int runs = 0;
    // ... and the command: "CliRender.Something.4242.3.render.report.json".
    const std::string command = args.empty() ? "none" : args.front();
    const std::string stem = std::string(test->test_suite_name()) + "." + test->name() + "." +
                             std::to_string(::getpid()) + "." + std::to_string(++runs) + "." +
                             command;
    const fs::path keep = SVOGI_TEST_REPORTS_DIR;
    std::error_code ignored;
    fs::create_directories(keep, ignored);
    const auto copy = [&](const fs::path& from, const std::string& name) {
        if (fs::is_regular_file(from, ignored))
            fs::copy_file(from, keep / (stem + "." + name), fs::copy_options::overwrite_existing,
                          ignored);
    };
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == "--report")
            copy(args[i + 1], "report.json");
        if (args[i] == "--out" && fs::is_directory(args[i + 1], ignored))
            for (const fs::directory_entry& e : fs::directory_iterator(args[i + 1], ignored))
                if (e.path().extension() == ".json")
                    copy(e.path(), e.path().filename().string());
    }
}

RunResult runWithPrefix(const std::string& prefix, const std::vector<std::string>& args,
                        bool uniformProblemsFail = true) {
    // Every run checks the programs' uniforms, as the GPU tests do (tools/main.cpp).
    std::string command = "export SVOGI_UNIFORM_CHECKS=1; " + prefix + "'" + SVOGI_EXE + "'";
    for (const std::string& a : args)
        command += " '" + a + "'";
    const fs::path out = tempDir() / "stdout.txt", err = tempDir() / "stderr.txt";
    command += " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int status = std::system(command.c_str());
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readFile(out);
    r.err = readFile(err);
    if (r.exitCode == 0)
        keepReportsFor(args);
    // Every run of every CLI test checks this: a failed check's condition and svogi's source
    // location are developer detail, printed only with -v.
    const bool verbose = std::find(args.begin(), args.end(), "-v") != args.end() ||
                         std::find(args.begin(), args.end(), "--verbose") != args.end();
    if (uniformProblemsFail) {
        EXPECT_EQ(r.err.find("uniform problem"), std::string::npos) << "stderr: " << r.err;
    }
    if (!verbose) {
        EXPECT_EQ(r.err.find("check failed"), std::string::npos) << "stderr: " << r.err;
        EXPECT_EQ(r.out.find("check failed"), std::string::npos) << "stdout: " << r.out;
        EXPECT_EQ(r.err.find("raised at"), std::string::npos) << "stderr: " << r.err;
    }
    return r;
}

}  // namespace

RunResult runSvogi(const std::vector<std::string>& args) {
    return runWithPrefix("", args);
}

RunResult runSvogiWithUniformProblems(const std::vector<std::string>& args) {
    return runWithPrefix("", args, false);
}

RunResult runSvogiLimited(const std::vector<std::string>& args, long addressSpaceKiB,
                          int timeoutSeconds) {
    const std::string timeout = "exec timeout " + std::to_string(timeoutSeconds) + " ";
#if defined(__SANITIZE_ADDRESS__)
    // svogi is built like this test (the debug preset: AddressSanitizer), and ASan reserves
    // terabytes of shadow address space at start, which `ulimit -v` refuses (it aborts before
    // main). Its own limits bound the memory instead: the resident set and every allocation.
    const std::string mib = std::to_string(addressSpaceKiB / 1024);
    return runWithPrefix("ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=" + mib +
                             ":malloc_limit_mb=" + mib + " " + timeout,
                         args);
#else
    return runWithPrefix("ulimit -v " + std::to_string(addressSpaceKiB) + "; " + timeout, args);
#endif
}

fs::path writeFile(const std::string& name, const std::string& contents) {
    const fs::path p = tempDir() / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p;
}

void expectOneLineError(const RunResult& r, const std::vector<std::string>& words) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    for (const std::string& w : words)
        EXPECT_NE(r.err.find(w), std::string::npos) << "expected '" << w << "' in " << r.err;
}

}  // namespace svogi::clitest
