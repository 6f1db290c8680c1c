#pragma once
// The 4-lane pack of core/lanes.hpp: Pack4 (4 doubles in a GCC vector: one AVX register, or two
// SSE2 registers on a plain x86-64 build), its mask Mask4, and Vec3x4 (four 3-vectors as three
// packs) with the operations of Vec3 written component by component exactly as in
// core/vec3.hpp — so each lane of a result is the bits the Vec3 expression gives. Every
// operation is an elementwise IEEE operation (no contraction: -ffp-contract=off).

#include <cstdint>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace granlab {

namespace pack_detail {
typedef double d4 __attribute__((vector_size(32)));
typedef std::int64_t i4 __attribute__((vector_size(32)));
}  // namespace pack_detail

// Four lanes of a condition (all bits set = true).
struct Mask4 {
  pack_detail::i4 m;
  Mask4() : m{} {}
  explicit Mask4(bool b) : m{} { if (b) m = ~m; }
  Mask4(pack_detail::i4 bits) : m(bits) {}
  // Lane l set ⇔ bit l set (one instruction with AVX: the sign bits of the four lanes).
  [[gnu::always_inline]] int bits() const {
#if defined(__AVX__)
    return __builtin_ia32_movmskpd256(pack_detail::d4(m));
#else
    return (m[0] != 0 ? 1 : 0) | (m[1] != 0 ? 2 : 0) | (m[2] != 0 ? 4 : 0) | (m[3] != 0 ? 8 : 0);
#endif
  }
  [[gnu::always_inline]] bool operator[](int l) const { return (bits() >> l) & 1; }
};
[[gnu::always_inline]] inline Mask4 operator&&(const Mask4& a, const Mask4& b) { return {a.m & b.m}; }
[[gnu::always_inline]] inline Mask4 operator||(const Mask4& a, const Mask4& b) { return {a.m | b.m}; }
[[gnu::always_inline]] inline Mask4 operator!(const Mask4& a) { return {~a.m}; }

// Four doubles.
struct Pack4 {
  pack_detail::d4 v;
  Pack4() : v{0.0, 0.0, 0.0, 0.0} {}
  Pack4(double s) : v{s, s, s, s} {}  // broadcast (implicit, as a double literal in a formula)
  explicit Pack4(pack_detail::d4 d) : v(d) {}
  Pack4(double a, double b, double c, double d) : v{a, b, c, d} {}
  [[gnu::always_inline]] double operator[](int l) const { return v[l]; }
  [[gnu::always_inline]] Pack4& operator+=(const Pack4& o) { v += o.v; return *this; }
  [[gnu::always_inline]] Pack4& operator-=(const Pack4& o) { v -= o.v; return *this; }
  [[gnu::always_inline]] Pack4& operator*=(const Pack4& o) { v *= o.v; return *this; }
};
[[gnu::always_inline]] inline Pack4 operator+(const Pack4& a, const Pack4& b) { return Pack4(a.v + b.v); }
[[gnu::always_inline]] inline Pack4 operator-(const Pack4& a, const Pack4& b) { return Pack4(a.v - b.v); }
[[gnu::always_inline]] inline Pack4 operator*(const Pack4& a, const Pack4& b) { return Pack4(a.v * b.v); }
[[gnu::always_inline]] inline Pack4 operator/(const Pack4& a, const Pack4& b) { return Pack4(a.v / b.v); }
[[gnu::always_inline]] inline Pack4 operator-(const Pack4& a) { return Pack4(-a.v); }
[[gnu::always_inline]] inline Pack4 operator+(double a, const Pack4& b) { return Pack4(a) + b; }
[[gnu::always_inline]] inline Pack4 operator-(double a, const Pack4& b) { return Pack4(a) - b; }
[[gnu::always_inline]] inline Pack4 operator*(double a, const Pack4& b) { return Pack4(a) * b; }
[[gnu::always_inline]] inline Pack4 operator/(double a, const Pack4& b) { return Pack4(a) / b; }
[[gnu::always_inline]] inline Pack4 operator+(const Pack4& a, double b) { return a + Pack4(b); }
[[gnu::always_inline]] inline Pack4 operator-(const Pack4& a, double b) { return a - Pack4(b); }
[[gnu::always_inline]] inline Pack4 operator*(const Pack4& a, double b) { return a * Pack4(b); }
[[gnu::always_inline]] inline Pack4 operator/(const Pack4& a, double b) { return a / Pack4(b); }
[[gnu::always_inline]] inline Mask4 operator<(const Pack4& a, const Pack4& b) { return {a.v < b.v}; }
[[gnu::always_inline]] inline Mask4 operator<=(const Pack4& a, const Pack4& b) { return {a.v <= b.v}; }
[[gnu::always_inline]] inline Mask4 operator>(const Pack4& a, const Pack4& b) { return {a.v > b.v}; }
[[gnu::always_inline]] inline Mask4 operator>=(const Pack4& a, const Pack4& b) { return {a.v >= b.v}; }
[[gnu::always_inline]] inline Mask4 operator==(const Pack4& a, const Pack4& b) { return {a.v == b.v}; }
[[gnu::always_inline]] inline Mask4 operator<(const Pack4& a, double b) { return a < Pack4(b); }
[[gnu::always_inline]] inline Mask4 operator<=(const Pack4& a, double b) { return a <= Pack4(b); }
[[gnu::always_inline]] inline Mask4 operator>(const Pack4& a, double b) { return a > Pack4(b); }
[[gnu::always_inline]] inline Mask4 operator>=(const Pack4& a, double b) { return a >= Pack4(b); }
[[gnu::always_inline]] inline Mask4 operator==(const Pack4& a, double b) { return a == Pack4(b); }

