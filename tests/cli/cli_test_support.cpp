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
