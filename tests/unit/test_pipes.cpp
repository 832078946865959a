// "-" as standard input and standard output (sys/pipes.h), through real
// pipes: a piped input kept whole in its temporary (named by its first
// bytes, removed at exit), an empty one refused, -o - copied to the pipe
// (and a closed pipe said so), and the checks of -o - and --format.
//
// Standard input is read once a process (a second "-" is a usage error),
// so the tests that read it run in processes of their own: death tests in
// the "threadsafe" style, each a freshly started copy of this program.
#include "texkit/sys/pipes.h"

#include "texkit/core/error.h"
#include "texkit/core/options.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <unistd.h>

using namespace texkit;

namespace {

// A PNG's signature, then n bytes of noise: what a PNG on a pipe starts with.
std::string png_like(size_t n) {
    std::string s = "\x89PNG\r\n\x1a\n";
    std::mt19937 rng(7);
    for (size_t i = 0; i < n; ++i)
        s += char(rng() & 0xff);
    return s;
}

// Points descriptor 0 at a pipe that a thread fills with bytes and closes.
std::thread pipe_to_stdin(const std::string& bytes) {
    int fd[2];
    if (::pipe(fd) != 0 || ::dup2(fd[0], 0) < 0)
        std::abort();
    ::close(fd[0]);
    return std::thread([bytes, w = fd[1]] {
        for (size_t at = 0; at < bytes.size();) {
            const ssize_t n = ::write(w, bytes.data() + at, bytes.size() - at);
            if (n <= 0)
                break;
            at += size_t(n);
        }
        ::close(w);
    });
}

// In the child: fails it with a message on stderr.
[[noreturn]] void child_fails(const std::string& why) {
    std::fprintf(stderr, "%s\n", why.c_str());
    std::exit(1);
}

// Reads bytes piped to standard input with $TMPDIR at tmp, checks the
// temporary, and exits 0 (at exit, the temporary is removed).
[[noreturn]] void read_piped(const std::string& bytes, const std::string& tmp) {
    ::setenv("TMPDIR", tmp.c_str(), 1);
    std::thread writer = pipe_to_stdin(bytes);
    std::string input = "-";
    read_stdin_if_dash(input);
    ::close(0);  // a writer left with bytes the read did not take fails (SIGPIPE) instead of waiting
    writer.join();
    if (input.rfind(tmp + "/texkit-stdin-", 0) != 0 || input.substr(input.size() - 4) != ".png")
        child_fails("the temporary is " + input + ", not " + tmp + "/texkit-stdin-PID.png");
    if (texkit_test::file_bytes(input) != bytes)
        child_fails("the temporary does not hold the bytes piped in");
    if (!is_spooled_stdin(input) || is_spooled_stdin(tmp + "/other.png"))
        child_fails("is_spooled_stdin does not tell the temporary");
    if (name_streams("reading " + input + ": ok") != "reading standard input: ok")
        child_fails("name_streams: " + name_streams("reading " + input + ": ok"));
    std::string again = "-";
    try {
        read_stdin_if_dash(again, "--other");
        child_fails("a second '-' was read");
    } catch (const UsageError& e) {
        if (e.subject() != "--other")
            child_fails(std::string("a second '-' is refused for ") + e.subject());
    }
    std::exit(0);
}

// Expects reading an empty pipe to throw Error("standard input", "is
// empty ...").
[[noreturn]] void read_empty_pipe() {
    std::thread writer = pipe_to_stdin("");
    writer.join();
    std::string input = "-";
    try {
        read_stdin_if_dash(input);
    } catch (const Error& e) {
        if (e.subject() == "standard input" && std::string(e.what()).find("is empty") != std::string::npos)
            std::exit(0);
        child_fails(std::string("the error is ") + e.what());
    }
    child_fails("an empty pipe was read");
}

// Runs copy_to_stdout(temp) with descriptor 1 on a pipe; returns what came
// out of it. With closed, the reading end is closed first.
std::string through_stdout_pipe(const std::string& temp, bool closed = false) {
    std::fflush(stdout);
    int fd[2];
    EXPECT_EQ(::pipe(fd), 0);
    const int saved = ::dup(1);
    ::dup2(fd[1], 1);
    ::close(fd[1]);
    std::string got;
    std::thread reader;
    if (closed)
        ::close(fd[0]);
    else
        reader = std::thread([&got, r = fd[0]] {
            char buf[65536];
            for (ssize_t n; (n = ::read(r, buf, sizeof buf)) > 0;)
                got.append(buf, size_t(n));
            ::close(r);
        });
    struct Restore {
        int saved;
        ~Restore() {
            ::dup2(saved, 1);
            ::close(saved);
        }
    };
    try {
        Restore restore{saved};  // (closes the pipe's writing end: the reader sees its end)
        copy_to_stdout(temp);
    } catch (...) {
        if (reader.joinable())
            reader.join();
        throw;
    }
    if (reader.joinable())
        reader.join();
    return got;
}

}  // namespace

