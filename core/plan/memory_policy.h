// Process-wide allocator policy for programs that plan again and again on large maps (the
// server, the CLI's benchmark): keep memory that a plan frees mapped, so the next plan reuses
// it instead of page-faulting it in afresh.
//
// Why: planning allocates O(cells) memory (a map's padded arrays, the product search's and the
// reverse searches' pages, the diagnosis's distance arrays; about 16 MB per array on a
// 2000 x 2000 map). By default glibc hands large freed blocks back to the
// kernel (blocks above its dynamic mmap threshold are unmapped on free, and a heap top above
// M_TRIM_THRESHOLD is trimmed), so every plan touches that memory for the first time again.
// On the VMs this runs on a first touch costs about 4 ms per MB, more than the search itself
// on the bench maps. With this policy the cost is paid once per process; the resident size
// stays at its high-water mark, which the server's request and session limits bound.
//
// Call once at the start of main(), before threads start. glibc only; elsewhere a no-op.
#pragma once

namespace ltlcg::plan {

void KeepFreedMemoryMapped();

}  // namespace ltlcg::plan
