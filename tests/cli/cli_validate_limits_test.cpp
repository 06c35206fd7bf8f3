// `svogi validate` on inputs that used to take the machine (issue 24, items 1, 4 and 8): meshes
// with degenerate faces (a repeated index sent CGAL's orient_polygon_soup into a loop that grew
// until std::bad_alloc), a mutated 40,000-face mesh, one triangle written 1,000 times; each
// under a 4 GB address-space limit and a timeout, in every mode. The CPU memory budget and the
// time limit end the command with one line naming the structure or the stage.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace svogi::clitest;

namespace {

constexpr long kAddressSpaceKiB = 4000000;  // the issue's `ulimit -v 4000000`
constexpr int kTimeoutSeconds = 60;

bool hasValidate() {
    const RunResult help = runSvogi({"validate", "--help"});
    return help.exitCode == 0 && help.out.find("--cpu-memory-budget") != std::string::npos;
}

fs::path writeMesh(const std::string& name, const std::string& text) {
    const fs::path path = tempDir() / name;
    std::ofstream(path) << text;
    return path;
}

// A closed tetrahedron, outward faces.
const char* kTetrahedron =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

struct Timed {
    RunResult run;
    double seconds = 0.0;
};

Timed validateLimited(const fs::path& mesh, const std::string& mode, int resolution,
                      const fs::path& report, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {
        "validate", mesh.string(), "--res",        std::to_string(resolution), "--mode", mode,
        "--quiet",  "--report",    report.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto start = std::chrono::steady_clock::now();
    Timed t;
    t.run = runSvogiLimited(args, kAddressSpaceKiB, kTimeoutSeconds);
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return t;
}

nlohmann::json readReport(const fs::path& path) {
    std::ifstream f(path);
    return nlohmann::json::parse(f);
}

// One error line, the last, after at most the loader's warning lines.
bool isOneErrorLine(const std::string& err) {
    std::size_t errors = 0, start = 0;
    std::string last;
    while (start < err.size()) {
        const std::size_t end = err.find('\n', start);
        const std::string line = err.substr(start, end - start);
        if (line.rfind("svogi: error: ", 0) == 0)
            ++errors;
        else if (line.rfind("svogi: warning: ", 0) != 0 &&
                 line.find("] [warning] ") == std::string::npos)
            return false;
        last = line;
        start = end == std::string::npos ? err.size() : end + 1;
    }
    return errors == 1 && last.rfind("svogi: error: ", 0) == 0;
}

// The 40,000-face mutation of the issue: a 100 x 100 quad grid (20,000 triangles), each
// triangle followed by `f 1 1 4`, and the first vertex moved far out: the 4.3e9 is now
// refused by the loader (beyond float32's reach, core/scene/position_precision.hpp), so 4.3e8.
std::string mutatedGridMesh() {
    std::string text;
    constexpr int n = 101;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = i == 0 && j == 0 ? 4.3e8 : i / 100.0;
            text += "v " + std::to_string(x) + " " + std::to_string(j / 100.0) + " " +
                    std::to_string(0.02 * ((7 * i + 3 * j) % 5)) + "\n";
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const int a = j * n + i + 1, b = a + 1, c = a + n, d = c + 1;
            text += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(d) +
                    "\nf 1 1 4\n";
            text += "f " + std::to_string(a) + " " + std::to_string(d) + " " + std::to_string(c) +
                    "\nf 1 1 4\n";
        }
    return text;
}

}  // namespace

