#pragma once
/// \file batch_fft_kernel.h
/// \brief The batched Stockham FFT, templated on the lane count W; included by one translation unit
/// per instruction set (batch_fft_portable.cpp, batch_fft_avx2.cpp). Internal linkage throughout.
///
/// Pass with radix R over sub-transforms of span Ns (Stockham autosort, decimation in time):
///   for j in [0, n / R): v_r = x[j + r n / R] * w^(r (j mod Ns)), w = exp(-+2 pi i / (Ns R)),
///   y[(j div Ns) Ns R + (j mod Ns) + r Ns] = DFT_R(v)_r.
/// Each "element" is W floats: the same element of W independent transforms.

#include <pcl_terrain/texton/batch_fft.h>

#include "simd_lanes.h"

namespace pcl_terrain::texton {
namespace {

// GCC's two-vector __builtin_shuffle has no clang spelling with run-time masks; clang builds only
// the fuzz and sanitizer trees, so there an element-wise equivalent serves (GCC's code is
// unchanged).
#if defined(__clang__)
template <class V, class I>
inline V shuffleTwo(V a, V b, I mask) {
  constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(a[0]));
  V r = a;
  for (int k = 0; k < kLanes; ++k) r[k] = mask[k] < kLanes ? a[mask[k]] : b[mask[k] - kLanes];
  return r;
}
#define PCL_TERRAIN_SHUFFLE(a, b, mask) shuffleTwo(a, b, mask)
#else
#define PCL_TERRAIN_SHUFFLE(a, b, mask) __builtin_shuffle(a, b, mask)
#endif

template <int W>
struct BatchFftKernel {
  using L = Lanes<W>;
  using V = typename L::V;
  using I = typename L::I;

  // (a + ib)(c + id) written out, so every kernel rounds identically.
  __attribute__((always_inline)) static inline void cmul(V& re, V& im, V cr, V ci) {
    const V r = re * cr - im * ci;
    im = re * ci + im * cr;
    re = r;
  }

  // Outputs i and k of a radix step: a + b and a - b (the operands already read from v).
  __attribute__((always_inline)) static inline void sumAndDifference(V* re, V* im, int i, int k,
                                                                     V ar, V ai, V br, V bi) {
    re[i] = ar + br;
    im[i] = ai + bi;
    re[k] = ar - br;
    im[k] = ai - bi;
  }

  // v <- DFT_R(v) with exponent sign -1 (forward) or +1 (Inv); "j" below is the imaginary unit.
  template <int R, bool Inv>
  __attribute__((always_inline)) static inline void butterfly(V* re, V* im) {
    const float s = Inv ? 1.0f : -1.0f;
    if constexpr (R == 2) {
      sumAndDifference(re, im, 0, 1, re[0], im[0], re[1], im[1]);
    } else if constexpr (R == 3) {
      const float h = 0.866025403784438647f;  // sin(2 pi / 3)
      const V tr = re[1] + re[2], ti = im[1] + im[2];
      const V dr = re[1] - re[2], di = im[1] - im[2];
      const V mr = re[0] - tr * 0.5f, mi = im[0] - ti * 0.5f;
      // s j h d = (-s h di, s h dr)
      const V pr = di * (-s * h), pi = dr * (s * h);
      re[0] = re[0] + tr;
      im[0] = im[0] + ti;
      sumAndDifference(re, im, 1, 2, mr, mi, pr, pi);
    } else if constexpr (R == 4) {
      const V t0r = re[0] + re[2], t0i = im[0] + im[2];
      const V t1r = re[0] - re[2], t1i = im[0] - im[2];
      const V t2r = re[1] + re[3], t2i = im[1] + im[3];
      const V t3r = re[1] - re[3], t3i = im[1] - im[3];
      // s j t3 = (-s t3i, s t3r)
      const V ur = t3i * (-s), ui = t3r * s;
      sumAndDifference(re, im, 0, 2, t0r, t0i, t2r, t2i);
      sumAndDifference(re, im, 1, 3, t1r, t1i, ur, ui);
    } else {
      static_assert(R == 5, "radix 2, 3, 4 or 5");
      const float c1 = 0.309016994374947424f,
                  c2 = -0.809016994374947424f;  // cos(2 pi / 5), cos(4 pi / 5)
      const float s1 = 0.951056516295153572f,
                  s2 = 0.587785252292473129f;  // sin(2 pi / 5), sin(4 pi / 5)
      const V a1r = re[1] + re[4], a1i = im[1] + im[4], b1r = re[1] - re[4], b1i = im[1] - im[4];
      const V a2r = re[2] + re[3], a2i = im[2] + im[3], b2r = re[2] - re[3], b2i = im[2] - im[3];
      const V m1r = re[0] + a1r * c1 + a2r * c2, m1i = im[0] + a1i * c1 + a2i * c2;
      const V m2r = re[0] + a1r * c2 + a2r * c1, m2i = im[0] + a1i * c2 + a2i * c1;
      // n1 = s1 b1 + s2 b2, n2 = s2 b1 - s1 b2; then s j n = (-s n_i, s n_r)
      const V n1r = b1r * s1 + b2r * s2, n1i = b1i * s1 + b2i * s2;
      const V n2r = b1r * s2 - b2r * s1, n2i = b1i * s2 - b2i * s1;
      const V p1r = n1i * (-s), p1i = n1r * s, p2r = n2i * (-s), p2i = n2r * s;
      re[0] = re[0] + a1r + a2r;
      im[0] = im[0] + a1i + a2i;
      sumAndDifference(re, im, 1, 4, m1r, m1i, p1r, p1i);
      sumAndDifference(re, im, 2, 3, m2r, m2i, p2r, p2i);
    }
  }

