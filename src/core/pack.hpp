#pragma once
// Packs of W lanes for core/lanes.hpp: Pack<W> (W doubles in a GCC vector), its mask Mask<W>,
// and VecPack<W> (W 3-vectors as three packs), with the operations of Vec3 written component by
// component exactly as in core/vec3.hpp — so each lane of a result is the bits the Vec3
// expression gives. Every operation is an elementwise IEEE operation (no contraction:
// -ffp-contract=off). W = 4 is one AVX register (two SSE2 registers on a plain x86-64 build),
// W = 8 one AVX-512 register; on any other target the compiler lowers the same vectors to
// what it has. x86 instructions are used only in guarded fast paths with a plain C++ fallback.
//
// kPackWidth is the width the engine's force loop uses on this build: GRANLAB_PACK_WIDTH when
// the build sets it, else 4 with AVX and 1 (the one-contact law) without, where a pack costs
// more than its lanes one at a time. A build of 8 lanes (one AVX-512 register) throughout is
// made on request only: on the AVX-512 machines measured it was slower than 4 with large
// tables (docs/benchmark.md); kWidePackWidth (below) lets the pair pass run 8 lanes over
// blocks of 4.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

#if defined(__x86_64__) && (defined(__AVX__) || defined(__SSE2__))
#include <immintrin.h>
#define GRANLAB_PACK_X86 1
#endif