// Each degenerate class beside a proper triangle, and a closed tetrahedron with a
// repeated-index face, through every mode: seconds, a verdict or (solid on an open mesh) one
// error line, and the report counts the degenerate faces.
TEST(CliValidateLimits, DegenerateFacesFinishInSecondsInEveryMode) {
    if (!hasValidate())
        GTEST_SKIP() << "no validate command";
    struct Case {
        const char* name;
        std::string text;
        const char* degenerateKey;
        bool closed;
    };
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
    const std::vector<Case> cases = {
        {"repeated_index.obj", triangle + "f 1 1 4\n", "repeated_index", false},
        {"collinear.obj", triangle + "v 0 0 0.5\nf 1 5 4\n", "collinear", false},
        {"coincident.obj", triangle + "v 0 0 1\nv 0 0 1\nf 4 5 6\n", "coincident", false},
        {"two_coincident_vertices.obj", triangle + "v 0 0 0\nf 1 5 2\n", "collinear", false},
        {"closed_repeated_index.obj", std::string(kTetrahedron) + "f 1 1 4\n", "repeated_index",
         true}};
    for (const Case& c : cases) {
        const fs::path mesh = writeMesh(c.name, c.text);
        for (const char* mode : {"thin", "conservative", "solid"}) {
            SCOPED_TRACE(std::string(c.name) + " " + mode);
            const fs::path report = tempDir() / (std::string(c.name) + "." + mode + ".json");
            fs::remove(report);
            const Timed t = validateLimited(mesh, mode, 16, report);
            EXPECT_LT(t.seconds, 30.0);
            if (std::string(mode) == "solid" && !c.closed) {
                EXPECT_EQ(t.run.exitCode, 1) << t.run.err;
                EXPECT_TRUE(isOneErrorLine(t.run.err)) << t.run.err;
                EXPECT_NE(t.run.err.find("open mesh"), std::string::npos) << t.run.err;
                continue;
            }
            ASSERT_EQ(t.run.exitCode, 0) << t.run.err;
            EXPECT_NE(t.run.out.find("verdict: PASS"), std::string::npos) << t.run.out;
            EXPECT_NE(t.run.out.find("1 degenerate"), std::string::npos) << t.run.out;
            const nlohmann::json r = readReport(report);
            EXPECT_EQ(r["triangle_census"]["degenerate"], 1);
            EXPECT_EQ(r["triangle_census"][c.degenerateKey], 1);
            if (c.closed && std::string(mode) != "solid") {
                EXPECT_TRUE(r["leak_test"]["available"].get<bool>()) << r["leak_test"];
            }
        }
    }
}

TEST(CliValidateLimits, MutatedFortyThousandFaceMeshFinishesInSeconds) {
    if (!hasValidate())
        GTEST_SKIP() << "no validate command";
    const fs::path mesh = writeMesh("mutated_40k.obj", mutatedGridMesh());
    for (const char* mode : {"thin", "conservative", "solid"}) {
        SCOPED_TRACE(mode);
        const fs::path report = tempDir() / (std::string("mutated_40k.") + mode + ".json");
        fs::remove(report);
        const Timed t = validateLimited(mesh, mode, 32, report);
        EXPECT_LT(t.seconds, 30.0);
        if (std::string(mode) == "solid") {  // a height field: open
            EXPECT_EQ(t.run.exitCode, 1) << t.run.err;
            EXPECT_TRUE(isOneErrorLine(t.run.err)) << t.run.err;
            EXPECT_NE(t.run.err.find("open mesh"), std::string::npos) << t.run.err;
            continue;
        }
        ASSERT_EQ(t.run.exitCode, 0) << t.run.err;
        const nlohmann::json r = readReport(report);
        EXPECT_EQ(r["triangles"], 40000);
        EXPECT_EQ(r["triangle_census"]["repeated_index"], 20000);
        EXPECT_EQ(r["triangle_census"]["duplicates"], 19999);
        EXPECT_TRUE(r["verdict"]["passed"].get<bool>());
    }
}

// One triangle that spans the grid, written 1,000 times: the set references see it once and
// give the same set as the file with one copy.
TEST(CliValidateLimits, RepeatedTriangleIsFastAndGivesTheSameReference) {
    if (!hasValidate())
        GTEST_SKIP() << "no validate command";
    const std::string vertices = "v -1000000 0 0\nv 1 0 0\nv 0 1 1\n";
    std::string repeated = vertices;
    for (int i = 0; i < 1000; ++i)
        repeated += "f 1 2 3\n";
    const fs::path once = writeMesh("triangle_once.obj", vertices + "f 1 2 3\n");
    const fs::path many = writeMesh("triangle_1000.obj", repeated);
    const fs::path reportOnce = tempDir() / "triangle_once.json";
    const fs::path reportMany = tempDir() / "triangle_1000.json";
    const Timed a = validateLimited(once, "conservative", 32, reportOnce);
    const Timed b = validateLimited(many, "conservative", 32, reportMany);
    ASSERT_EQ(a.run.exitCode, 0) << a.run.err;
    ASSERT_EQ(b.run.exitCode, 0) << b.run.err;
    EXPECT_LT(b.seconds, 15.0);
    EXPECT_NE(b.run.out.find("999 repeating an earlier one"), std::string::npos) << b.run.out;
    const nlohmann::json ra = readReport(reportOnce), rb = readReport(reportMany);
    EXPECT_EQ(rb["triangle_census"]["duplicates"], 999);
    EXPECT_EQ(rb["references"]["cgal_conservative"]["reference_voxels"],
              ra["references"]["cgal_conservative"]["reference_voxels"]);
    EXPECT_EQ(rb["ties"]["band_voxels"], ra["ties"]["band_voxels"]);
    EXPECT_TRUE(rb["verdict"]["passed"].get<bool>());
}

