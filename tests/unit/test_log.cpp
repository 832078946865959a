// Log (sys/log.h): warnings unless -q, notes only with -v, each one line
// "TOOL: ..." on stderr, with the streams' temporaries named as streams.
//
// Log writes to its own duplicate of descriptor 2, made the first time any
// message is written (progress.cpp), so stderr is captured in a process of
// its own: a death test in the "threadsafe" style runs the test again in a
// freshly started copy of this program, whose descriptor 2 GoogleTest has
// pointed at a file it then matches against the expected text (the whole
// of it: ^ and $ are the text's ends).
#include "texkit/sys/log.h"
#include "texkit/sys/pipes.h"  // stdout_name

#include <gtest/gtest.h>

#include <cstdlib>

using namespace texkit;

namespace {

// Runs the messages in a fresh process and expects stderr to be exactly
// `text` (a regular expression).
#define EXPECT_STDERR(messages, text)                                                \
    do {                                                                            \
        GTEST_FLAG_SET(death_test_style, "threadsafe");                             \
        EXPECT_EXIT(                                                                \
            {                                                                       \
                messages;                                                           \
                std::exit(0);                                                       \
            },                                                                      \
            ::testing::ExitedWithCode(0), text);                                    \
    } while (0)

void both(const Log& log) {
    log.warn("steep.png: half the normals lean more than 75 degrees");
    log.info("wrote out.tx");
}

}  // namespace

TEST(Log, WarningsAndNotesByDefaultOnlyWarnings) {
    EXPECT_STDERR(both(Log("bumpnormal", false, false)),
                  "^bumpnormal: warning: steep.png: half the normals lean more than 75 degrees\n$");
}

TEST(Log, VerboseAddsTheNotes) {
    EXPECT_STDERR(both(Log("bumpnormal", false, true)),
                  "^bumpnormal: warning: steep.png: half the normals lean more than 75 degrees\n"
                  "bumpnormal: wrote out.tx\n$");
}

TEST(Log, QuietDropsTheWarnings) {
    EXPECT_STDERR(both(Log("bumpnormal", true, false)), "^$");
    // -q -v: the notes asked for, still no warnings.
    EXPECT_STDERR(both(Log("bumpnormal", true, true)), "^bumpnormal: wrote out.tx\n$");
}

// Every line names standard output as such, not by the name that stands
// for it (pipes.h).
TEST(Log, StandardOutputIsNamedAsSuch) {
    EXPECT_STDERR(Log("mipgen", false, true).info(stdout_name("exr") + ": 64x64, 7 levels"),
                  "^mipgen: standard output: 64x64, 7 levels\n$");
}

TEST(Log, KeepsTheToolsName) {
    EXPECT_EQ(Log("texrender", true, false).tool(), "texrender");
}
