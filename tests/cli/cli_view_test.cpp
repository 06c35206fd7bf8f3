// svogi view end to end under Xvfb (Debian's xvfb, installed by scripts/setup.sh): a replayed
// input script changes the light's radius and switches the octree for the dense volume, and the
// screenshots it takes are checked against svogi render with the same settings. Also: without a
// display the viewer is a one-line error that points at svogi render.
#include "cli_test_support.hpp"
#include "core/compare/image_metrics.hpp"
#include "core/io/image.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace svogi;
using namespace svogi::clitest;

namespace {

// An X server of its own for the test: Xvfb picks a free display and writes its number to a
// pipe once it accepts connections (-displayfd); stopped when the test ends.
class XvfbServer {
  public:
    XvfbServer() {
        int fds[2];
        if (pipe(fds) != 0)
            return;
        m_pid = fork();
        if (m_pid == 0) {
            dup2(fds[1], 3);
            const int null = open("/dev/null", O_WRONLY);
            dup2(null, 1);
            dup2(null, 2);
            execlp("Xvfb", "Xvfb", "-displayfd", "3", "-screen", "0", "640x480x24", "-nolisten",
                   "tcp", static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        char buffer[32] = {};
        std::size_t n = 0;
        while (n + 1 < sizeof buffer) {
            const ssize_t r = read(fds[0], buffer + n, 1);
            if (r <= 0 || buffer[n] == '\n')
                break;
            ++n;
        }
        close(fds[0]);
        if (n > 0)
            m_display = ":" + std::string(buffer, n);
    }
    ~XvfbServer() {
        if (m_pid > 0) {
            kill(m_pid, SIGTERM);
            waitpid(m_pid, nullptr, 0);
        }
    }
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;
    /// ":N", or empty when Xvfb could not be started.
    const std::string& display() const { return m_display; }

  private:
    pid_t m_pid = -1;
    std::string m_display;
};

// Displayed luminance (clamped to [0, 1], as the window shows it).
double luminance(const Image& image, int x, int y) {
    const glm::vec4 p = image.at(x, y);
    return std::clamp(0.2126 * p.x + 0.7152 * p.y + 0.0722 * p.z, 0.0, 1.0);
}

// Where a light's radius changes the image (the shadows' edges: pixels whose displayed
// luminance differs by more than 0.02 between `a` and `b`), the sum of squared luminance steps
// between neighbours of `image`. Blurring an edge spreads its step over more pixels and lowers
// the sum: a softer shadow edge has less of it.
double edgeEnergy(const Image& image, const Image& a, const Image& b) {
    auto changed = [&](int x, int y) {
        return std::abs(luminance(a, x, y) - luminance(b, x, y)) > 0.02;
    };
    double energy = 0.0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            if (x + 1 < image.width() && (changed(x, y) || changed(x + 1, y)))
                energy += std::pow(luminance(image, x + 1, y) - luminance(image, x, y), 2);
            if (y + 1 < image.height() && (changed(x, y) || changed(x, y + 1)))
                energy += std::pow(luminance(image, x, y + 1) - luminance(image, x, y), 2);
        }
    return energy;
}

class ScopedDisplay {
  public:
    explicit ScopedDisplay(const std::string& display) {
        const char* old = std::getenv("DISPLAY");
        m_had = old != nullptr;
        if (m_had)
            m_old = old;
        if (display.empty())
            unsetenv("DISPLAY");
        else
            setenv("DISPLAY", display.c_str(), 1);
    }
    ~ScopedDisplay() {
        if (m_had)
            setenv("DISPLAY", m_old.c_str(), 1);
        else
            unsetenv("DISPLAY");
    }

