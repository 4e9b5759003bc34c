#include "core/plan/memory_policy.h"

// <cstddef> pulls in <features.h> on glibc, which defines __GLIBC__: without a libc header
// first the test below is false and the policy silently compiles to nothing.
#include <cstddef>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ltlcg::plan {

void KeepFreedMemoryMapped() {
#if defined(__GLIBC__)
  // Blocks up to 32 MB (glibc's largest mmap threshold on 64-bit) come from the heap and go
  // back to it when freed; the heap gives memory back to the kernel only beyond 256 MB free.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace ltlcg::plan