// A budget too small for the 128^3 mask: refused before it is allocated, in one line naming it.
TEST(CliValidateLimits, MemoryBudgetRefusalIsOneLineNamingTheStructure) {
    if (!hasValidate())
        GTEST_SKIP() << "no validate command";
    const fs::path mesh = writeMesh("budget_tetrahedron.obj", kTetrahedron);
    for (const char* mode : {"thin", "conservative", "solid"}) {
        SCOPED_TRACE(mode);
        const Timed t = validateLimited(mesh, mode, 128, tempDir() / "budget.json",
                                        {"--cpu-memory-budget", "1"});
        EXPECT_EQ(t.run.exitCode, 1) << t.run.err;
        EXPECT_TRUE(isOneErrorLine(t.run.err)) << t.run.err;
        EXPECT_NE(t.run.err.find("the 128^3 voxel mask would need 2 MiB"), std::string::npos)
            << t.run.err;
        EXPECT_NE(t.run.err.find("over the CPU memory budget of 1 MiB (--cpu-memory-budget)"),
                  std::string::npos)
            << t.run.err;
    }
    const RunResult bad = runSvogi({"validate", mesh.string(), "--cpu-memory-budget", "0"});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("--cpu-memory-budget 0"), std::string::npos) << bad.err;
}

// 300 distinct triangles that each span a 64^3 grid: about 6 s of exact tests here (49 s before
// the references visited only the voxels near each triangle's plane); a 1 s limit stops the
// stage it is in, with one line.
TEST(CliValidateLimits, TimeLimitStopsTheStageWithOneLine) {
    if (!hasValidate())
        GTEST_SKIP() << "no validate command";
    std::string text;
    for (int i = 0; i < 300; ++i) {
        const double t = i / 300.0;
        text += "v 0 " + std::to_string(t) + " 0\nv 1 1 " + std::to_string(1.0 - t) + "\nv 1 0 " +
                std::to_string(0.5 + 0.5 * t) + "\n";
        text += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) + " " +
                std::to_string(3 * i + 3) + "\n";
    }
    const fs::path mesh = writeMesh("big_triangles.obj", text);
    const Timed t =
        validateLimited(mesh, "thin", 64, tempDir() / "time.json", {"--time-limit", "1"});
    EXPECT_EQ(t.run.exitCode, 1) << t.run.out << t.run.err;
    EXPECT_TRUE(isOneErrorLine(t.run.err)) << t.run.err;
    EXPECT_NE(t.run.err.find("time limit of 1 s (--time-limit) reached in "), std::string::npos)
        << t.run.err;
    EXPECT_LT(t.seconds, 20.0);
}

// Item 4: the --res text matches its check, and the verdict says which line decides it.
TEST(CliValidateLimits, ResolutionTextAndVerdictLines) {
    if (!hasValidate())
        GTEST_SKIP() << "no validate command";
    // A triangle on the plane z = 0: its voxels touch it from both sides, exactly on the
    // OpenVDB bracket's bounds.
    const fs::path mesh = writeMesh("flat_triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    RunResult r = runSvogi({"validate", mesh.string(), "--res", "2", "--quiet"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--res 2: the resolution must be a power of two from 4 to 1024"),
              std::string::npos)
        << r.err;
    r = runSvogi({"validate", mesh.string(), "--res", "4", "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    r = runSvogi({"validate", mesh.string(), "--res", "16", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: PASS"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("decided by the 'tie band' line; the OpenVDB bracket is a float "
                         "cross-check of C, reported and not judged"),
              std::string::npos)
        << r.out;
    r = runSvogi({"validate", mesh.string(), "--res", "16", "--mode", "thin", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("decided by the 'beyond the snapping distance' line"), std::string::npos)
        << r.out;
}
