// "-" as a file name: standard input and standard output, for pipelines like
//     bumpnormal --procedural fbm:freq=8 --size 1024x1024 -o - --format png |
//         mipgen - -o rock_n.tx --normal-map
//
// An input of "-" is read to its end into a temporary file in $TMPDIR (else
// /tmp), named by what its first bytes say it is (PNG, OpenEXR, TIFF, ...),
// and the tool reads that file: codecs that seek, and the tools' own
// parallel decoders, work unchanged. The file is removed at exit and on
// SIGINT, SIGTERM, SIGHUP and SIGPIPE (atomic.h).
//
// An output of "-" becomes stdout_name(FORMAT), a name that stands for
// standard output and ends in the format's extension, so every check of an
// output's kind works as for a file. AtomicFile writes it to a temporary file
// in $TMPDIR and commit() copies that to standard output: a tiled file is
// written with seeks, and nothing reaches the pipe unless the run succeeded.
//
// Messages name them "standard input" and "standard output"
// (name_streams(), applied to every line on stderr).
#pragma once

#include "texkit/core/magic.h"  // format_by_magic, which names a piped input
#include "texkit/sys/files.h"

#include <initializer_list>
#include <string>
#include <vector>

namespace texkit {

struct CommonOptions;

// What --format takes.
const std::vector<std::string>& stream_format_words();

// True for the name that stands for standard output.
bool is_stdout(const std::string& path);
// The name standing for standard output in format ext ("png", "exr", ...).
std::string stdout_name(const std::string& ext);

// When input is "-": reads standard input into its temporary file and sets
// input to that file's path. Throws Error("standard input", ...) when it is
// a terminal, empty, or not a format known by its first bytes; a second "-"
// in one run is a UsageError.
void read_stdin_if_dash(std::string& input, const std::string& what = "INPUT");

// Throws UsageError for an output named "-" that is not -o's (-o - is
// stdout_name() by the time any output is checked or opened).
void refuse_dash_output(const std::string& path);

// When output is "-": sets it to stdout_name() of --format, else of
// default_ext (empty: --format is required). Throws UsageError when standard
// output is a terminal, with -u or --depfile (standard output is no file to
// compare with, nor one make can name), and for --format without "-o -".
void write_stdout_if_dash(std::string& output, const CommonOptions& common,
                          const std::string& default_ext);
// The same without looking at standard output (whether it is a terminal):
// the checks of the options alone, for --check-args.
void name_stdout_if_dash(std::string& output, const CommonOptions& common,
                         const std::string& default_ext);


// A scene cannot be piped: the paths in it are relative to its file. Throws
// UsageError(what, ...) when path is "-".
void refuse_stdin_scene(const std::string& path, const std::string& what = "SCENE");

// The extension of path when it is one of exts ("" otherwise): the default
// format of -o - for a tool that writes exts.
std::string extension_among(const std::string& path, std::initializer_list<const char*> exts);


// Copies the file temp to standard output (AtomicFile::commit()). Throws
// Error("standard output", ...) when the pipe is closed or cannot be written.
void copy_to_stdout(const std::string& temp);

// True for the temporary file that holds standard input.
bool is_spooled_stdin(const std::string& path);

// line with the temporaries' paths and stdout_name()s replaced by "standard
// input" and "standard output".
std::string name_streams(const std::string& line);

// $TMPDIR when it names a folder, else /tmp.
std::string temp_folder();

}  // namespace texkit