namespace granlab {

#if defined(GRANLAB_PACK_WIDTH)
inline constexpr int kPackWidth = GRANLAB_PACK_WIDTH;
#elif defined(__AVX__)
inline constexpr int kPackWidth = 4;
#else
inline constexpr int kPackWidth = 1;
#endif
static_assert(kPackWidth == 1 || kPackWidth == 4 || kPackWidth == 8, "pack width: 1, 4 or 8");
// The widest pack the pair pass may run over tables of kPackWidth-wide blocks: two blocks of 4
// at once (8 lanes, one register) where the CPU has AVX-512, else kPackWidth (and always with
// the CMake option GRANLAB_WIDE_PACKS=OFF, for a CPU whose 512-bit work is slow). The engine's
// pair pass runs on it (engine/forces.cpp).
#if defined(__AVX512F__) && !defined(GRANLAB_NO_WIDE_PACKS)
inline constexpr int kWidePackWidth = kPackWidth == 4 ? 8 : kPackWidth;
#else
inline constexpr int kWidePackWidth = kPackWidth;
#endif

namespace pack_detail {
template <int W>
struct Vectors;
template <>
struct Vectors<4> {
  typedef double d __attribute__((vector_size(32)));
  typedef std::int64_t i __attribute__((vector_size(32)));
};
template <>
struct Vectors<8> {
  typedef double d __attribute__((vector_size(64)));
  typedef std::int64_t i __attribute__((vector_size(64)));
};
template <int W>
using D = typename Vectors<W>::d;
template <int W>
using I = typename Vectors<W>::i;

// {f(0), f(1), ..., f(W-1)} as one vector initialiser (no lane-by-lane stores).
template <int W, class F, int... L>
[[gnu::always_inline]] inline D<W> make(F&& f, std::integer_sequence<int, L...>) {
  return D<W>{f(L)...};
}
}  // namespace pack_detail

// W lanes of a condition (all bits set = true).
template <int W>
struct Mask {
  pack_detail::I<W> m;
  Mask() : m{} {}
  explicit Mask(bool b) : m{} { if (b) m = ~m; }
  Mask(pack_detail::I<W> bits) : m(bits) {}
  // Lane l set ⇔ bit l set (one instruction where the CPU has it: the sign bits of the lanes).
  [[gnu::always_inline]] int bits() const {
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
    if constexpr (W == 4) return _mm256_movemask_pd((__m256d)m);
#endif
#if defined(GRANLAB_PACK_X86) && defined(__AVX512DQ__)
    if constexpr (W == 8) return static_cast<int>(_mm512_movepi64_mask((__m512i)m));
#endif
    int b = 0;
    for (int l = 0; l < W; ++l) b |= (m[l] != 0 ? 1 : 0) << l;
    return b;
  }
  [[gnu::always_inline]] bool operator[](int l) const { return m[l] != 0; }
};
template <int W>
[[gnu::always_inline]] inline Mask<W> operator&&(const Mask<W>& a, const Mask<W>& b) { return {a.m & b.m}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator||(const Mask<W>& a, const Mask<W>& b) { return {a.m | b.m}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator!(const Mask<W>& a) { return {~a.m}; }

// W doubles.
template <int W>
struct Pack {
  static constexpr int width = W;
  pack_detail::D<W> v;
  Pack() : v{} {}
  Pack(double s) : v(pack_detail::D<W>{} + s) {}  // broadcast (implicit, as a double literal in a formula)
  explicit Pack(pack_detail::D<W> d) : v(d) {}
  // The pack {f(0), ..., f(W-1)}.
  template <class F>
  [[gnu::always_inline]] static Pack from_lanes(F&& f) {
    return Pack(pack_detail::make<W>(f, std::make_integer_sequence<int, W>{}));
  }
  [[gnu::always_inline]] double operator[](int l) const { return v[l]; }
  [[gnu::always_inline]] Pack& operator+=(const Pack& o) { v += o.v; return *this; }
  [[gnu::always_inline]] Pack& operator-=(const Pack& o) { v -= o.v; return *this; }
  [[gnu::always_inline]] Pack& operator*=(const Pack& o) { v *= o.v; return *this; }
};
using Pack4 = Pack<4>;
using Pack8 = Pack<8>;
using Mask4 = Mask<4>;
using Mask8 = Mask<8>;

template <int W>
[[gnu::always_inline]] inline Pack<W> operator+(const Pack<W>& a, const Pack<W>& b) { return Pack<W>(a.v + b.v); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator-(const Pack<W>& a, const Pack<W>& b) { return Pack<W>(a.v - b.v); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator*(const Pack<W>& a, const Pack<W>& b) { return Pack<W>(a.v * b.v); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator/(const Pack<W>& a, const Pack<W>& b) { return Pack<W>(a.v / b.v); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator-(const Pack<W>& a) { return Pack<W>(-a.v); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator+(double a, const Pack<W>& b) { return Pack<W>(a) + b; }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator-(double a, const Pack<W>& b) { return Pack<W>(a) - b; }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator*(double a, const Pack<W>& b) { return Pack<W>(a) * b; }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator/(double a, const Pack<W>& b) { return Pack<W>(a) / b; }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator+(const Pack<W>& a, double b) { return a + Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator-(const Pack<W>& a, double b) { return a - Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator*(const Pack<W>& a, double b) { return a * Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Pack<W> operator/(const Pack<W>& a, double b) { return a / Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator<(const Pack<W>& a, const Pack<W>& b) { return {a.v < b.v}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator<=(const Pack<W>& a, const Pack<W>& b) { return {a.v <= b.v}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator>(const Pack<W>& a, const Pack<W>& b) { return {a.v > b.v}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator>=(const Pack<W>& a, const Pack<W>& b) { return {a.v >= b.v}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator==(const Pack<W>& a, const Pack<W>& b) { return {a.v == b.v}; }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator<(const Pack<W>& a, double b) { return a < Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator<=(const Pack<W>& a, double b) { return a <= Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator>(const Pack<W>& a, double b) { return a > Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator>=(const Pack<W>& a, double b) { return a >= Pack<W>(b); }
template <int W>
[[gnu::always_inline]] inline Mask<W> operator==(const Pack<W>& a, double b) { return a == Pack<W>(b); }

// W 3-vectors, as three packs.
template <int W>
struct VecPack {
  Pack<W> x, y, z;

  [[gnu::always_inline]] VecPack& operator+=(const VecPack& o) { x += o.x; y += o.y; z += o.z; return *this; }
  [[gnu::always_inline]] VecPack& operator-=(const VecPack& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  [[gnu::always_inline]] VecPack& operator*=(const Pack<W>& s) { x *= s; y *= s; z *= s; return *this; }
};
using Vec3x4 = VecPack<4>;
using Vec3x8 = VecPack<8>;

template <int W>
struct Lanes<Pack<W>> {
  using Vec = VecPack<W>;
  using Mask = granlab::Mask<W>;
  static constexpr int width = W;
};
template <int W>
struct ScalarOfVec<VecPack<W>> {
  using type = Pack<W>;
};

template <int W>
[[gnu::always_inline]] inline VecPack<W> operator+(VecPack<W> a, const VecPack<W>& b) { return a += b; }
template <int W>
[[gnu::always_inline]] inline VecPack<W> operator-(VecPack<W> a, const VecPack<W>& b) { return a -= b; }
template <int W>
[[gnu::always_inline]] inline VecPack<W> operator-(const VecPack<W>& a) { return {-a.x, -a.y, -a.z}; }
template <int W>
[[gnu::always_inline]] inline VecPack<W> operator*(VecPack<W> a, const Pack<W>& s) { return a *= s; }
template <int W>
[[gnu::always_inline]] inline VecPack<W> operator*(const Pack<W>& s, VecPack<W> a) { return a *= s; }
template <int W>
[[gnu::always_inline]] inline VecPack<W> operator*(VecPack<W> a, double s) { return a *= Pack<W>(s); }
template <int W>
[[gnu::always_inline]] inline VecPack<W> operator*(double s, VecPack<W> a) { return a *= Pack<W>(s); }

template <int W>
[[gnu::always_inline]] inline Pack<W> dot(const VecPack<W>& a, const VecPack<W>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <int W>
[[gnu::always_inline]] inline VecPack<W> cross(const VecPack<W>& a, const VecPack<W>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <int W>
[[gnu::always_inline]] inline Pack<W> norm2(const VecPack<W>& a) { return dot(a, a); }

// --- the shims of core/lanes.hpp for packs ----------------------------------------------------
template <int W>
struct MaskOps<Mask<W>> {
  [[gnu::always_inline]] static bool any(const Mask<W>& m) { return m.bits() != 0; }
  [[gnu::always_inline]] static bool all(const Mask<W>& m) { return m.bits() == (1 << W) - 1; }
  template <class F>
  [[gnu::always_inline]] static void for_each(const Mask<W>& m, F& f) {
    const int b = m.bits();
    if (b == 0) return;
    for (int l = 0; l < W; ++l)
      if (b & (1 << l)) f(l);
  }
};
template <int W>
struct LaneOps<Pack<W>> {
  [[gnu::always_inline]] static Pack<W> select(const Mask<W>& m, const Pack<W>& a, const Pack<W>& b) {
    return Pack<W>(m.m ? a.v : b.v);
  }
  [[gnu::always_inline]] static Pack<W> sqrt(const Pack<W>& a) {  // correctly rounded, as std::sqrt
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
    if constexpr (W == 4) return Pack<W>((pack_detail::D<W>)_mm256_sqrt_pd((__m256d)a.v));
#endif
#if defined(GRANLAB_PACK_X86) && defined(__AVX512F__)
    if constexpr (W == 8)  // (the masked form: GCC 12 warns on _mm512_sqrt_pd's undefined source)
      return Pack<W>((pack_detail::D<W>)_mm512_mask_sqrt_pd((__m512d)a.v, 0xFF, (__m512d)a.v));
#endif
    return Pack<W>::from_lanes([&](int l) { return std::sqrt(a.v[l]); });
  }
  [[gnu::always_inline]] static Pack<W> abs(const Pack<W>& a) {  // clears the sign bit, as std::abs
    const pack_detail::I<W> magnitude = ~(pack_detail::I<W>{} + INT64_MIN);
    return Pack<W>((pack_detail::D<W>)((pack_detail::I<W>)a.v & magnitude));
  }
  [[gnu::always_inline]] static Pack<W> copysign(const Pack<W>& magnitude, const Pack<W>& sign) {
    const pack_detail::I<W> bit = pack_detail::I<W>{} + INT64_MIN;
    const pack_detail::I<W> m = (pack_detail::I<W>)magnitude.v & ~bit;
    const pack_detail::I<W> s = (pack_detail::I<W>)sign.v & bit;
    return Pack<W>((pack_detail::D<W>)(m | s));
  }
  [[gnu::always_inline]] static double lane(const Pack<W>& a, int l) { return a.v[l]; }
  [[gnu::always_inline]] static void set_lane(Pack<W>& a, int l, double value) { a.v[l] = value; }
};
template <int W>
struct LaneOps<VecPack<W>> {
  [[gnu::always_inline]] static VecPack<W> select(const Mask<W>& m, const VecPack<W>& a, const VecPack<W>& b) {
    return {LaneOps<Pack<W>>::select(m, a.x, b.x), LaneOps<Pack<W>>::select(m, a.y, b.y),
            LaneOps<Pack<W>>::select(m, a.z, b.z)};
  }
  [[gnu::always_inline]] static Mask<W> is_zero(const VecPack<W>& v) {
    return v.x == 0.0 && v.y == 0.0 && v.z == 0.0;
  }
  [[gnu::always_inline]] static Vec3 lane(const VecPack<W>& a, int l) { return {a.x[l], a.y[l], a.z[l]}; }
  [[gnu::always_inline]] static void set_lane(VecPack<W>& a, int l, const Vec3& value) {
    a.x.v[l] = value.x;
    a.y.v[l] = value.y;
    a.z.v[l] = value.z;
  }
};

// Two packs of 4 lanes as one of 8 (a's lanes first), and the two halves of a pack of 8.
[[gnu::always_inline]] inline Pack<8> join(const Pack<4>& a, const Pack<4>& b) {
  return Pack<8>(__builtin_shufflevector(a.v, b.v, 0, 1, 2, 3, 4, 5, 6, 7));
}
[[gnu::always_inline]] inline Pack<4> low_half(const Pack<8>& p) {
  return Pack<4>(__builtin_shufflevector(p.v, p.v, 0, 1, 2, 3));
}
[[gnu::always_inline]] inline Pack<4> high_half(const Pack<8>& p) {
  return Pack<4>(__builtin_shufflevector(p.v, p.v, 4, 5, 6, 7));
}

// --- gathers: W entries of an array (a transposing load) ----------------------------------------
// a[idx[0..W-1]].
template <int W, class Index>
[[gnu::always_inline]] inline Pack<W> gather(const double* a, const Index* idx) {
  return Pack<W>::from_lanes([&](int l) { return a[idx[l]]; });
}
template <int W, class Index>
[[gnu::always_inline]] inline VecPack<W> gather(const Vec3* a, const Index* idx) {
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
  if constexpr (W == 4) {  // x and y of each vector in one 16-byte load, then two unpacks
    const __m256d A = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&a[idx[0]].x)),
                                           _mm_loadu_pd(&a[idx[2]].x), 1);  // x0 y0 x2 y2
    const __m256d B = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&a[idx[1]].x)),
                                           _mm_loadu_pd(&a[idx[3]].x), 1);  // x1 y1 x3 y3
    using D = pack_detail::D<4>;
    return {Pack<4>((D)_mm256_unpacklo_pd(A, B)), Pack<4>((D)_mm256_unpackhi_pd(A, B)),
            Pack<4>::from_lanes([&](int l) { return a[idx[l]].z; })};
  }
  if constexpr (W == 8) {  // two halves of 4 as above, joined lane by lane
    const VecPack<4> lo = gather<4>(a, idx), hi = gather<4>(a, idx + 4);
    return {join(lo.x, hi.x), join(lo.y, hi.y), join(lo.z, hi.z)};
  }
#endif
  return {Pack<W>::from_lanes([&](int l) { return a[idx[l]].x; }),
          Pack<W>::from_lanes([&](int l) { return a[idx[l]].y; }),
          Pack<W>::from_lanes([&](int l) { return a[idx[l]].z; })};
}
// One member of W structs: p[k[l]].*member.
template <int W, class T, class Index>
[[gnu::always_inline]] inline Pack<W> gather(const T* p, const Index* k, double T::*member) {
  return Pack<W>::from_lanes([&](int l) { return p[k[l]].*member; });
}
template <int W, class T, class Index>
[[gnu::always_inline]] inline VecPack<W> gather(const T* p, const Index* k, Vec3 T::*member) {
  return {Pack<W>::from_lanes([&](int l) { return (p[k[l]].*member).x; }),
          Pack<W>::from_lanes([&](int l) { return (p[k[l]].*member).y; }),
          Pack<W>::from_lanes([&](int l) { return (p[k[l]].*member).z; })};
}
// W consecutive values a[0..W-1].
template <int W>
[[gnu::always_inline]] inline Pack<W> load(const double* a) {
  return Pack<W>::from_lanes([&](int l) { return a[l]; });
}
// W consecutive 3-vectors a[0..W-1] as W lanes (a transposing load), and back.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are arrays of doubles");
template <int W>
[[gnu::always_inline]] inline VecPack<W> load_vecs(const Vec3* a) {
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
  if constexpr (W == 4) {  // 3 loads, 6 shuffles: [x0 y0 z0 x1] [y1 z1 x2 y2] [z2 x3 y3 z3]
    const double* d = &a[0].x;
    const __m256d r0 = _mm256_loadu_pd(d), r1 = _mm256_loadu_pd(d + 4), r2 = _mm256_loadu_pd(d + 8);
    const __m256d u = _mm256_blend_pd(r0, r1, 0b1100);           // x0 y0 x2 y2
    const __m256d v = _mm256_permute2f128_pd(r0, r2, 0x21);      // z0 x1 z2 x3
    const __m256d w = _mm256_blend_pd(r1, r2, 0b1100);           // y1 z1 y3 z3
    using D = pack_detail::D<4>;
    return {Pack<4>((D)_mm256_shuffle_pd(u, v, 0b1010)), Pack<4>((D)_mm256_shuffle_pd(u, w, 0b0101)),
            Pack<4>((D)_mm256_shuffle_pd(v, w, 0b1010))};
  }
#endif
  return {Pack<W>::from_lanes([&](int l) { return a[l].x; }),
          Pack<W>::from_lanes([&](int l) { return a[l].y; }),
          Pack<W>::from_lanes([&](int l) { return a[l].z; })};
}
template <int W>
[[gnu::always_inline]] inline void store_vecs(Vec3* a, const VecPack<W>& p) {
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
  if constexpr (W == 4) {  // the inverse of load_vecs
    const __m256d X = (__m256d)p.x.v, Y = (__m256d)p.y.v, Z = (__m256d)p.z.v;
    const __m256d u = _mm256_shuffle_pd(X, Y, 0b0000);  // x0 y0 x2 y2
    const __m256d v = _mm256_shuffle_pd(Z, X, 0b1010);  // z0 x1 z2 x3
    const __m256d w = _mm256_shuffle_pd(Y, Z, 0b1111);  // y1 z1 y3 z3
    double* d = &a[0].x;
    _mm256_storeu_pd(d, _mm256_permute2f128_pd(u, v, 0x20));
    _mm256_storeu_pd(d + 4, _mm256_blend_pd(w, u, 0b1100));
    _mm256_storeu_pd(d + 8, _mm256_permute2f128_pd(v, w, 0x31));
    return;
  }
#endif
  for (int l = 0; l < W; ++l) a[l] = {p.x[l], p.y[l], p.z[l]};
}
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
namespace pack_detail {
// The 4 × 4 transpose: out[f][l] = in[l][f] (its own inverse), in 8 shuffles.
[[gnu::always_inline]] inline void transpose4(const __m256d (&in)[4], __m256d (&out)[4]) {
  const __m256d t0 = _mm256_unpacklo_pd(in[0], in[1]), t1 = _mm256_unpackhi_pd(in[0], in[1]);
  const __m256d t2 = _mm256_unpacklo_pd(in[2], in[3]), t3 = _mm256_unpackhi_pd(in[2], in[3]);
  out[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  out[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  out[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  out[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}
}  // namespace pack_detail
#endif

// W consecutive records of N doubles from N packs of W lanes (a transposing store):
// a[l N + f] = rows[f][l], for every lane l and value f.
template <int W, int N>
[[gnu::always_inline]] inline void store_records(double* a, const Pack<W> (&rows)[N]) {
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
  if constexpr (W == 4 && N >= 4) {  // 4 × 4 transposes for 4 values of 4 records at a time
    int f = 0;
    for (; f + 4 <= N; f += 4) {
      __m256d lanes[4];
      pack_detail::transpose4({(__m256d)rows[f].v, (__m256d)rows[f + 1].v, (__m256d)rows[f + 2].v,
                               (__m256d)rows[f + 3].v},
                              lanes);
      for (int l = 0; l < 4; ++l) _mm256_storeu_pd(a + l * N + f, lanes[l]);
    }
    for (; f < N; ++f)
      for (int l = 0; l < 4; ++l) a[l * N + f] = rows[f][l];
    return;
  }
  if constexpr (W == 8) {  // the two halves of 4
    Pack<4> lo[N], hi[N];
    for (int f = 0; f < N; ++f) {
      lo[f] = low_half(rows[f]);
      hi[f] = high_half(rows[f]);
    }
    store_records<4, N>(a, lo);
    store_records<4, N>(a + 4 * N, hi);
    return;
  }
#endif
  for (int l = 0; l < W; ++l)
    for (int f = 0; f < N; ++f) a[l * N + f] = rows[f][l];
}
// The first N doubles of W records of `stride` doubles, the records at a + idx[l] stride, as
// N packs of W lanes (a transposing gather): rows[f][l] = a[idx[l] stride + f].
template <int W, int N, class Index>
[[gnu::always_inline]] inline void gather_records(const double* a, std::size_t stride,
                                                  const Index* idx, Pack<W> (&rows)[N]) {
#if defined(GRANLAB_PACK_X86) && defined(__AVX__)
  if constexpr (W == 4 && (N == 4 || N == 6)) {  // a 4 × 4 transpose, and two values by unpacks
    const double* p[4];
    for (int l = 0; l < 4; ++l) p[l] = a + static_cast<std::size_t>(idx[l]) * stride;
    __m256d values[4];
    pack_detail::transpose4({_mm256_loadu_pd(p[0]), _mm256_loadu_pd(p[1]), _mm256_loadu_pd(p[2]),
                             _mm256_loadu_pd(p[3])},
                            values);
    using D = pack_detail::D<4>;
    for (int f = 0; f < 4; ++f) rows[f] = Pack<4>((D)values[f]);
    if constexpr (N == 6) {
      const __m256d A = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p[0] + 4)),
                                             _mm_loadu_pd(p[2] + 4), 1);  // 4 5 of lanes 0, 2
      const __m256d B = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p[1] + 4)),
                                             _mm_loadu_pd(p[3] + 4), 1);  // 4 5 of lanes 1, 3
      rows[4] = Pack<4>((D)_mm256_unpacklo_pd(A, B));
      rows[5] = Pack<4>((D)_mm256_unpackhi_pd(A, B));
    }
    return;
  }
  if constexpr (W == 8 && (N == 4 || N == 6)) {  // two halves of 4, joined lane by lane
    Pack<4> lo[N], hi[N];
    gather_records<4>(a, stride, idx, lo);
    gather_records<4>(a, stride, idx + 4, hi);
    for (int f = 0; f < N; ++f) rows[f] = join(lo[f], hi[f]);
    return;
  }
#endif
  for (int f = 0; f < N; ++f)
    rows[f] = Pack<W>::from_lanes(
        [&](int l) { return a[static_cast<std::size_t>(idx[l]) * stride + f]; });
}
// a[0..W-1] = p (one vector store).
template <int W>
[[gnu::always_inline]] inline void store(double* a, const Pack<W>& p) {
  std::memcpy(a, &p.v, sizeof(double) * W);
}

}  // namespace granlab
