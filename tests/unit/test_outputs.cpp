// RunOutputs (io/outputs.h): a run's outputs decided once, written through
// temporaries and committed with their depfile, or not at all.
#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/io/outputs.h"
#include "texkit/sys/files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace texkit;
namespace fs = std::filesystem;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The files of dir, without its temporaries' folder entries.
std::vector<std::string> names_in(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST(Outputs, CommitRenamesEveryFileAndWritesTheDepfileOfFiles) {
    const std::string dir = texkit_test::scratch("outputs_commit");
    write(dir + "/in.png", "input");
    RunOutputs out({dir + "/a.txt", dir + "/b.txt"}, dir + "/run.d");
    out.set_inputs({dir + "/in.png"});
    // Opened in another order than files(): the depfile's targets are files().
    write(out.open(dir + "/b.txt").temp_path(), "bee");
    write(out.open(dir + "/a.txt").temp_path(), "ay");
    EXPECT_FALSE(fs::exists(dir + "/a.txt"));  // nothing in place before the commit
    EXPECT_FALSE(fs::exists(dir + "/run.d"));
    out.commit();
    EXPECT_EQ(texkit_test::file_bytes(dir + "/a.txt"), "ay");
    EXPECT_EQ(texkit_test::file_bytes(dir + "/b.txt"), "bee");
    EXPECT_EQ(texkit_test::file_bytes(dir + "/run.d"),
              dir + "/a.txt " + dir + "/b.txt: " + dir + "/in.png\n" + dir + "/in.png:\n");
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt", "b.txt", "in.png", "run.d"}));
}

TEST(Outputs, ARunThatThrowsLeavesNothing) {
    const std::string dir = texkit_test::scratch("outputs_throw");
    try {
        RunOutputs out({dir + "/a.txt", dir + "/b.txt"}, dir + "/run.d");
        write(out.open(dir + "/a.txt").temp_path(), "ay");
        write(out.open(dir + "/b.txt").temp_path(), "bee");
        throw Error(dir + "/b.txt", "a writer failed");
    } catch (const Error&) {
    }
    EXPECT_TRUE(names_in(dir).empty());  // no asset, no depfile, no temporary
}

TEST(Outputs, AnOutputOrTheDepfileThatIsAnInputIsRefused) {
    const std::string dir = texkit_test::scratch("outputs_refuse");
    write(dir + "/in.png", "input");
    RunOutputs as_output({dir + "/in.png"}, "");
    EXPECT_THROW(as_output.set_inputs({dir + "/in.png"}), UsageError);
    RunOutputs as_depfile({dir + "/out.png"}, dir + "/in.png");
    EXPECT_THROW(as_depfile.set_inputs({dir + "/in.png"}), UsageError);
    RunOutputs fine({dir + "/out.png"}, dir + "/out.d");
    EXPECT_NO_THROW(fine.set_inputs({dir + "/in.png"}));
    EXPECT_EQ(fine.inputs(), std::vector<std::string>{dir + "/in.png"});
}

TEST(Outputs, UpToDateWhenTheRecordingFileCarriesTheProvenanceAndTheOthersExist) {
    const std::string dir = texkit_test::scratch("outputs_update");
    const std::string in = dir + "/in.exr", tex = dir + "/out.exr", side = dir + "/level0.png";
    ColorConfig cfg;
    TextureWriteOptions o;
    o.type = TypeDesc::HALF;
    write_texture(in, in, {Image(4, 4, 1)}, cfg, o);
    const Provenance p{"mipgen", "1", "filter=box", "abc"};
    p.add_to(o.attributes);
    write_texture(tex, tex, {Image(4, 4, 1)}, cfg, o);

    RunOutputs out({tex, side}, dir + "/out.d");
    out.set_inputs({in});
    out.set_provenance(p, tex);
    EXPECT_FALSE(out.up_to_date(false));  // without -u, never
    EXPECT_FALSE(out.up_to_date(true));   // the side output is missing
    EXPECT_FALSE(fs::exists(dir + "/out.d"));
    write(side, "a level");
    EXPECT_TRUE(out.up_to_date(true));
    EXPECT_EQ(texkit_test::file_bytes(dir + "/out.d"), tex + " " + side + ": " + in + "\n" + in + ":\n");  // renewed

    // Every file records it unless one is named: the side file carries none.
    RunOutputs each({tex, side}, "");
    each.set_inputs({in});
    each.set_provenance(p);
    EXPECT_FALSE(each.up_to_date(true));
    Provenance q = p;
    q.source_hash = "abd";
    out.set_provenance(q, tex);
    EXPECT_FALSE(out.up_to_date(true));
}
