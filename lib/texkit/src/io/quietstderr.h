// Private to the readers and writers (imageio.cpp, sourcecodes.cpp,
// decoder.cpp, flatwrite.cpp): standard error closed while a codec opens
// and decodes a file (defined in imageio.cpp).
#pragma once

#include <mutex>

namespace texkit::imageio {

// Some codecs (libpng) print their own complaints on stderr before
// OpenImageIO reports the same error to us; texkit says it in one line.
// This keeps stderr closed while a file is opened and decoded. Descriptor 2
// belongs to the process, and a stream decodes in a thread of its own: the
// first of overlapping QuietStderrs saves it, the last one restores it.
class QuietStderr {
public:
    QuietStderr();
    ~QuietStderr();
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    static std::mutex& mutex();
    static int& depth();
    static int& saved();
};

}  // namespace texkit::imageio
