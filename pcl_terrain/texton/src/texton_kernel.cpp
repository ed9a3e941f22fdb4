#include <pcl_terrain/texton/texton_kernel.h>

namespace pcl_terrain::texton {
bool textonKernelSupported(TextonKernel k) {
  return k != TextonKernel::Avx2 ||
         (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
}

TextonKernel resolveTextonKernel(TextonKernel k) {
  if (k == TextonKernel::Auto) k = TextonKernel::Avx2;
  return textonKernelSupported(k) ? k : TextonKernel::Portable;
}

}  // namespace pcl_terrain::texton
