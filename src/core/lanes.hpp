#pragma once
// Lanes: one formula, evaluated for one contact (double) or for several at once (a SIMD pack,
// core/pack.hpp). Code written on a lane type S uses VecOf<S>, MaskOf<S> and the shims below
// instead of `if`: select(m, a, b) for a per-lane choice, any_lane/all_lanes to skip work no
// lane needs, for_each_lane for rare per-lane fallbacks. For S = double the shims are the plain
// scalar operations, so the scalar instantiation is exactly the scalar code; a pack applies the
// same IEEE operations to each lane, so every lane gives the bits the scalar code gives.
// This header is light (no SIMD): the scalar side only.

#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"

namespace granlab {

// Lanes<S>: the vector and mask types that go with a lane type S.
template <class S>
struct Lanes;
template <>
struct Lanes<double> {
  using Vec = Vec3;
  using Mask = bool;
  static constexpr int width = 1;
};
template <class S>
using VecOf = typename Lanes<S>::Vec;
template <class S>
using MaskOf = typename Lanes<S>::Mask;

// The lane type of a vector type (Vec3 → double).
template <class V>
struct ScalarOfVec;
template <>
struct ScalarOfVec<Vec3> {
  using type = double;
};
template <class V>
using ScalarOf = typename ScalarOfVec<V>::type;

// --- the shims ---------------------------------------------------------------------------------
// Each forwards to LaneOps<T> (values) or MaskOps<M> (masks), specialised below for one lane
// and in core/pack.hpp for packs: the choice is made where a formula is instantiated, so the
// law can be written before the pack type is known.
template <class T>
struct LaneOps;
template <class M>
struct MaskOps;

template <class M>
[[gnu::always_inline]] inline bool any_lane(const M& m) { return MaskOps<M>::any(m); }
template <class M>
[[gnu::always_inline]] inline bool all_lanes(const M& m) { return MaskOps<M>::all(m); }
// f(l) for each lane l where m is set.
template <class M, class F>
[[gnu::always_inline]] inline void for_each_lane(const M& m, F&& f) { MaskOps<M>::for_each(m, f); }
template <class M, class T>
[[gnu::always_inline]] inline T select(const M& m, const T& a, const T& b) { return LaneOps<T>::select(m, a, b); }
template <class T>
[[gnu::always_inline]] inline T lane_sqrt(const T& a) { return LaneOps<T>::sqrt(a); }
template <class T>
[[gnu::always_inline]] inline T lane_abs(const T& a) { return LaneOps<T>::abs(a); }
template <class T>
[[gnu::always_inline]] inline T lane_copysign(const T& magnitude, const T& sign) { return LaneOps<T>::copysign(magnitude, sign); }
template <class T>
[[gnu::always_inline]] inline T lane_max(const T& a, const T& b) { return select(a < b, b, a); }  // as std::max
template <class V>
[[gnu::always_inline]] inline auto is_zero(const V& v) { return LaneOps<V>::is_zero(v); }  // all components == 0
// Lane l of a value (the value itself for one lane) and its assignment.
template <class T>
[[gnu::always_inline]] inline auto lane(const T& a, int l) { return LaneOps<T>::lane(a, l); }
template <class T, class E>
[[gnu::always_inline]] inline void set_lane(T& a, int l, const E& value) { LaneOps<T>::set_lane(a, l, value); }

// One lane: the plain scalar operations.
template <>
struct MaskOps<bool> {
  [[gnu::always_inline]] static bool any(bool m) { return m; }
  [[gnu::always_inline]] static bool all(bool m) { return m; }
  template <class F>
  [[gnu::always_inline]] static void for_each(bool m, F& f) {
    if (m) f(0);
  }
};
template <>
struct LaneOps<double> {
  [[gnu::always_inline]] static double select(bool m, double a, double b) { return m ? a : b; }
  [[gnu::always_inline]] static double sqrt(double a) { return std::sqrt(a); }
  [[gnu::always_inline]] static double abs(double a) { return std::abs(a); }
  [[gnu::always_inline]] static double copysign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
  [[gnu::always_inline]] static double lane(double a, int) { return a; }
  [[gnu::always_inline]] static void set_lane(double& a, int, double value) { a = value; }
};
template <>
struct LaneOps<Vec3> {
  [[gnu::always_inline]] static Vec3 select(bool m, const Vec3& a, const Vec3& b) { return m ? a : b; }
  [[gnu::always_inline]] static bool is_zero(const Vec3& v) { return v == Vec3{}; }
  [[gnu::always_inline]] static Vec3 lane(const Vec3& a, int) { return a; }
  [[gnu::always_inline]] static void set_lane(Vec3& a, int, const Vec3& value) { a = value; }
};

}  // namespace granlab