  private:
    bool m_had = false;
    std::string m_old;
};

}  // namespace

// The light's radius changes and the volume switches in one replayed session; each screenshot
// equals svogi render with the same settings: through the dense volume within an RMSE of 1e-5
// of the image's mean (measured 2.5e-7: the orbit there and back moves the camera by a float
// round-off), through the octree within 1% (its tiles and bricks are placed by atomic
// counters, so trilinear weights round differently between runs; measured 0 and 2.4e-7).
TEST(CliViewer, ReplayedScriptMatchesSvogiRender) {
    XvfbServer xvfb;
    ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start (scripts/setup.sh installs xvfb)";
    ScopedDisplay display(xvfb.display());
    const fs::path dir = tempDir() / "view";
    fs::create_directories(dir);
    const fs::path script = dir / "session.txt";
    std::ofstream(script) << "# light radius 0 then 0.1, then the dense volume\n"
                             "set light.0.radius 0\n"
                             "still\n"
                             "screenshot "
                          << (dir / "hard.exr").string()
                          << "\n"
                             "set light.0.radius 0.1\n"
                             "repeat 3 orbit 1 0\n"
                             "orbit -3 0\n"
                             "still\n"
                             "screenshot "
                          << (dir / "soft.exr").string()
                          << "\n"
                             "windowshot "
                          << (dir / "window.png").string()
                          << "\n"
                             "set volume dense\n"
                             "still\n"
                             "screenshot "
                          << (dir / "dense.exr").string()
                          << "\n"
                             "quit\n";
    const std::vector<std::string> common = {"cornell", "--res",        "32", "--size",
                                             "96x96",   "--shadow-res", "256"};
    std::vector<std::string> view = {"view"};
    view.insert(view.end(), common.begin(), common.end());
    view.insert(view.end(),
                {"--script", script.string(), "--stats", (dir / "stats.json").string()});
    const RunResult r = runSvogi(view);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;

    auto render = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"render"};
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), extra.begin(), extra.end());
        args.insert(args.end(), {"--out", (dir / name).string()});
        const RunResult rr = runSvogi(args);
        EXPECT_EQ(rr.exitCode, 0) << rr.err;
        return readImage(dir / name);
    };
    const Image hard = readImage(dir / "hard.exr"), soft = readImage(dir / "soft.exr"),
                dense = readImage(dir / "dense.exr");
    const Image hardRender = render("hard_render.exr", {"--light-radius", "0"});
    const Image softRender = render("soft_render.exr", {"--light-radius", "0.1"});
    const Image denseRender =
        render("dense_render.exr", {"--light-radius", "0.1", "--volume", "dense"});

    for (const Image* image : {&hard, &soft, &dense}) {
        ASSERT_EQ(image->width(), 96);
        ASSERT_EQ(image->height(), 96);
        EXPECT_GT(meanRgb(*image).x, 0.02) << "black screenshot";
    }
    const double mean = meanRgb(softRender).x;
    const double hardError = rmse(hard, hardRender), softError = rmse(soft, softRender);
    RecordProperty("octree_rmse_over_mean", std::to_string(std::max(hardError, softError) / mean));
    EXPECT_LT(hardError, 0.01 * mean);
    EXPECT_LT(softError, 0.01 * mean);
    // The orbit there and back leaves the camera a float round-off away from the start.
    EXPECT_LT(rmse(dense, denseRender), 1e-5 * mean);
    // The radius shows: the two renders differ, and the shadow's edge is softer.
    EXPECT_GT(rmse(hard, soft), 0.01 * mean);
    // Measured on llvmpipe: 1.41 against 0.43 over 314 changed pixels.
    const double hardEdges = edgeEnergy(hard, hard, soft);
    const double softEdges = edgeEnergy(soft, hard, soft);
    RecordProperty("edge_energy", std::to_string(hardEdges) + " / " + std::to_string(softEdges));
    EXPECT_GT(hardEdges, 2.0 * softEdges) << hardEdges << " against " << softEdges;

    // The window as shown: the panel over the render, not black.
    const Image window = readImage(dir / "window.png");
    EXPECT_EQ(window.width(), 96);
    EXPECT_GT(meanRgb(window).x, 0.02);
    EXPECT_TRUE(fs::exists(dir / "stats.json"));
}

// --record writes what a session did; --script replays it: the same moves and edits on the same
// frames give the same image, bit for bit (the dense volume: its build is deterministic).
// Also --screenshot FILE --frames N: N frames, the image, and the viewer quits.
TEST(CliViewer, RecordedSessionReplaysExactly) {
    XvfbServer xvfb;
    ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start (scripts/setup.sh installs xvfb)";
    ScopedDisplay display(xvfb.display());
    const fs::path dir = tempDir() / "record";
    fs::create_directories(dir);
    std::ofstream(dir / "session.txt") << "repeat 3 orbit 2 1\n"
                                          "set light.0.radius 0.05\n"
                                          "move 0.01 0 0.02\n"
                                          "frames 1\n";
    const std::vector<std::string> common = {"view",       "cornell",  "--volume", "dense",
                                             "--res",      "16",       "--size",   "64x64",
                                             "--no-panel", "--frames", "6"};
    std::vector<std::string> first = common;
    first.insert(first.end(),
                 {"--script", (dir / "session.txt").string(), "--record",
                  (dir / "recorded.txt").string(), "--screenshot", (dir / "first.exr").string()});
    const RunResult a = runSvogi(first);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const std::string recorded = readFile(dir / "recorded.txt");
    EXPECT_NE(recorded.find("orbit 2 1"), std::string::npos) << recorded;
    EXPECT_NE(recorded.find("set light.0.radius 0.05"), std::string::npos) << recorded;
    std::vector<std::string> second = common;
    second.insert(second.end(), {"--script", (dir / "recorded.txt").string(), "--screenshot",
                                 (dir / "second.exr").string()});
    const RunResult b = runSvogi(second);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const Image x = readImage(dir / "first.exr"), y = readImage(dir / "second.exr");
    EXPECT_EQ(x.width(), 64);
    EXPECT_GT(meanRgb(x).x, 0.01);
    EXPECT_TRUE(x.pixels() == y.pixels()) << "RMSE " << rmse(x, y);
}

