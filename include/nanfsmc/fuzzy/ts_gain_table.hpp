#pragma once
// Symmetric single-input Takagi-Sugeno table for the SMC robustness gain delta_bar,
// paper Sec. III.B, Fig. 7 and Eq. (30).
//
// Input e [output unit] (tracking error before normalization). Breakpoints 0 = e_0 < e_1 < ... < e_{N-1}
// define 2N-1 fuzzy sets on e, mirrored in +-e: a triangle around 0 (feet +-e_1), triangles
// peaking at +-e_i (feet at the neighbouring breakpoints) and trapezoid shoulders at +-e_{N-1},
// flat beyond. Rule i: IF e is E_i (or -E_i) THEN delta_bar = delta_bar_i (singleton). MAX-MIN
// inference (MAX over the two mirrored rules of one consequent) and the Sugeno weighted average
//   delta_bar = sum_i delta_bar_i mu_i / sum_i mu_i                     Eq. (30).
// With this partition the result equals piecewise-linear interpolation of the table in |e|,
// held flat beyond e_{N-1} (tested, not assumed).
#include <array>
#include <cmath>

#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/fuzzy/membership.hpp"

namespace nanfsmc {

template <typename Scalar_, int Breakpoints_>
class TsGainTable {
  static_assert(Breakpoints_ >= 2, "TsGainTable: needs at least 2 breakpoints");

 public:
  using Scalar = Scalar_;
  static constexpr int Breakpoints = Breakpoints_;

  struct Params {
    std::array<Scalar, std::size_t(Breakpoints)> e{};        ///< breakpoints on |e|: e_0 = 0 < e_1 < ... [output unit]
    std::array<Scalar, std::size_t(Breakpoints)> delta_bar{};   ///< singleton outputs delta_bar_i (>= 0)
  };

  static ConfigError validate(const Params& p) {
    if (!(p.e[0] == Scalar(0))) return detail::error("e", double(p.e[0]), "e_0 must be 0 (table is symmetric in e)", 0);
    for (int i = 0; i < Breakpoints; ++i) {
      const auto k = std::size_t(i);
      if (auto e = detail::require_finite("e", p.e[k], i)) return e;
      if (auto e = detail::require_non_negative("delta_bar", p.delta_bar[k], i)) return e;
      if (i > 0 && !(p.e[k] > p.e[k - 1]))
        return detail::error("e", double(p.e[k]), "breakpoints must be strictly increasing", i);
    }
    return {};
  }

  TsGainTable() = default;
  explicit TsGainTable(const Params& p) : p_(p) { throw_if_error(validate(p)); }
  ConfigError configure(const Params& p) {
    if (auto e = validate(p)) return e;
    p_ = p;
    return {};
  }
  const Params& params() const { return p_; }

  /// Firing strength of rule i at e: MAX over the mirrored sets +E_i and -E_i.
  Scalar firing(int i, Scalar e) const {
    return std::fmax(membership(i, e), membership(i, -e));
  }

  /// delta_bar(e), Eq. (30): weighted average of the singleton outputs.
  Scalar evaluate(Scalar e) const {
    if (!std::isfinite(e)) return p_.delta_bar[Breakpoints - 1];
    Scalar num = 0, den = 0;
    for (int i = 0; i < Breakpoints; ++i) {
      const Scalar mu = firing(i, e);
      num += mu * p_.delta_bar[std::size_t(i)];
      den += mu;
    }
    return den > Scalar(0) ? num / den : p_.delta_bar[Breakpoints - 1];
  }

 private:
  // Membership of the set E_i (positive side, peak at +e_i). E_0 is the triangle around 0.
  Scalar membership(int i, Scalar x) const {
    const auto& e = p_.e;
    if (i == 0) return fuzzy::Triangle<Scalar>{-e[1], Scalar(0), e[1]}(x);
    const auto k = std::size_t(i);
    if (i == Breakpoints - 1)
      return fuzzy::Trapezoid<Scalar>{e[k - 1], e[k], fuzzy::Trapezoid<Scalar>::inf(), fuzzy::Trapezoid<Scalar>::inf()}(x);
    return fuzzy::Triangle<Scalar>{e[k - 1], e[k], e[k + 1]}(x);
  }
  Params p_{};
};

}  // namespace nanfsmc
