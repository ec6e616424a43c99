#include "pair_rules.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

int checked_pair(const Assembly& a, const PairRule& r) {
  const int k = static_cast<int>(a.parts.size());
  if (r.a < 0 || r.b < 0 || r.a >= k || r.b >= k || r.a == r.b) {
    throw BadInputError("a pair rule names parts " + std::to_string(r.a) + " and " +
                        std::to_string(r.b) + " (out of range or the same part)");
  }
  return upper_pair_index(k, std::min(r.a, r.b), std::max(r.a, r.b));
}

}  // namespace

std::vector<double> pair_tolerances(const Assembly& a, double global) {
  const int k = static_cast<int>(a.parts.size());
  std::vector<double> out(static_cast<std::size_t>(k) * (k > 0 ? k - 1 : 0) / 2, global);
  for (const PairRule& r : a.pair_rules) {
    const int p = checked_pair(a, r);
    if (r.clearance > 0) {
      out[p] = 0.0;
      continue;
    }
    if (r.tolerance < 0) continue;
    if (!std::isfinite(r.tolerance) || r.tolerance > kMaxMagnitude) {
      throw BadInputError("the tolerance of the pair \"" + a.parts[r.a].name + "\" and \"" +
                          a.parts[r.b].name + "\" must be a finite number >= 0 and at most 1e30");
    }
    out[p] = r.tolerance;
  }
  return out;
}

std::vector<char> pair_overlap_allowed(const Assembly& a) {
  const int k = static_cast<int>(a.parts.size());
  std::vector<char> out(static_cast<std::size_t>(k) * (k > 0 ? k - 1 : 0) / 2, 1);
  for (const PairRule& r : a.pair_rules) {
    out[checked_pair(a, r)] = r.overlap && !(r.clearance > 0) ? 1 : 0;
  }
  return out;
}

std::vector<double> pair_clearances(const Assembly& a) {
  const int k = static_cast<int>(a.parts.size());
  std::vector<double> out(static_cast<std::size_t>(k) * (k > 0 ? k - 1 : 0) / 2, 0.0);
  bool any = false;
  for (const PairRule& r : a.pair_rules) {
    const int p = checked_pair(a, r);
    const std::string pair =
        "the pair \"" + a.parts[r.a].name + "\" and \"" + a.parts[r.b].name + '"';
    if (!(r.clearance >= 0) || !std::isfinite(r.clearance) || r.clearance > kMaxMagnitude) {
      throw BadInputError("the clearance of " + pair +
                          " must be a finite number >= 0 and at most 1e30");
    }
    if (r.clearance > 0 && r.tolerance >= 0) {
      throw BadInputError(pair + " has a clearance and a tolerance; a clearance allows no contact");
    }
    out[p] = r.clearance + 0.0;  // the last rule of a pair counts
  }
  for (const double c : out) any = any || c > 0;
  if (!any) out.clear();
  return out;
}

}  // namespace tsep::detail
