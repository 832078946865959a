// Private to sourcecodes.cpp and decoder.cpp: the thread that decodes a
// SourceCodes stream (SourceCodes::stream(), imageio.h).
#pragma once

#include "sourcecodes.h"

#include "texkit/io/codec.h"
#include "texkit/io/pngread.h"

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace texkit {

// The decoding thread of a stream, a few bands ahead of its consumer.
struct SourceCodes::Impl::Stream {
    static constexpr size_t kAhead = 2;  // bands decoded but not yet taken
    std::string path;
    std::unique_ptr<ImageInput> in;
    std::unique_ptr<PngRowReader> png;  // libspng: a quarter faster than OpenImageIO's PNG reader
    std::thread thread;
    std::mutex mutex;
    std::condition_variable changed;
    size_t decoded = 0, taken = 0;
    bool stop = false;
    std::string error;  // the decoder's Error, as "subject\nmessage"
    std::string error_subject;
};

}  // namespace texkit
