#include "texkit/cli/cli.h"
#include "texkit/sys/progress.h"

#include "helpers.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Progress, EtaIsSecondsMinutesOrHours) {
    EXPECT_EQ(format_eta(0), "0s");
    EXPECT_EQ(format_eta(-3), "0s");
    EXPECT_EQ(format_eta(59.4), "59s");
    EXPECT_EQ(format_eta(59.6), "1:00");
    EXPECT_EQ(format_eta(65), "1:05");
    EXPECT_EQ(format_eta(3599), "59:59");
    EXPECT_EQ(format_eta(3723), "1:02:03");
}

TEST(Progress, TheTerminalLineHasTheShareAndTheTimeLeft) {
    // Three of ten rows in 3 s: seven more take 7 s.
    EXPECT_EQ(Progress::terminal_text("rows", 3, 10, 3.0), "rows 3/10  30%  ETA 7s");
    // 1/4 done in 20 s: 60 s left.
    EXPECT_EQ(Progress::terminal_text("levels", 1, 4, 20.0), "levels 1/4  25%  ETA 1:00");
    // No estimate before any work is done, nor once it is.
    EXPECT_EQ(Progress::terminal_text("rows", 0, 10, 5.0), "rows 0/10  0%");
    EXPECT_EQ(Progress::terminal_text("rows", 10, 10, 5.0), "rows 10/10  100%");
    EXPECT_EQ(Progress::terminal_text("rows", 0, 0, 0.0), "rows 0/0");
}

TEST(Progress, QuietAndForcedAndVerbose) {
    CommonOptions c;
    // Not a terminal here (ctest): nothing unless forced or verbose.
    if (!stderr_is_terminal()) {
        EXPECT_FALSE(Progress("t", CommonOptions{}).enabled());
        c.quiet = true;
        c.progress = true;
        EXPECT_TRUE(Progress("t", c).enabled());  // --progress wins over -q
        CommonOptions v;
        v.verbose = true;
        EXPECT_TRUE(Progress("t", v).enabled());
    }
}

TEST(Progress, ProgressRowsGivesTheSourcesRows) {
    const Image img = texkit_test::noise_image(5, 4, 3);
    const ImageRows rows(img);
    Progress p("t", CommonOptions{});
    const ProgressRows counted(rows, p, "writing rows");
    EXPECT_EQ(counted.width(), 5);
    EXPECT_EQ(counted.height(), 4);
    EXPECT_EQ(counted.nchannels(), 3);
    EXPECT_EQ(counted.channelnames(), img.channelnames);
    std::vector<float> scratch;
    for (int y = 0; y < 4; ++y)
        EXPECT_EQ(counted.row(y, scratch), img.row(y));
    EXPECT_EQ(counted.contiguous(), nullptr);  // rows go through row(), to be counted
}
