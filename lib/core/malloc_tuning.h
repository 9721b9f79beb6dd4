// polyview core: keeps glibc from returning llvmpipe's large per-frame buffers to the kernel,
// which costs a page fault per page every frame in VMs (measured: docs/BENCHMARKS.md).
#pragma once

namespace pv {

// Call once at process start. POLYVIEW_NO_MALLOC_TUNING=1 in the environment turns it off (for
// the benchmark's baseline). Returns whether the tuning was applied.
bool keep_large_allocations();

}  // namespace pv