TEST(Pipes, StandardInputIsKeptWholeInATemporaryNamedByItsBytes) {
    const std::string tmp = texkit_test::scratch("pipes_stdin");
    const std::string bytes = png_like((size_t(3) << 20) + 17);  // more than one 1 MiB read
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(read_piped(bytes, tmp), ::testing::ExitedWithCode(0), "");
    EXPECT_TRUE(std::filesystem::is_empty(tmp)) << "the temporary of standard input is left in " << tmp;
}

TEST(Pipes, AnEmptyStandardInputIsRefused) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(read_empty_pipe(), ::testing::ExitedWithCode(0), "");
}

TEST(Pipes, StandardOutputGetsTheWholeFile) {
    const std::string dir = texkit_test::scratch("pipes_stdout");
    const std::string temp = dir + "/out.png";
    const std::string bytes = png_like((size_t(2) << 20) + 5);
    std::ofstream(temp, std::ios::binary) << bytes;
    const std::string got = through_stdout_pipe(temp);
    ASSERT_EQ(got.size(), bytes.size());
    EXPECT_TRUE(got == bytes) << "the bytes differ";
}

// With SIGPIPE ignored a closed pipe is EPIPE: an Error that says the
// reader went away.
TEST(Pipes, AClosedStandardOutputIsNamed) {
    const std::string dir = texkit_test::scratch("pipes_closed");
    const std::string temp = dir + "/out.png";
    std::ofstream(temp, std::ios::binary) << png_like(100000);
    const auto old = std::signal(SIGPIPE, SIG_IGN);
    try {
        through_stdout_pipe(temp, true);
        ADD_FAILURE() << "a closed pipe was written";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "standard output");
        EXPECT_NE(std::string(e.what()).find("the reading end of the pipe closed"), std::string::npos) << e.what();
    }
    std::signal(SIGPIPE, old);
}

// -o - becomes the name standing for standard output, in --format's
// format or the tool's default; what cannot go with it is refused.
TEST(Pipes, DashOutputTakesItsFormat) {
    CommonOptions c;
    std::string out = "-";
    c.format = "exr";
    name_stdout_if_dash(out, c, "png");
    EXPECT_EQ(out, stdout_name("exr"));
    EXPECT_TRUE(is_stdout(out));
    EXPECT_FALSE(is_stdout("out.exr"));
    c.format.clear();
    out = "-";
    name_stdout_if_dash(out, c, "png");
    EXPECT_EQ(out, stdout_name("png"));
    EXPECT_EQ(name_streams("wrote " + out + ": 8x8"), "wrote standard output: 8x8");

    auto refused = [](std::string o, const CommonOptions& opts, const std::string& ext, const char* subject) {
        try {
            name_stdout_if_dash(o, opts, ext);
            ADD_FAILURE() << "'" << o << "' was not refused";
        } catch (const UsageError& e) {
            EXPECT_EQ(e.subject(), std::string(subject));
        }
    };
    refused("-", c, "", "--format");  // no format to write
    CommonOptions u;
    u.update = true;
    refused("-", u, "png", "-u");
    CommonOptions d;
    d.depfile = "out.d";
    refused("-", d, "png", "--depfile");
    CommonOptions f;
    f.format = "png";
    refused("out.png", f, "png", "--format");  // a file's name says its format
    std::string file = "out.png";
    name_stdout_if_dash(file, CommonOptions{}, "png");
    EXPECT_EQ(file, "out.png");
}

TEST(Pipes, DashIsOnlyForOneInputAndOneOutput) {
    EXPECT_NO_THROW(refuse_dash_output("levels.png"));
    EXPECT_THROW(refuse_dash_output("-"), UsageError);
    EXPECT_NO_THROW(refuse_stdin_scene("scene.json"));
    EXPECT_THROW(refuse_stdin_scene("-"), UsageError);
    std::string named = "in.png";
    read_stdin_if_dash(named);  // not "-": left alone, standard input untouched
    EXPECT_EQ(named, "in.png");
}

TEST(Pipes, ExtensionAmongAndTheTemporaryFolder) {
    EXPECT_EQ(extension_among("a/b.tx", {"png", "tx"}), "tx");
    EXPECT_EQ(extension_among("a/b.jpg", {"png", "tx"}), "");
    const char* old = std::getenv("TMPDIR");
    const std::string saved = old ? old : "";
    const std::string dir = texkit_test::scratch("pipes_tmpdir");
    ::setenv("TMPDIR", dir.c_str(), 1);
    EXPECT_EQ(temp_folder(), dir);
    ::setenv("TMPDIR", (dir + "/missing").c_str(), 1);
    EXPECT_EQ(temp_folder(), "/tmp");
    if (old)
        ::setenv("TMPDIR", saved.c_str(), 1);
    else
        ::unsetenv("TMPDIR");
}
