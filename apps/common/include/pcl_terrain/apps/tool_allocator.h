#pragma once
// The allocator policy of a tool run (issue 28, 31): a one-shot process touches each of its
// buffers once, so its cost is page faults. glibc's defaults map every block over 128 KiB afresh
// and give freed heap back at once: 6,400 faults (25 MiB, about a quarter of the CPU) for one
// 34,000-point ISPRS file through pcl_terrain_ground.

namespace pcl_terrain::apps {

/// \brief Sets the process's allocator for a tool run: blocks up to 256 MiB come from the heap
///        (not from fresh mappings), the heap grows 64 MiB at a time and is not trimmed below
///        256 MiB, and that heap is advised onto transparent huge pages (used where the kernel's
///        mode is "madvise" or "always"). Results do not change; only where memory comes from.
///        Called once, before anything is allocated in bulk (runGuarded() does it).
void configureToolAllocator();

}  // namespace pcl_terrain::apps
