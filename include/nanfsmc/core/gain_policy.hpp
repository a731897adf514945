#pragma once
// Gain policies for the SMC robustness gain delta_bar of Eq. (28), and the paper's start-up
// schedule (Sec. IV): for the first 11 s, Q^-1 = 0.046 and delta_bar = 0.3 for both adaptive
// controllers; afterwards Q^-1 = 0.012 and delta_bar from the policy.
//  - FixedGain:  delta_bar constant (ANSMC, 0.1 in the paper)
//  - FuzzyGain:  delta_bar = TS table of e2 [output unit], Eq. (30) (NANFSMC). Its Inference fixes
//                the table's inference in the type (`automatic`: chosen by configure(), both paths in
//                the code; `interpolation` / `max_min`: only that path, e.g. in a firmware image);
//                configure() refuses a table that the fixed inference cannot evaluate.
// A policy is a small value type with `Params`, `validate`, and `delta_bar(e2)`.
#include "nanfsmc/core/config_error.hpp"
#include "nanfsmc/fuzzy/ts_gain_table.hpp"

namespace nanfsmc {

template <typename Scalar_>
class FixedGain {
 public:
  using Scalar = Scalar_;
  struct Params {
    Scalar delta_bar = Scalar(0.1);  ///< fixed robustness gain [input unit]
  };
  static constexpr ConfigError validate(const Params& p) { return detail::require_non_negative("delta_bar", p.delta_bar); }
  FixedGain() = default;
  explicit FixedGain(const Params& p) : p_(p) {}
  constexpr ConfigError configure(const Params& p) {
    if (auto e = validate(p)) return e;
    p_ = p;
    return {};
  }
  Scalar delta_bar(Scalar /*e2*/) const { return p_.delta_bar; }
  const Params& params() const { return p_; }

 private:
  Params p_{};
};

template <typename Scalar_, int Breakpoints, FuzzyInference Inference = FuzzyInference::automatic>
class FuzzyGain {
 public:
  using Scalar = Scalar_;
  using Table = TsGainTable<Scalar, Breakpoints>;
  using Params = typename Table::Params;
  static constexpr FuzzyInference kInference = Inference;
  static constexpr ConfigError validate(const Params& p) { return Table::validate(p); }
  FuzzyGain() = default;
  explicit FuzzyGain(const Params& p) { throw_if_error(configure(p)); }
  constexpr ConfigError configure(const Params& p) {
    if constexpr (Inference == FuzzyInference::automatic) {
      return table_.configure(p);
    } else {
      if (p.inference != FuzzyInference::automatic && p.inference != Inference)
        return detail::error("inference", double(static_cast<int>(p.inference)), "differs from the inference fixed by the gain policy");
      Params fixed = p;
      fixed.inference = Inference;  // the table refuses sets that this inference cannot evaluate
      return table_.configure(fixed);
    }
  }
  Scalar delta_bar(Scalar e2) const {
    if constexpr (Inference == FuzzyInference::interpolation) return table_.evaluate_interpolation(e2);
    else if constexpr (Inference == FuzzyInference::max_min) return table_.evaluate_max_min(e2);
    else return table_.evaluate(e2);
  }
  constexpr const Params& params() const { return table_.params(); }
  constexpr const Table& table() const { return table_; }

 private:
  Table table_{};
};

/// Start-up schedule: while t < duration_s use Q_inv and delta_bar below.
/// duration_s = 0 (the default) disables it; the paper presets: 11 s.
template <typename Scalar>
struct StartupSchedule {
  Scalar duration_s = Scalar(0);    ///< [s]
  Scalar Q_inv = Scalar(0.046);     ///< Q_0^-1 during start-up
  Scalar delta_bar = Scalar(0.3);   ///< delta_bar during start-up [input unit]

  static constexpr ConfigError validate(const StartupSchedule& s) {
    if (auto e = detail::require_non_negative("startup.duration_s", s.duration_s)) return e;
    if (auto e = detail::require_positive("startup.Q_inv", s.Q_inv)) return e;
    if (auto e = detail::require_non_negative("startup.delta_bar", s.delta_bar)) return e;
    return {};
  }
};

}  // namespace nanfsmc
