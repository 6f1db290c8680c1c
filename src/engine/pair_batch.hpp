#pragma once
// A batch of touching contacts for the law on packs of W lanes (engine/pair_pass.hpp). The pair
// loop offers every candidate; the touching ones gather here and are evaluated a whole buffer of
// packs at a time, the rest (fewer than W) at the end one by one. W = 1: each touching contact
// is evaluated at once through the one-contact law.

#include <cstdint>

#include "core/vec3.hpp"

namespace granlab::engine {

// Pass: a PairPass (one(k, d, dist2), pack<W>(k, dx, dy, dz, dist2), prefetch(k)).
template <int W, class Pass>
class PairBatch {
 public:
  explicit PairBatch(const Pass& pass) : pass_(pass) {}

  // Candidate k with separation d (from j to i) and |d|²: it joins the batch only if touching.
  // Its slot is written either way and the count advances by 0 or 1, so the random outcome of
  // the gap test costs no branch.
  void push_if(bool touching, std::uint32_t k, const Vec3& d, double dist2) {
    if constexpr (W == 1) {
      if (touching) bad_ = pass_.one(k, d, dist2) || bad_;
    } else {
      k_[n_] = k;
      dx_[n_] = d.x;
      dy_[n_] = d.y;
      dz_[n_] = d.z;
      dist2_[n_] = dist2;
      pass_.prefetch(k);  // its pack comes up to kCapacity contacts later
      n_ += touching ? 1 : 0;
      if (n_ == kCapacity) evaluate_packs();
    }
  }

  // Evaluates what is left. Returns whether any overlap of the batch exceeded the blow-up limit.
  bool finish() {
    if constexpr (W > 1) {
      const int whole = n_ - n_ % W;
      for (int l = 0; l < whole; l += W) pack_at(l);
      for (int l = whole; l < n_; ++l) bad_ = pass_.one(k_[l], {dx_[l], dy_[l], dz_[l]}, dist2_[l]) || bad_;
      n_ = 0;
    }
    return bad_;
  }

 private:
  static constexpr int kCapacity = W > 1 ? 8 * W : 1;  // a multiple of W: full = whole packs
  void pack_at(int l) {
    bad_ = pass_.template pack<W>(k_ + l, dx_ + l, dy_ + l, dz_ + l, dist2_ + l) || bad_;
  }
  void evaluate_packs() {
    for (int l = 0; l < kCapacity; l += W) pack_at(l);
    n_ = 0;
  }

  const Pass& pass_;
  int n_ = 0;
  bool bad_ = false;
  alignas(64) std::uint32_t k_[kCapacity];
  alignas(64) double dx_[kCapacity], dy_[kCapacity], dz_[kCapacity], dist2_[kCapacity];
};

}  // namespace granlab::engine
