// ASTC through libastcenc (astc.h).
#include "texkit/gpu/astc.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"

#include <astcenc.h>

#include <memory>
#include <string>
#include <thread>

namespace texkit {

namespace {

float preset_quality(AstcPreset p) {
    switch (p) {
    case AstcPreset::Fastest: return ASTCENC_PRE_FASTEST;
    case AstcPreset::Fast: return ASTCENC_PRE_FAST;
    case AstcPreset::Medium: return ASTCENC_PRE_MEDIUM;
    case AstcPreset::Thorough: return ASTCENC_PRE_THOROUGH;
    case AstcPreset::Exhaustive: return ASTCENC_PRE_EXHAUSTIVE;
    }
    return ASTCENC_PRE_MEDIUM;
}

void check(astcenc_error e, const char* what) {
    if (e != ASTCENC_SUCCESS)
        throw Error("", std::string("libastcenc ") + what + ": " + astcenc_get_error_string(e));
}

struct ContextFree {
    void operator()(astcenc_context* c) const { astcenc_context_free(c); }
};
using Context = std::unique_ptr<astcenc_context, ContextFree>;

Context make_context(const BlockFormat& f, unsigned flags, unsigned threads) {
    astcenc_config config{};
    const astcenc_profile profile = f.hdr ? ASTCENC_PRF_HDR : f.srgb ? ASTCENC_PRF_LDR_SRGB : ASTCENC_PRF_LDR;
    check(astcenc_config_init(profile, unsigned(f.block_w), unsigned(f.block_h), 1, preset_quality(f.preset), flags,
                              &config),
          "configuration");
    astcenc_context* c = nullptr;
    check(astcenc_context_alloc(&config, threads, &c), "context");
    return Context(c);
}

// Runs job(thread_index) on n threads at once, the caller one of them
// (libastcenc shares a call's blocks between the threads that enter it).
template <class Job>
void on_threads(unsigned n, Job job) {
    std::vector<std::thread> others;
    std::vector<astcenc_error> errors(n, ASTCENC_SUCCESS);
    for (unsigned i = 1; i < n; ++i)
        others.emplace_back([&, i] { errors[i] = job(i); });
    errors[0] = job(0);
    for (auto& t : others)
        t.join();
    for (astcenc_error e : errors)
        check(e, "coding");
}

}  // namespace

struct AstcCodec::Impl {
    BlockFormat format;
    unsigned threads = 1;
    Context ctx;
    bool used = false;  // a context between two images is reset first
};

AstcCodec::AstcCodec(const BlockFormat& f, int threads, bool decode_only) : impl_(std::make_unique<Impl>()) {
    impl_->format = f;
    impl_->threads = unsigned(resolve_threads(threads));
    // (An encoding context never decodes blocks of another encoder: its
    // tables may hold only what texkit emits, as astcenc's own CLI does.)
    impl_->ctx = make_context(f, decode_only ? ASTCENC_FLG_DECOMPRESS_ONLY : ASTCENC_FLG_SELF_DECOMPRESS_ONLY, impl_->threads);
}

AstcCodec::~AstcCodec() = default;

std::vector<uint8_t> AstcCodec::encode(const uint8_t* rgba8, const float* rgba32, int w, int h) {
    Impl& m = *impl_;
    if (m.used)
        check(astcenc_compress_reset(m.ctx.get()), "reset");
    m.used = true;
    void* slice = m.format.hdr ? static_cast<void*>(const_cast<float*>(rgba32)) : const_cast<uint8_t*>(rgba8);
    astcenc_image image{unsigned(w), unsigned(h), 1, m.format.hdr ? ASTCENC_TYPE_F32 : ASTCENC_TYPE_U8, &slice};
    const astcenc_swizzle swizzle{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
    std::vector<uint8_t> out(m.format.level_bytes(w, h));
    on_threads(m.threads, [&](unsigned i) {
        return astcenc_compress_image(m.ctx.get(), &image, &swizzle, out.data(), out.size(), i);
    });
    return out;
}

void AstcCodec::decode(const uint8_t* blocks, size_t bytes, int w, int h, uint8_t* rgba8, float* rgba32) {
    Impl& m = *impl_;
    if (m.used)
        check(astcenc_decompress_reset(m.ctx.get()), "reset");
    m.used = true;
    void* slice = m.format.hdr ? static_cast<void*>(rgba32) : static_cast<void*>(rgba8);
    astcenc_image image{unsigned(w), unsigned(h), 1, m.format.hdr ? ASTCENC_TYPE_F32 : ASTCENC_TYPE_U8, &slice};
    const astcenc_swizzle swizzle{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
    on_threads(m.threads, [&](unsigned i) {
        return astcenc_decompress_image(m.ctx.get(), blocks, bytes, &image, &swizzle, i);
    });
}

void astc_decode(const BlockFormat& f, const uint8_t* blocks, size_t bytes, int w, int h, uint8_t* rgba8,
                 float* rgba32, int threads) {
    AstcCodec(f, threads, true).decode(blocks, bytes, w, h, rgba8, rgba32);
}

}  // namespace texkit
