// The viewer's input script: every command parses, `repeat` expands, a formatted command parses
// back to the same values bit for bit (a recorded session replays exactly), and bad lines are
// errors that name the file and the line.
#include "core/viewer/view_script.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace svogi;

TEST(ViewScript, ParsesEveryCommand) {
    const std::vector<ViewCommand> c = parseViewScript(
        "# a comment\n"
        "orbit 10 -5\n"
        "look 1.5 2   # trailing comment\n"
        "move 0.1 0.2 0.3\n"
        "dolly 0.9\n"
        "camera 0\n"
        "reset\n"
        "\n"
        "set light.0.radius 0.2\n"
        "frames 4\n"
        "frames\n"
        "still\n"
        "screenshot out/a.exr\n"
        "windowshot out/w.png\n"
        "quit\n",
        "s.txt");
    ASSERT_EQ(c.size(), 13u);
    EXPECT_EQ(c[0].kind, ViewCommandKind::Orbit);
    EXPECT_FLOAT_EQ(c[0].values[1], -5.0f);
    EXPECT_EQ(c[2].kind, ViewCommandKind::Move);
    EXPECT_FLOAT_EQ(c[2].values[2], 0.3f);
    EXPECT_EQ(c[6].key, "light.0.radius");
    EXPECT_EQ(c[6].value, "0.2");
    EXPECT_EQ(c[7].count, 4);
    EXPECT_EQ(c[8].count, 1);
    EXPECT_EQ(c[10].value, "out/a.exr");
    EXPECT_EQ(c[12].kind, ViewCommandKind::Quit);
    EXPECT_EQ(c[6].source, "s.txt:9");
    EXPECT_TRUE(c[0].movesCamera());
    EXPECT_FALSE(c[6].movesCamera());
}

TEST(ViewScript, RepeatInterleavesFrames) {
    const std::vector<ViewCommand> c = parseViewScript("repeat 3 orbit 1 0\n", "s");
    ASSERT_EQ(c.size(), 6u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(c[2 * i].kind, ViewCommandKind::Orbit);
        EXPECT_EQ(c[2 * i + 1].kind, ViewCommandKind::Frames);
        EXPECT_EQ(c[2 * i + 1].count, 1);
    }
}

TEST(ViewScript, FormattedCommandsParseBackBitForBit) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-100.0f, 100.0f);
    for (int i = 0; i < 200; ++i) {
        ViewCommand c;
        c.kind = i % 2 ? ViewCommandKind::Move : ViewCommandKind::Orbit;
        c.values = {u(rng) * 1e-3f, u(rng), u(rng) * 1e3f};
        if (c.kind == ViewCommandKind::Orbit)
            c.values[2] = 0.0f;
        const std::vector<ViewCommand> back = parseViewScript(formatViewCommand(c), "r");
        ASSERT_EQ(back.size(), 1u);
        EXPECT_EQ(std::memcmp(back[0].values.data(), c.values.data(), sizeof c.values), 0)
            << formatViewCommand(c);
    }
    ViewCommand set;
    set.kind = ViewCommandKind::Set;
    set.key = "volume";
    set.value = "dense";
    EXPECT_EQ(formatViewCommand(set), "set volume dense");
}

TEST(ViewScript, BadLinesNameTheFileAndLine) {
    auto message = [](const char* text) {
        try {
            parseViewScript(text, "bad.txt");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("frames 1\nspin 3\n").find("bad.txt:2: unknown command 'spin'"),
              std::string::npos);
    EXPECT_NE(message("orbit 1\n").find("orbit takes two numbers"), std::string::npos);
    EXPECT_NE(message("dolly -1\n").find("must be positive"), std::string::npos);
    EXPECT_NE(message("orbit nan 0\n").find("not a finite number"), std::string::npos);
    EXPECT_NE(message("frames 0\n").find("at least 1"), std::string::npos);
    EXPECT_NE(message("set volume\n").find("a setting and a value"), std::string::npos);
    EXPECT_NE(message("repeat 2\n").find("a count and a command"), std::string::npos);
    EXPECT_NE(message("orbit x 1\n").find("malformed number"), std::string::npos);
    EXPECT_THROW(loadViewScript("/no/such/script.txt"), Error);
}