  template <int R, bool Inv>
  static void pass(int n, int ns, const float* tw_re, const float* tw_im, const float* xr,
                   const float* xi, float* yr, float* yi) {
    const int m = n / R;
    for (int j0 = 0; j0 < m; j0 += ns)
      for (int k = 0; k < ns; ++k) {
        const int j = j0 + k;
        V re[R], im[R];
        for (int r = 0; r < R; ++r) {
          re[r] = L::load(xr + static_cast<std::ptrdiff_t>(j + r * m) * W);
          im[r] = L::load(xi + static_cast<std::ptrdiff_t>(j + r * m) * W);
        }
        if (ns > 1)
          for (int r = 1; r < R; ++r) {
            const int t = k * (R - 1) + r - 1;
            cmul(re[r], im[r], L::splat(tw_re[t]), L::splat(tw_im[t]));
          }
        butterfly<R, Inv>(re, im);
        const int d = j0 * R + k;
        for (int r = 0; r < R; ++r) {
          L::store(yr + static_cast<std::ptrdiff_t>(d + r * ns) * W, re[r]);
          L::store(yi + static_cast<std::ptrdiff_t>(d + r * ns) * W, im[r]);
        }
      }
  }

  template <bool Inv>
  static void transform(const BatchFftPlan& plan, float*& xr, float*& xi, float*& yr, float*& yi) {
    const int n = plan.size();
    for (const auto& st : plan.stages()) {
      const float* twr = plan.twiddleRe() + st.twiddle;
      const float* twi = plan.twiddleIm(Inv) + st.twiddle;
      switch (st.radix) {
        case 2:
          pass<2, Inv>(n, st.span, twr, twi, xr, xi, yr, yi);
          break;
        case 3:
          pass<3, Inv>(n, st.span, twr, twi, xr, xi, yr, yi);
          break;
        case 4:
          pass<4, Inv>(n, st.span, twr, twi, xr, xi, yr, yi);
          break;
        default:
          pass<5, Inv>(n, st.span, twr, twi, xr, xi, yr, yi);
          break;
      }
      float* t = xr;
      xr = yr;
      yr = t;
      t = xi;
      xi = yi;
      yi = t;
    }
  }