struct Vec3x4 {
  Pack4 x, y, z;

  [[gnu::always_inline]] Vec3x4& operator+=(const Vec3x4& o) { x += o.x; y += o.y; z += o.z; return *this; }
  [[gnu::always_inline]] Vec3x4& operator-=(const Vec3x4& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  [[gnu::always_inline]] Vec3x4& operator*=(const Pack4& s) { x *= s; y *= s; z *= s; return *this; }
};

template <>
struct Lanes<Pack4> {
  using Vec = Vec3x4;
  using Mask = Mask4;
  static constexpr int width = 4;
};
template <>
struct ScalarOfVec<Vec3x4> {
  using type = Pack4;
};

[[gnu::always_inline]] inline Vec3x4 operator+(Vec3x4 a, const Vec3x4& b) { return a += b; }
[[gnu::always_inline]] inline Vec3x4 operator-(Vec3x4 a, const Vec3x4& b) { return a -= b; }
[[gnu::always_inline]] inline Vec3x4 operator-(const Vec3x4& a) { return {-a.x, -a.y, -a.z}; }
[[gnu::always_inline]] inline Vec3x4 operator*(Vec3x4 a, const Pack4& s) { return a *= s; }
[[gnu::always_inline]] inline Vec3x4 operator*(const Pack4& s, Vec3x4 a) { return a *= s; }
[[gnu::always_inline]] inline Vec3x4 operator*(Vec3x4 a, double s) { return a *= Pack4(s); }
[[gnu::always_inline]] inline Vec3x4 operator*(double s, Vec3x4 a) { return a *= Pack4(s); }

[[gnu::always_inline]] inline Pack4 dot(const Vec3x4& a, const Vec3x4& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline Vec3x4 cross(const Vec3x4& a, const Vec3x4& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
[[gnu::always_inline]] inline Pack4 norm2(const Vec3x4& a) { return dot(a, a); }

// --- the shims of core/lanes.hpp for packs ----------------------------------------------------
template <>
struct MaskOps<Mask4> {
  [[gnu::always_inline]] static bool any(const Mask4& m) { return m.bits() != 0; }
  [[gnu::always_inline]] static bool all(const Mask4& m) { return m.bits() == 15; }
  template <class F>
  [[gnu::always_inline]] static void for_each(const Mask4& m, F& f) {
    const int b = m.bits();
    if (b == 0) return;
    for (int l = 0; l < 4; ++l)
      if (b & (1 << l)) f(l);
  }
};
template <>
struct LaneOps<Pack4> {
  [[gnu::always_inline]] static Pack4 select(const Mask4& m, const Pack4& a, const Pack4& b) {
    return Pack4(m.m ? a.v : b.v);
  }
  [[gnu::always_inline]] static Pack4 sqrt(const Pack4& a) {
#if defined(__AVX__)
    return Pack4(__builtin_ia32_sqrtpd256(a.v));
#else
    typedef double d2 __attribute__((vector_size(16)));
    const d2 lo = __builtin_ia32_sqrtpd(d2{a.v[0], a.v[1]});
    const d2 hi = __builtin_ia32_sqrtpd(d2{a.v[2], a.v[3]});
    return Pack4(lo[0], lo[1], hi[0], hi[1]);
#endif
  }
  [[gnu::always_inline]] static Pack4 abs(const Pack4& a) {  // clears the sign bit, as std::abs
    const pack_detail::i4 magnitude = ~(pack_detail::i4{} + INT64_MIN);
    return Pack4((pack_detail::d4)((pack_detail::i4)a.v & magnitude));
  }
  [[gnu::always_inline]] static Pack4 copysign(const Pack4& magnitude, const Pack4& sign) {
    const pack_detail::i4 bit = pack_detail::i4{} + INT64_MIN;
    const pack_detail::i4 m = (pack_detail::i4)magnitude.v & ~bit;
    const pack_detail::i4 s = (pack_detail::i4)sign.v & bit;
    return Pack4((pack_detail::d4)(m | s));
  }
  [[gnu::always_inline]] static double lane(const Pack4& a, int l) { return a.v[l]; }
  [[gnu::always_inline]] static void set_lane(Pack4& a, int l, double value) { a.v[l] = value; }
};
template <>
struct LaneOps<Vec3x4> {
  [[gnu::always_inline]] static Vec3x4 select(const Mask4& m, const Vec3x4& a, const Vec3x4& b) {
    return {LaneOps<Pack4>::select(m, a.x, b.x), LaneOps<Pack4>::select(m, a.y, b.y),
            LaneOps<Pack4>::select(m, a.z, b.z)};
  }
  [[gnu::always_inline]] static Mask4 is_zero(const Vec3x4& v) {
    return v.x == 0.0 && v.y == 0.0 && v.z == 0.0;
  }
  [[gnu::always_inline]] static Vec3 lane(const Vec3x4& a, int l) { return {a.x[l], a.y[l], a.z[l]}; }
  [[gnu::always_inline]] static void set_lane(Vec3x4& a, int l, const Vec3& value) {
    a.x.v[l] = value.x;
    a.y.v[l] = value.y;
    a.z.v[l] = value.z;
  }
};

// Four values of an array at indices idx[0..3] (a transposing gather).
template <class Index>
[[gnu::always_inline]] inline Vec3x4 gather4(const Vec3* a, const Index* idx) {
  const Vec3 &p = a[idx[0]], &q = a[idx[1]], &r = a[idx[2]], &s = a[idx[3]];
  return {Pack4(p.x, q.x, r.x, s.x), Pack4(p.y, q.y, r.y, s.y), Pack4(p.z, q.z, r.z, s.z)};
}
template <class Index>
[[gnu::always_inline]] inline Pack4 gather4(const double* a, const Index* idx) {
  return Pack4(a[idx[0]], a[idx[1]], a[idx[2]], a[idx[3]]);
}
// Four values of one member of four structs: p[k[l]].*member.
template <class T, class Index>
[[gnu::always_inline]] inline Pack4 gather4(const T* p, const Index* k, double T::*member) {
  return Pack4(p[k[0]].*member, p[k[1]].*member, p[k[2]].*member, p[k[3]].*member);
}
template <class T, class Index>
[[gnu::always_inline]] inline Vec3x4 gather4(const T* p, const Index* k, Vec3 T::*member) {
  const Vec3 &a = p[k[0]].*member, &b = p[k[1]].*member, &c = p[k[2]].*member, &d = p[k[3]].*member;
  return {Pack4(a.x, b.x, c.x, d.x), Pack4(a.y, b.y, c.y, d.y), Pack4(a.z, b.z, c.z, d.z)};
}

}  // namespace granlab
