#pragma once
/// \file batch_fft.h
/// \brief Many independent 1-D complex FFTs of one length at once, vectorised across the
/// transforms (lanes = transforms), reading and writing strided split real/imaginary arrays.

#include <pcl_terrain/texton/texton_kernel.h>

#include <cstddef>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Mixed-radix (4, 2, 3, 5) Stockham plan for one transform length.
///
/// Why our own FFT: kissfft (Eigen's unsupported FFT) runs one transform at a time in scalar code;
/// a 2-D transform is hundreds of independent 1-D transforms, which vectorise perfectly across
/// transforms with no shuffles (each lane is one transform), and the strided load/store of the
/// 2-D passes (transposes, zero padding, cropping, the spectrum product) fuses into the copy in and
/// out of the per-batch scratch.
class BatchFftPlan {
 public:
  /// \brief One radix pass: butterflies of `radix` points combining sub-transforms of `span`
  /// points.
  struct Stage {
    int radix = 0;  ///< \brief 2, 3, 4 or 5
    int span = 0;   ///< \brief length of the sub-transforms already combined (1 for the first pass)
    std::size_t twiddle = 0;  ///< \brief offset of this pass's span * (radix - 1) twiddles
  };

  /// \brief Plan for length n. \throws std::invalid_argument unless n >= 1 has no prime factor
  /// above 5.
  explicit BatchFftPlan(int n);

  /// \brief True if n >= 1 has no prime factor above 5.
  static bool supports(int n);
  /// \brief Transform length [samples].
  int size() const { return n_; }
  /// \brief The passes, in execution order.
  const std::vector<Stage>& stages() const { return stages_; }
  /// \brief Twiddle real parts, cos(2 pi k r / (span radix)), per stage at Stage::twiddle + k
  /// (radix - 1) + r - 1.
  const float* twiddleRe() const { return tw_re_.data(); }
  /// \brief Twiddle imaginary parts: -sin(...) for the forward, +sin(...) for the inverse
  /// transform.
  const float* twiddleIm(bool inverse) const {
    return inverse ? tw_im_inv_.data() : tw_im_fwd_.data();
  }

 private:
  int n_ = 0;
  std::vector<Stage> stages_;
  std::vector<float> tw_re_, tw_im_fwd_, tw_im_inv_;
};

/// \brief Where a batch of transforms reads and writes. Element i of transform t lives at
/// base[lane_offset(t) + i * elem] (strides in floats), lane_offset(t) = t * lane, or with
/// blocks of B transforms (in_block / out_block = B > 0) (t / B) * block_stride + (t % B) * lane;
/// real and imaginary parts in separate arrays.
///
/// Why blocks: a 2-D spectrum stored [kx][8 ky] per block of 8 ky makes each batch's read one
/// sequential stream instead of nx strided 32-byte pieces (the inverse's first pass reads the
/// image spectrum and one kernel spectrum per pair, 2.6 MB each at 576 x 576).
struct BatchFftIo {
  int transforms = 0;            ///< \brief number of independent transforms
  const float* in_re = nullptr;  ///< \brief input real parts
  const float* in_im = nullptr;  ///< \brief input imaginary parts; nullptr: all zero (real input)
  /// \brief optional factor (input layout) multiplied into the input as it is read
  const float* mul_re = nullptr;
  const float* mul_im = nullptr;  ///< \brief imaginary parts of the factor (required with mul_re)
  std::ptrdiff_t in_lane = 0;     ///< \brief input stride between transforms [floats]
  std::ptrdiff_t in_elem = 0;     ///< \brief input stride between elements [floats]
  int in_count = 0;             ///< \brief elements i >= in_count are taken as zero and never read
  float* out_re = nullptr;      ///< \brief output real parts
  float* out_im = nullptr;      ///< \brief output imaginary parts; nullptr: not written
  std::ptrdiff_t out_lane = 0;  ///< \brief output stride between transforms [floats]
  std::ptrdiff_t out_elem = 0;  ///< \brief output stride between written elements [floats]
  /// \brief first element written; element i goes to (i - out_first) * out_elem
  int out_first = 0;
  int out_count = 0;  ///< \brief number of elements written
  int in_block = 0;   ///< \brief transforms per input block (a multiple of 8), 0: no blocks
  std::ptrdiff_t in_block_stride = 0;  ///< \brief input stride between blocks [floats]
  int out_block = 0;  ///< \brief transforms per output block (a multiple of 8), 0: no blocks
  std::ptrdiff_t out_block_stride = 0;  ///< \brief output stride between blocks [floats]

  /// \brief Offset of transform t's element 0 in the input [floats].
  std::ptrdiff_t inOffset(int t) const {
    return in_block ? (t / in_block) * in_block_stride + (t % in_block) * in_lane : t * in_lane;
  }
  /// \brief Offset of transform t's element 0 in the output [floats].
  std::ptrdiff_t outOffset(int t) const {
    return out_block ? (t / out_block) * out_block_stride + (t % out_block) * out_lane
                     : t * out_lane;
  }

  /// \brief A batch reading transforms x count elements of (re, im) at the given strides [floats].
  static BatchFftIo reading(int transforms, const float* re, const float* im, std::ptrdiff_t lane,
                            std::ptrdiff_t elem, int count) {
    BatchFftIo io;
    io.transforms = transforms;
    io.in_re = re;
    io.in_im = im;
    io.in_lane = lane;
    io.in_elem = elem;
    io.in_count = count;
    return io;
  }
  /// \brief Sets where elements [first, first + count) go (strides in floats); returns *this.
  BatchFftIo& writing(float* re, float* im, std::ptrdiff_t lane, std::ptrdiff_t elem, int first,
                      int count) {
    out_re = re;
    out_im = im;
    out_lane = lane;
    out_elem = elem;
    out_first = first;
    out_count = count;
    return *this;
  }
};

/// \brief Runs io.transforms unscaled DFTs of plan.size() points: X[k] = sum_i x[i] exp(-+2 pi j i
/// k / n) (minus forward, plus inverse; no 1/n). Input and output must not overlap. \throws
/// std::invalid_argument when the element ranges fall outside [0, plan.size()].
void batchFft(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io,
              TextonKernel kernel = TextonKernel::Auto);

namespace detail {
/// \brief The portable kernel behind batchFft (4 lanes); scratch holds 4 * plan.size() * 4 floats.
void batchFftPortable(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io, float* scratch);
/// \brief The AVX2 kernel behind batchFft (8 lanes); scratch holds 4 * plan.size() * 8 floats.
void batchFftAvx2(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io, float* scratch);
}  // namespace detail

}  // namespace pcl_terrain::texton