  // Copies transforms t0 .. t0 + lanes - 1 into the scratch (element-major, W floats per element),
  // zero beyond in_count and in unused lanes, multiplying by the factor if there is one.
  static void gather(const BatchFftIo& io, int n, int t0, int lanes, float* re, float* im) {
    const bool contiguous = io.in_lane == 1 && lanes == W && io.in_block % W == 0;
    const int count = io.in_count;
    for (int i = count; i < n; ++i) {
      L::store(re + static_cast<std::ptrdiff_t>(i) * W, V{});
      L::store(im + static_cast<std::ptrdiff_t>(i) * W, V{});
    }
    if (contiguous) {
      // Pointers in locals: the stores below could alias io's fields otherwise.
      const float *in_re = io.in_re + io.inOffset(t0),
                  *in_im = io.in_im ? io.in_im + io.inOffset(t0) : nullptr;
      const float *mul_re = io.mul_re ? io.mul_re + io.inOffset(t0) : nullptr,
                  *mul_im = mul_re ? io.mul_im + io.inOffset(t0) : nullptr;
      const std::ptrdiff_t elem = io.in_elem;
      if (mul_re && in_im) {
        for (int i = 0; i < count; ++i) {
          V r = L::load(in_re + i * elem), m = L::load(in_im + i * elem);
          cmul(r, m, L::load(mul_re + i * elem), L::load(mul_im + i * elem));
          L::store(re + static_cast<std::ptrdiff_t>(i) * W, r);
          L::store(im + static_cast<std::ptrdiff_t>(i) * W, m);
        }
      } else {
        for (int i = 0; i < count; ++i) {
          V r = L::load(in_re + i * elem), m = in_im ? L::load(in_im + i * elem) : V{};
          if (mul_re) cmul(r, m, L::load(mul_re + i * elem), L::load(mul_im + i * elem));
          L::store(re + static_cast<std::ptrdiff_t>(i) * W, r);
          L::store(im + static_cast<std::ptrdiff_t>(i) * W, m);
        }
      }
      return;
    }
    // Strided lanes (a transposing read): one lane at a time, each a sequential walk.
    for (int l = 0; l < W; ++l) {
      if (l >= lanes) {
        for (int i = 0; i < count; ++i) re[i * W + l] = im[i * W + l] = 0.0f;
        continue;
      }
      const std::ptrdiff_t base = io.inOffset(t0 + l);
      for (int i = 0; i < count; ++i) {
        const std::ptrdiff_t o = base + i * io.in_elem;
        float r = io.in_re[o], m = io.in_im ? io.in_im[o] : 0.0f;
        if (io.mul_re) {
          const float cr = io.mul_re[o], ci = io.mul_im[o];
          const float t = r * cr - m * ci;
          m = r * ci + m * cr;
          r = t;
        }
        re[i * W + l] = r;
        im[i * W + l] = m;
      }
    }
  }

  // src: W vectors (element e at src + e W, one float per lane); writes lane l's W elements to
  // out + base[l] + i.
  static void transposeStore(const float* src, float* out, const std::ptrdiff_t* base, int i) {
    V r[W];
    for (int e = 0; e < W; ++e) r[e] = L::load(src + e * W);
    if constexpr (W == 8) {
      const I lo{0, 8, 1, 9, 4, 12, 5, 13}, hi{2, 10, 3, 11, 6, 14, 7, 15};
      const I a{0, 1, 8, 9, 4, 5, 12, 13}, b{2, 3, 10, 11, 6, 7, 14, 15};
      const I low{0, 1, 2, 3, 8, 9, 10, 11}, high{4, 5, 6, 7, 12, 13, 14, 15};
      const V t0 = PCL_TERRAIN_SHUFFLE(r[0], r[1], lo), t1 = PCL_TERRAIN_SHUFFLE(r[0], r[1], hi);
      const V t2 = PCL_TERRAIN_SHUFFLE(r[2], r[3], lo), t3 = PCL_TERRAIN_SHUFFLE(r[2], r[3], hi);
      const V t4 = PCL_TERRAIN_SHUFFLE(r[4], r[5], lo), t5 = PCL_TERRAIN_SHUFFLE(r[4], r[5], hi);
      const V t6 = PCL_TERRAIN_SHUFFLE(r[6], r[7], lo), t7 = PCL_TERRAIN_SHUFFLE(r[6], r[7], hi);
      const V u0 = PCL_TERRAIN_SHUFFLE(t0, t2, a), u1 = PCL_TERRAIN_SHUFFLE(t0, t2, b);
      const V u2 = PCL_TERRAIN_SHUFFLE(t1, t3, a), u3 = PCL_TERRAIN_SHUFFLE(t1, t3, b);
      const V u4 = PCL_TERRAIN_SHUFFLE(t4, t6, a), u5 = PCL_TERRAIN_SHUFFLE(t4, t6, b);
      const V u6 = PCL_TERRAIN_SHUFFLE(t5, t7, a), u7 = PCL_TERRAIN_SHUFFLE(t5, t7, b);
      L::store(out + base[0] + i, PCL_TERRAIN_SHUFFLE(u0, u4, low));
      L::store(out + base[1] + i, PCL_TERRAIN_SHUFFLE(u1, u5, low));
      L::store(out + base[2] + i, PCL_TERRAIN_SHUFFLE(u2, u6, low));
      L::store(out + base[3] + i, PCL_TERRAIN_SHUFFLE(u3, u7, low));
      L::store(out + base[4] + i, PCL_TERRAIN_SHUFFLE(u0, u4, high));
      L::store(out + base[5] + i, PCL_TERRAIN_SHUFFLE(u1, u5, high));
      L::store(out + base[6] + i, PCL_TERRAIN_SHUFFLE(u2, u6, high));
      L::store(out + base[7] + i, PCL_TERRAIN_SHUFFLE(u3, u7, high));
    } else {
      static_assert(W == 4, "4 or 8 lanes");
      const I lo{0, 4, 1, 5}, hi{2, 6, 3, 7}, a{0, 1, 4, 5}, b{2, 3, 6, 7};
      const V t0 = PCL_TERRAIN_SHUFFLE(r[0], r[1], lo), t1 = PCL_TERRAIN_SHUFFLE(r[0], r[1], hi);
      const V t2 = PCL_TERRAIN_SHUFFLE(r[2], r[3], lo), t3 = PCL_TERRAIN_SHUFFLE(r[2], r[3], hi);
      L::store(out + base[0] + i, PCL_TERRAIN_SHUFFLE(t0, t2, a));
      L::store(out + base[1] + i, PCL_TERRAIN_SHUFFLE(t0, t2, b));
      L::store(out + base[2] + i, PCL_TERRAIN_SHUFFLE(t1, t3, a));
      L::store(out + base[3] + i, PCL_TERRAIN_SHUFFLE(t1, t3, b));
    }
  }

