// The tools' allocator policy (apps/common tool_allocator.h): a tool run's large blocks come from
// a heap that is kept and advised onto transparent huge pages, not from fresh mappings that fault
// page by page (6,433 faults for one ISPRS file before, 889 after; docs/PERFORMANCE.md).
#include <pcl_terrain/apps/tool_allocator.h>

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

/// \brief The /proc/self/smaps entry of the mapping holding \a address: its header line and its
///        VmFlags line ("" when not found).
std::pair<std::string, std::string> mappingOf(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line, header;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-' &&
        line.find(' ') != std::string::npos && line.find(':') > line.find(' ')) {
      header = line;
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return {header, line};
  }
  return {"", ""};
}

TEST(ToolAllocator, LargeBlocksComeFromAKeptHeapAdvisedOntoHugePages) {
  pcl_terrain::apps::configureToolAllocator();
  // 8 MiB: glibc's default threshold (128 KiB) would map it on its own.
  const std::size_t mapped_before = mallinfo2().hblks;
  void* block = std::malloc(8u << 20);
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(mallinfo2().hblks, mapped_before) << "an 8 MiB block got a mapping of its own";
  // Its middle: the advice starts at the first 2 MiB boundary of the heap's new part.
  const auto [header, flags] = mappingOf(static_cast<char*>(block) + (4u << 20));
  EXPECT_NE(header.find("[heap]"), std::string::npos) << "the block lies in: " << header;
  if (std::filesystem::exists("/sys/kernel/mm/transparent_hugepage")) {
    // VmFlags "hg": the mapping is advised (MADV_HUGEPAGE), whatever the kernel's THP mode.
    EXPECT_NE((flags + " ").find(" hg "), std::string::npos) << flags;
  }
  // Freed, it stays in the heap (not trimmed): the next tool-sized block faults no page again.
  std::free(block);
  EXPECT_GE(mallinfo2().fordblks, 8u << 20);
}

}  // namespace
