// The pivot an orbit or a dolly carries in an input script (`about X Y Z`, what the viewer
// records from the surface under the cursor): parsed, formatted back bit for bit, refused when
// malformed.
#include "core/error.hpp"
#include "core/viewer/view_script.hpp"

#include <gtest/gtest.h>

using namespace svogi;

TEST(ViewScriptPivot, OrbitAndDollyCarryAPivot) {
    const std::vector<ViewCommand> c = parseViewScript(
        "orbit -1.5 2 about 0.278 0.273 0.2795\ndolly 0.9 about 1 2 3\norbit 1 0\n", "s.txt");
    ASSERT_EQ(c.size(), 3u);
    EXPECT_TRUE(c[0].hasPivot);
    EXPECT_FLOAT_EQ(c[0].values[0], -1.5f);
    EXPECT_FLOAT_EQ(c[0].pivot[2], 0.2795f);
    EXPECT_TRUE(c[1].hasPivot);
    EXPECT_FLOAT_EQ(c[1].values[0], 0.9f);
    EXPECT_FLOAT_EQ(c[1].pivot[1], 2.0f);
    EXPECT_FALSE(c[2].hasPivot);
    for (const ViewCommand& command : c) {
        const std::vector<ViewCommand> back = parseViewScript(formatViewCommand(command), "r");
        ASSERT_EQ(back.size(), 1u);
        EXPECT_EQ(back[0].hasPivot, command.hasPivot);
        EXPECT_EQ(back[0].pivot, command.pivot) << formatViewCommand(command);
        EXPECT_EQ(back[0].values, command.values);
    }
    EXPECT_EQ(formatViewCommand(c[1]), "dolly 0.899999976 about 1 2 3");
}

TEST(ViewScriptPivot, AMalformedPivotNamesTheLine) {
    for (const char* bad : {"orbit 1 2 near 1 2 3\n", "orbit 1 2 about 1 2 nan\n",
                            "dolly 0.5 about 1 2\n", "look 1 2 about 1 2 3\n"}) {
        try {
            (void)parseViewScript(bad, "s.txt");
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("s.txt:1"), std::string::npos) << e.what();
        }
    }
}
