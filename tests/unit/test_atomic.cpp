#include "helpers.h"
#include "texkit/sys/atomic.h"
#include "texkit/core/error.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace texkit;
namespace fs = std::filesystem;

namespace {
size_t files_in(const std::string& dir) {
    return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST(Atomic, UncommittedFileLeavesNothing) {
    std::string dir = texkit_test::scratch("atomic_discard");
    {
        AtomicFile f(dir + "/out.tx");
        std::ofstream(f.temp_path()) << "partial";
        EXPECT_TRUE(fs::exists(f.temp_path()));
        EXPECT_EQ(fs::path(f.temp_path()).parent_path(), fs::path(dir));
    }
    EXPECT_EQ(files_in(dir), 0u);
}

TEST(Atomic, CommitRenamesIntoPlace) {
    std::string dir = texkit_test::scratch("atomic_commit");
    std::ofstream(dir + "/out.tx") << "old";
    AtomicFile f(dir + "/out.tx");
    std::ofstream(f.temp_path()) << "new";
    EXPECT_EQ(files_in(dir), 2u);
    f.commit();
    EXPECT_EQ(files_in(dir), 1u);
    std::ifstream in(dir + "/out.tx");
    std::string s;
    in >> s;
    EXPECT_EQ(s, "new");
}

TEST(Atomic, MissingFolderIsAnError) {
    std::string dir = texkit_test::scratch("atomic_nofolder");
    EXPECT_THROW(AtomicFile(dir + "/no/such/out.tx"), Error);
    EXPECT_THROW(AtomicFile{dir}, Error);  // a folder, not a file
}

TEST(Atomic, RefusesAnOutputThatIsAnInputEvenThroughLinks) {
    std::string dir = texkit_test::scratch("atomic_refuse");
    std::ofstream(dir + "/in.png") << "pixels";
    fs::create_symlink(dir + "/in.png", dir + "/sym.png");
    fs::create_hard_link(dir + "/in.png", dir + "/hard.png");
    const std::vector<std::string> in = {dir + "/in.png"};
    EXPECT_THROW(refuse_overwriting_inputs({dir + "/in.png"}, in), UsageError);
    EXPECT_THROW(refuse_overwriting_inputs({dir + "/sym.png"}, in), UsageError);
    EXPECT_THROW(refuse_overwriting_inputs({dir + "/hard.png"}, in), UsageError);
    EXPECT_THROW(refuse_overwriting_inputs({dir + "/./in.png"}, in), UsageError);
    EXPECT_NO_THROW(refuse_overwriting_inputs({dir + "/new.tx", ""}, in));
    EXPECT_THROW(refuse_overwriting_inputs({dir + "/a.tx", dir + "/a.tx"}, in), UsageError);
}

TEST(Atomic, TwoNamesOfOneOutputAreRefused) {
    std::string dir = texkit_test::scratch("atomic_two_names");
    EXPECT_THROW(refuse_overwriting_inputs({dir + "/a.tx", dir + "/./a.tx"}, {}), UsageError);
    EXPECT_NO_THROW(refuse_overwriting_inputs({dir + "/a.tx", dir + "/b.tx"}, {}));
}

// The temporary exists, locked, from construction until the rename: a sweep
// (or flock(1)) cannot take the lock while it is written, and can after.
TEST(Atomic, TheTemporaryIsLockedWhileItIsWritten) {
    std::string dir = texkit_test::scratch("atomic_lock");
    std::string temp;
    auto can_lock = [&] {
        const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
        EXPECT_GE(fd, 0) << temp;
        const bool ok = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
        ::close(fd);
        return ok;
    };
    {
        AtomicFile f(dir + "/out.tx");
        temp = f.temp_path();
        ASSERT_TRUE(fs::exists(temp)) << "the temporary is created at once";
        std::ofstream(temp) << "data";  // a writer opens it again by name
        EXPECT_FALSE(can_lock());
        ::link(temp.c_str(), (dir + "/keep").c_str());
        f.commit();
    }
    temp = dir + "/keep";
    EXPECT_TRUE(can_lock()) << "the lock outlived the commit";
}

// Two files of one output never share a temporary name.
TEST(Atomic, TemporariesOfOneOutputDiffer) {
    std::string dir = texkit_test::scratch("atomic_names");
    AtomicFile a(dir + "/out.tx"), b(dir + "/out.tx");
    EXPECT_NE(a.temp_path(), b.temp_path());
    EXPECT_TRUE(fs::exists(a.temp_path()) && fs::exists(b.temp_path()));
}
