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

template <int W>
struct BatchFftKernel {
  using L = Lanes<W>;
  using V = typename L::V;

  // (a + ib)(c + id) written out, so every kernel rounds identically.
  __attribute__((always_inline)) static inline void cmul(V& re, V& im, V cr, V ci) {
    const V r = re * cr - im * ci;
    im = re * ci + im * cr;
    re = r;
  }

  // v <- DFT_R(v) with exponent sign -1 (forward) or +1 (Inv); "j" below is the imaginary unit.
  template <int R, bool Inv>
  __attribute__((always_inline)) static inline void butterfly(V* re, V* im) {
    const float s = Inv ? 1.0f : -1.0f;
    if constexpr (R == 2) {
      const V ar = re[0] - re[1], ai = im[0] - im[1];
      re[0] = re[0] + re[1];
      im[0] = im[0] + im[1];
      re[1] = ar;
      im[1] = ai;
    } else if constexpr (R == 3) {
      const float h = 0.866025403784438647f;  // sin(2 pi / 3)
      const V tr = re[1] + re[2], ti = im[1] + im[2];
      const V dr = re[1] - re[2], di = im[1] - im[2];
      const V mr = re[0] - tr * 0.5f, mi = im[0] - ti * 0.5f;
      // s j h d = (-s h di, s h dr)
      const V pr = di * (-s * h), pi = dr * (s * h);
      re[0] = re[0] + tr;
      im[0] = im[0] + ti;
      re[1] = mr + pr;
      im[1] = mi + pi;
      re[2] = mr - pr;
      im[2] = mi - pi;
    } else if constexpr (R == 4) {
      const V t0r = re[0] + re[2], t0i = im[0] + im[2];
      const V t1r = re[0] - re[2], t1i = im[0] - im[2];
      const V t2r = re[1] + re[3], t2i = im[1] + im[3];
      const V t3r = re[1] - re[3], t3i = im[1] - im[3];
      // s j t3 = (-s t3i, s t3r)
      const V ur = t3i * (-s), ui = t3r * s;
      re[0] = t0r + t2r;
      im[0] = t0i + t2i;
      re[2] = t0r - t2r;
      im[2] = t0i - t2i;
      re[1] = t1r + ur;
      im[1] = t1i + ui;
      re[3] = t1r - ur;
      im[3] = t1i - ui;
    } else {
      static_assert(R == 5, "radix 2, 3, 4 or 5");
      const float c1 = 0.309016994374947424f, c2 = -0.809016994374947424f;  // cos(2 pi / 5), cos(4 pi / 5)
      const float s1 = 0.951056516295153572f, s2 = 0.587785252292473129f;   // sin(2 pi / 5), sin(4 pi / 5)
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
      re[1] = m1r + p1r;
      im[1] = m1i + p1i;
      re[4] = m1r - p1r;
      im[4] = m1i - p1i;
      re[2] = m2r + p2r;
      im[2] = m2i + p2i;
      re[3] = m2r - p2r;
      im[3] = m2i - p2i;
    }
  }

  template <int R, bool Inv>
  static void pass(int n, int ns, const float* tw_re, const float* tw_im, const float* xr, const float* xi, float* yr,
                   float* yi) {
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
        case 2: pass<2, Inv>(n, st.span, twr, twi, xr, xi, yr, yi); break;
        case 3: pass<3, Inv>(n, st.span, twr, twi, xr, xi, yr, yi); break;
        case 4: pass<4, Inv>(n, st.span, twr, twi, xr, xi, yr, yi); break;
        default: pass<5, Inv>(n, st.span, twr, twi, xr, xi, yr, yi); break;
      }
      float* t = xr; xr = yr; yr = t;
      t = xi; xi = yi; yi = t;
    }
  }

  // Copies transforms t0 .. t0 + lanes - 1 into the scratch (element-major, W floats per element),
  // zero beyond in_count and in unused lanes, multiplying by the factor if there is one.
  static void gather(const BatchFftIo& io, int n, int t0, int lanes, float* re, float* im) {
    const bool contiguous = io.in_lane == 1 && lanes == W;
    const int count = io.in_count;
    for (int i = count; i < n; ++i) {
      L::store(re + static_cast<std::ptrdiff_t>(i) * W, V{});
      L::store(im + static_cast<std::ptrdiff_t>(i) * W, V{});
    }
    if (contiguous) {
      for (int i = 0; i < count; ++i) {
        const std::ptrdiff_t o = t0 + i * io.in_elem;
        V r = L::load(io.in_re + o), m = io.in_im ? L::load(io.in_im + o) : V{};
        if (io.mul_re) cmul(r, m, L::load(io.mul_re + o), L::load(io.mul_im + o));
        L::store(re + static_cast<std::ptrdiff_t>(i) * W, r);
        L::store(im + static_cast<std::ptrdiff_t>(i) * W, m);
      }
      return;
    }
    // Strided lanes (a transposing read): one lane at a time, each a sequential walk.
    for (int l = 0; l < W; ++l) {
      if (l >= lanes) {
        for (int i = 0; i < count; ++i) re[i * W + l] = im[i * W + l] = 0.0f;
        continue;
      }
      const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(t0 + l) * io.in_lane;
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

  static void scatter(const BatchFftIo& io, int t0, int lanes, const float* re, const float* im) {
    const int first = io.out_first, count = io.out_count;
    if (io.out_lane == 1 && lanes == W) {
      for (int i = 0; i < count; ++i) {
        const std::ptrdiff_t o = t0 + i * io.out_elem, s = static_cast<std::ptrdiff_t>(first + i) * W;
        L::store(io.out_re + o, L::load(re + s));
        if (io.out_im) L::store(io.out_im + o, L::load(im + s));
      }
      return;
    }
    for (int l = 0; l < lanes; ++l) {
      const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(t0 + l) * io.out_lane;
      for (int i = 0; i < count; ++i) {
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
      float *xr = scratch, *xi = scratch + plane, *yr = scratch + 2 * plane, *yi = scratch + 3 * plane;
      gather(io, n, t0, lanes, xr, xi);
      if (inverse) transform<true>(plan, xr, xi, yr, yi);
      else transform<false>(plan, xr, xi, yr, yi);
      scatter(io, t0, lanes, xr, xi);
    }
  }
};

}  // namespace
}  // namespace pcl_terrain::texton