// No display: one line that says so and points at svogi render, exit code 1.
TEST(CliViewer, WithoutADisplayPointsAtSvogiRender) {
    ScopedDisplay display("");
    const std::string wayland =
        std::getenv("WAYLAND_DISPLAY") ? std::getenv("WAYLAND_DISPLAY") : "";
    unsetenv("WAYLAND_DISPLAY");
    const RunResult r = runSvogi({"view", "cornell", "--res", "16", "--size", "64x64"});
    if (!wayland.empty())
        setenv("WAYLAND_DISPLAY", wayland.c_str(), 1);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("cannot open an OpenGL 4.5 window"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("svogi render"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
}

// A display without OpenGL 4.5 (Mesa told to offer 3.3 only): the same kind of error.
TEST(CliViewer, WithoutOpenGl45PointsAtSvogiRender) {
    XvfbServer xvfb;
    ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start (scripts/setup.sh installs xvfb)";
    ScopedDisplay display(xvfb.display());
    setenv("MESA_GL_VERSION_OVERRIDE", "3.3", 1);
    const RunResult r = runSvogi({"view", "cornell", "--res", "16", "--size", "64x64"});
    unsetenv("MESA_GL_VERSION_OVERRIDE");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("cannot open an OpenGL 4.5 window"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("svogi render"), std::string::npos) << r.err;
}

// A script with an unknown command names the file and the line.
TEST(CliViewer, BadScriptNamesItsLine) {
    const fs::path script = tempDir() / "bad_script.txt";
    std::ofstream(script) << "frames 1\norbit 1\n";
    const RunResult r = runSvogi({"view", "cornell", "--script", script.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(script.string() + ":2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("orbit takes two numbers"), std::string::npos) << r.err;
}

// From the Cornell box's own camera (its target 1 mm ahead of its eye) a script's orbit and
// dolly, about the view ray's point nearest the box's centre, change the screenshot (before,
// the dolly left it identical); and from a camera inside the box looking straight down at the
// floor (`--eye/--target`) an orbit gives a finite image (writeRender refuses NaN pixels), changed
// from the start.
TEST(CliViewer, OrbitAndDollyFromTheCornellCameraMoveTheView) {
    XvfbServer xvfb;
    ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start (scripts/setup.sh installs xvfb)";
    ScopedDisplay display(xvfb.display());
    const fs::path dir = tempDir() / "view_orbit";
    fs::create_directories(dir);
    auto shot = [&](const std::string& name) {
        return "screenshot " + (dir / name).string() + "\n";
    };
    std::ofstream(dir / "moves.txt") << shot("start.exr") << "orbit 25 10\n"
                                     << shot("orbit.exr") << "reset\ndolly 0.6\n"
                                     << shot("dolly.exr") << "quit\n";
    const std::vector<std::string> common = {"view",    "cornell", "--volume",   "dense",
                                             "--res",   "16",      "--size",     "64x64",
                                             "--cones", "1",       "--no-panel", "--script"};
    std::vector<std::string> args = common;
    args.push_back((dir / "moves.txt").string());
    const RunResult r = runSvogi(args);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const Image start = readImage(dir / "start.exr"), orbit = readImage(dir / "orbit.exr"),
                dolly = readImage(dir / "dolly.exr");
    const double mean = meanRgb(start).x;
    ASSERT_GT(mean, 0.01);
    EXPECT_GT(rmse(start, orbit), 0.05 * mean) << "the orbit did not move the view";
    EXPECT_GT(rmse(start, dolly), 0.05 * mean) << "the dolly did not move the view";

    std::ofstream(dir / "down.txt") << shot("down.exr") << "orbit 30 0\norbit 0 -20\n"
                                    << shot("down_orbit.exr") << "quit\n";
    args = common;
    args.push_back((dir / "down.txt").string());
    args.insert(args.end(), {"--eye", "0.278,0.5,0.28", "--target", "0.278,0,0.28"});
    const RunResult d = runSvogi(args);
    ASSERT_EQ(d.exitCode, 0) << d.out << d.err;
    const Image down = readImage(dir / "down.exr"), downOrbit = readImage(dir / "down_orbit.exr");
    EXPECT_TRUE(down.isFinite() && downOrbit.isFinite());
    EXPECT_GT(meanRgb(down).x, 0.01) << "black from straight above";
    EXPECT_GT(rmse(down, downOrbit), 0.05 * meanRgb(down).x);
}
