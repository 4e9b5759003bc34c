// The allocator policy really reaches glibc: after it, a large block comes from the heap (not
// a fresh mmap) and freeing it keeps the memory mapped for the next plan.
#include "core/plan/memory_policy.h"

#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "gtest/gtest.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// Under AddressSanitizer or ThreadSanitizer malloc is the sanitizer's own allocator, which
// ignores mallopt and reports nothing through mallinfo2.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LTLCG_SANITIZER_MALLOC 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define LTLCG_SANITIZER_MALLOC 1
#endif
#endif

namespace ltlcg::plan {
namespace {

#if defined(__GLIBC__)
TEST(MemoryPolicy, LargeBlocksStayInTheHeapAfterFree) {
#if defined(LTLCG_SANITIZER_MALLOC)
  GTEST_SKIP() << "the sanitizer's allocator replaces glibc's malloc";
#endif
  KeepFreedMemoryMapped();
  constexpr std::size_t kBlock = 16u << 20;  // a plan's scratch on a 1000 x 1000 map
  const struct mallinfo2 before = mallinfo2();
  void* block = std::malloc(kBlock);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBlock);
  const struct mallinfo2 held = mallinfo2();
  EXPECT_EQ(held.hblks, before.hblks) << "a 16 MB block was mmapped: the policy is not applied";
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  // Not trimmed: the freed block is still part of the heap's arena.
  EXPECT_GE(after.arena, held.arena);
  EXPECT_GE(after.fordblks, kBlock);
}
#endif

}  // namespace
}  // namespace ltlcg::plan
