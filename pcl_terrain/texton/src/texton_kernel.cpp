#include <pcl_terrain/texton/texton_kernel.h>

#include <pcl_terrain/common/enum_names.h>

namespace pcl_terrain::texton {
namespace {
constexpr EnumName<TextonKernel> kNames[] = {{TextonKernel::Auto, "auto"},
                                             {TextonKernel::Portable, "portable"},
                                             {TextonKernel::Avx2, "avx2"}};
}  // namespace

const char* toString(TextonKernel k) {
  return enumName(kNames, k, "auto");
}

bool textonKernelSupported(TextonKernel k) {
  return k != TextonKernel::Avx2 ||
         (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
}

TextonKernel resolveTextonKernel(TextonKernel k) {
  if (k == TextonKernel::Auto) k = TextonKernel::Avx2;
  return textonKernelSupported(k) ? k : TextonKernel::Portable;
}

}  // namespace pcl_terrain::texton
