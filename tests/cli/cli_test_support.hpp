#pragma once
// Running the svogi program from a test: shared by the CLI test files.

#include <filesystem>
#include <string>
#include <vector>

namespace svogi::clitest {

/// What one run of the program returned and printed.
struct RunResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

/// A folder for this test process's files (created on first use).
std::filesystem::path tempDir();
/// The whole file, bytes as they are.
std::string readFile(const std::filesystem::path& p);
/// Runs svogi with the arguments (each single-quoted for the shell), capturing both streams.
/// Without -v, a run whose output shows a failed check's text fails the calling test. Every run
/// has the uniform checks on (SVOGI_UNIFORM_CHECKS=1, tools/main.cpp), and a run that reports a
/// uniform problem fails the calling test.
RunResult runSvogi(const std::vector<std::string>& args);
/// As runSvogi, without failing the test on a uniform problem: for the test of that check.
RunResult runSvogiWithUniformProblems(const std::vector<std::string>& args);
/// As runSvogi, under the shell's `ulimit -v addressSpaceKiB` and `timeout timeoutSeconds`
/// (exit code 124 when the time ran out): for inputs that must not take the machine.
RunResult runSvogiLimited(const std::vector<std::string>& args, long addressSpaceKiB,
                          int timeoutSeconds);
/// Writes `contents` to tempDir() / name and returns its path.
std::filesystem::path writeFile(const std::string& name, const std::string& contents);
/// Bad input: exit code 1 and exactly one line on stderr containing each of the words.
void expectOneLineError(const RunResult& r, const std::vector<std::string>& words);

}  // namespace svogi::clitest
