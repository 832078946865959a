// Transparent huge pages for the tools' big buffers. A tool's pixels,
// levels and triangles live in allocations of many MiB that are written
// once, front to back; in 4 KiB pages each one costs a page fault per 4 KiB
// and a TLB miss per page touched. On this project's 2-core VM, a
// million-triangle OBJ's read took 0.57 s in small pages and 0.14-0.35 s
// with glibc's hugetlb tunable (bench/README.md, "Huge pages").
//
// Linking this module replaces the global operator new: an allocation of
// kBigAllocation bytes or more is advised MADV_HUGEPAGE as malloc returns
// it, before anything touches it, so the kernel backs its pages with 2 MiB
// ones where it can ("madvise" mode, Debian's default): a fresh mapping at
// once, memory malloc reuses where it next faults in. Smaller ones are
// malloc's as before. Nothing else changes: the same bytes come out. Not
// under the sanitizers, which own operator new.
#pragma once

#include <cstddef>

namespace texkit {

constexpr std::size_t kBigAllocation = std::size_t(4) << 20;

// run_tool calls it first: calling it links the module into a tool. True
// when the replacement operator new is in force (false under a sanitizer).
bool use_big_pages();

}  // namespace texkit
