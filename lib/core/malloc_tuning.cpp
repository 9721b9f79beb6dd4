#include "core/malloc_tuning.h"

#include <malloc.h>

#include <cstdlib>

namespace pv {

bool keep_large_allocations() {
  if (const char* off = std::getenv("POLYVIEW_NO_MALLOC_TUNING"); off && *off && *off != '0') return false;
  mallopt(M_MMAP_MAX, 0);              // large blocks from the heap, not fresh mmaps
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // never trim the heap top back to the kernel
  mallopt(M_TOP_PAD, 64 << 20);        // grow the heap in 64 MiB steps
  return true;
}

}  // namespace pv
