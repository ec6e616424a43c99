// The exact test shared by the 2D and 3D segment checks: does some t in [0, 1] satisfy every
// strict constraint rhs_k - t slope_k > 0 (a_k.(s + t d) < c_k with rhs_k = c_k - a_k.s and
// slope_k = a_k.d)? The open interval (lo, hi) the constraints cut out is narrowed one
// constraint at a time, so a caller can stop at the first one that empties it.
#pragma once

#include <utility>

#include "exact/rational.hpp"

namespace tsep::detail {

class StrictClip {
 public:
  // Adds rhs - t slope > 0; returns false once no t in [0, 1] is left.
  bool add(const Q& rhs, const Q& slope) {
    const int s = sgn(slope);
    if (s == 0) {
      empty_ = empty_ || sgn(rhs) <= 0;  // 0 < rhs needed for every t
      return !empty_;
    }
    Q bound = rhs / slope;
    if (s > 0) {
      if (!has_hi_ || bound < hi_) hi_ = std::move(bound);
      has_hi_ = true;
    } else {
      if (!has_lo_ || bound > lo_) lo_ = std::move(bound);
      has_lo_ = true;
    }
    empty_ = empty_ || (has_lo_ && lo_ >= 1) || (has_hi_ && hi_ <= 0) ||
             (has_lo_ && has_hi_ && lo_ >= hi_);
    return !empty_;
  }
  bool empty() const { return empty_; }

 private:
  bool empty_ = false, has_lo_ = false, has_hi_ = false;
  Q lo_, hi_;
};

}  // namespace tsep::detail