  static void scatter(const BatchFftIo& io, int t0, int lanes, const float* re, const float* im) {
    const int first = io.out_first, count = io.out_count;
    if (io.out_lane == 1 && lanes == W && io.out_block % W == 0) {
      float* out_re = io.out_re + io.outOffset(t0);
      float* out_im = io.out_im ? io.out_im + io.outOffset(t0) : nullptr;
      const std::ptrdiff_t elem = io.out_elem;
      for (int i = 0; i < count; ++i)
        L::store(out_re + i * elem, L::load(re + static_cast<std::ptrdiff_t>(first + i) * W));
      if (out_im)
        for (int i = 0; i < count; ++i)
          L::store(out_im + i * elem, L::load(im + static_cast<std::ptrdiff_t>(first + i) * W));
      return;
    }
    int done = 0;
    if (io.out_elem == 1 && lanes == W) {
      // Transposing write, W x W floats at a time in registers (the inverse's first pass).
      std::ptrdiff_t base[W];
      for (int l = 0; l < W; ++l) base[l] = io.outOffset(t0 + l);
      for (; done + W <= count; done += W) {
        transposeStore(re + static_cast<std::ptrdiff_t>(first + done) * W, io.out_re, base, done);
        if (io.out_im)
          transposeStore(im + static_cast<std::ptrdiff_t>(first + done) * W, io.out_im, base, done);
      }
    }
    for (int l = 0; l < lanes; ++l) {
      const std::ptrdiff_t base = io.outOffset(t0 + l);
      for (int i = done; i < count; ++i) {
        const std::ptrdiff_t o = base + i * io.out_elem;
        io.out_re[o] = re[(first + i) * W + l];
        if (io.out_im) io.out_im[o] = im[(first + i) * W + l];
      }
    }
  }

  static void run(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io, float* scratch) {
    const int n = plan.size();
    const std::ptrdiff_t plane = static_cast<std::ptrdiff_t>(n) * W;
    for (int t0 = 0; t0 < io.transforms; t0 += W) {
      const int lanes = io.transforms - t0 < W ? io.transforms - t0 : W;
      float *xr = scratch, *xi = scratch + plane, *yr = scratch + 2 * plane,
            *yi = scratch + 3 * plane;
      gather(io, n, t0, lanes, xr, xi);
      if (inverse)
        transform<true>(plan, xr, xi, yr, yi);
      else
        transform<false>(plan, xr, xi, yr, yi);
      scatter(io, t0, lanes, xr, xi);
    }
  }
};

}  // namespace
}  // namespace pcl_terrain::texton
