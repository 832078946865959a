// sys/depfile.h: make's depfiles.
#include "helpers.h"
#include "texkit/sys/atomic.h"
#include "texkit/sys/depfile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace texkit;

TEST(Provenance, DepfileEscapesForMake) {
    EXPECT_EQ(depfile_text({"out.tx"}, {"my tex.png", "a$b"}),
              "out.tx: my\\ tex.png a$$b\nmy\\ tex.png:\na$$b:\n");
    // ':' would end the targets; a '%' target would be a pattern rule, so a
    // name with '%' gets no empty rule.
    EXPECT_EQ(depfile_text({"o.tx"}, {"a:b.png", "p%q.png"}),
              "o.tx: a\\:b.png p%q.png\na\\:b.png:\n");
}

TEST(Depfile, CommittedAfterItsOutputsOrNotAtAll) {
    const std::string dir = texkit_test::scratch("depfile_commit");
    {
        AtomicFile out(dir + "/out.tx");
        std::ofstream(out.temp_path()) << "asset";
        commit_with_depfile(out, dir + "/out.d", {dir + "/in.png"});
    }
    EXPECT_EQ(texkit_test::file_bytes(dir + "/out.tx"), "asset");
    EXPECT_EQ(texkit_test::file_bytes(dir + "/out.d"), dir + "/out.tx: " + dir + "/in.png\n" + dir + "/in.png:\n");
    write_depfile(dir + "/again.d", {"a", "b"}, {});
    EXPECT_EQ(texkit_test::file_bytes(dir + "/again.d"), "a b:\n");
    {
        AtomicFile never(dir + "/never.tx");  // not committed: neither file appears
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/never.tx"));
}
