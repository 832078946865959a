// The tools' operator new (bigpages.h).
#include "texkit/sys/bigpages.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TEXKIT_BIG_PAGES 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define TEXKIT_BIG_PAGES 0
#endif
#endif
#ifndef TEXKIT_BIG_PAGES
#define TEXKIT_BIG_PAGES 1
#endif

namespace texkit {

bool use_big_pages() {
#if TEXKIT_BIG_PAGES
    // (malloc's mmap threshold stays dynamic: fixed at kBigAllocation, every
    // band buffer of a streamed level was a fresh mapping to fault in again,
    // and mipgen's 8K run took 9% longer instead of 4% less.)
    return true;
#else
    return false;
#endif
}

}  // namespace texkit

#if TEXKIT_BIG_PAGES
namespace {

// The whole pages of [p, p + n), advised before their first touch. (An
// advice refused, as on a kernel without THP, leaves small pages.)
void advise(void* p, std::size_t n) {
    static const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
    const std::uintptr_t a = std::uintptr_t(p) & ~(page - 1);
    const std::uintptr_t end = (std::uintptr_t(p) + n + page - 1) & ~(page - 1);
    madvise(reinterpret_cast<void*>(a), end - a, MADV_HUGEPAGE);
}

void* allocate(std::size_t n) noexcept {
    void* p = std::malloc(n ? n : 1);
    if (p && n >= texkit::kBigAllocation)
        advise(p, n);
    return p;
}

void* allocate_or_throw(std::size_t n) {
    for (;;) {
        if (void* p = allocate(n))
            return p;
        std::new_handler h = std::get_new_handler();
        if (!h)
            throw std::bad_alloc();
        h();
    }
}

}  // namespace

void* operator new(std::size_t n) { return allocate_or_throw(n); }
void* operator new[](std::size_t n) { return allocate_or_throw(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif
