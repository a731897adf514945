// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A closed-loop experiment: piecewise-constant reference per output channel, disturbance events
// (an instantaneous change of one state, e.g. water equal to 7 cm of level poured into a tank),
// the initial state and the duration.
#include <cstddef>
#include <string>
#include <vector>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

/// One step of a reference profile: from t_s on, the reference is value.
template <typename Scalar>
struct ReferenceStep {
  Scalar t_s;       ///< from this time on [s]
  Scalar value;  ///< reference y_d [output unit]
};

/// Piecewise-constant reference y_d(t): the value of the last step with t_s <= t.
template <typename Scalar>
struct ReferenceProfile {
  /// The steps, in increasing t_s (the first one's value also holds before its time).
  std::vector<ReferenceStep<Scalar>> steps;
  /// y_d at time t_s [output unit].
  Scalar at(Scalar t_s) const {
    Scalar v = steps.empty() ? Scalar(0) : steps.front().value;
    for (const auto& s : steps)
      if (s.t_s <= t_s) v = s.value;
    return v;
  }
  /// at(t) for times that never decrease from one call to the next, without a search: the closed-loop
  /// runners read the reference once per sample, so each step of the profile is passed once per run.
  class Cursor {
   public:
    /// A cursor at the start of p (p must outlive it, its steps in increasing t_s).
    explicit Cursor(const ReferenceProfile& p) : p_(&p), v_(p.steps.empty() ? Scalar(0) : p.steps.front().value) {}
    /// The same value as p.at(t_s), for t_s not below the last call's.
    Scalar at(Scalar t_s) {
      while (next_ < p_->steps.size() && p_->steps[next_].t_s <= t_s) v_ = p_->steps[next_++].value;
      return v_;
    }

   private:
    const ReferenceProfile* p_;
    Scalar v_;
    std::size_t next_ = 0;
  };
  /// Checks the profile (at least one step, finite values, increasing times).
  static ConfigError validate(const ReferenceProfile& p) {
    if (p.steps.empty()) return detail::error("reference.steps.size", 0.0, "needs at least one step");
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      if (auto e = detail::require_finite("reference.t_s", p.steps[i].t_s, int(i))) return e;
      if (auto e = detail::require_finite("reference.value", p.steps[i].value, int(i))) return e;
      if (i > 0 && !(p.steps[i].t_s > p.steps[i - 1].t_s))
        return detail::error("reference.t_s", double(p.steps[i].t_s), "step times must be increasing", int(i));
    }
    return {};
  }
};

/// An instantaneous change of one plant state at a time (e.g. water poured into a tank).
template <typename Scalar>
struct Disturbance {
  Scalar t_s;         ///< applied at the first sample instant >= t_s [s]
  int state_index;    ///< which state (for tanks: which tank, 0-based)
  Scalar delta;       ///< added to that state (for tanks: level [cm])
};

/// A closed-loop experiment: one reference profile per output, disturbances, the initial state and
/// the duration. E.g. two steps: `s.reference = {ReferenceProfile<double>{{{0, 10}, {200, 18}}}};`
template <typename Scalar>
struct Scenario {
  /// A name for tables and files.
  std::string name;
  /// Length of the run [s].
  Scalar duration_s = Scalar(800);
  std::vector<ReferenceProfile<Scalar>> reference;  ///< one per output channel
  /// Disturbance events.
  std::vector<Disturbance<Scalar>> disturbances;
  std::vector<Scalar> initial_state;                ///< empty = all zeros (empty tanks)

  /// Checks the scenario against the plant's output and state dimensions.
  static ConfigError validate(const Scenario& s, int output_dim, int state_dim) {
    if (auto e = detail::require_positive("duration_s", s.duration_s)) return e;
    if (int(s.reference.size()) != output_dim)
      return detail::error("reference.size", double(s.reference.size()), "needs one profile per output channel");
    for (const auto& r : s.reference)
      if (auto e = ReferenceProfile<Scalar>::validate(r)) return e;
    for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
      const auto& d = s.disturbances[i];
      if (d.state_index < 0 || d.state_index >= state_dim)
        return detail::error("disturbances.state_index", double(d.state_index), "out of range of the plant state", int(i));
      if (auto e = detail::require_finite("disturbances.delta", d.delta, int(i))) return e;
      if (auto e = detail::require_non_negative("disturbances.t_s", d.t_s, int(i))) return e;
    }
    if (!s.initial_state.empty() && int(s.initial_state.size()) != state_dim)
      return detail::error("initial_state.size", double(s.initial_state.size()), "must be empty or equal the plant state size");
    for (std::size_t i = 0; i < s.initial_state.size(); ++i)
      if (auto e = detail::require_finite("initial_state", s.initial_state[i], int(i))) return e;
    return {};
  }

  /// validate() plus the plant's range: the initial state must be one that plant.project()
  /// leaves unchanged (for tanks: every level in [0, height]), so it is not silently clipped.
  template <typename Plant>
  static ConfigError validate_for(const Scenario& s, const Plant& plant) {
    if (auto e = validate(s, Plant::output_dim, Plant::state_dim)) return e;
    if (s.initial_state.empty()) return {};
    typename Plant::State x;
    for (int i = 0; i < Plant::state_dim; ++i) x(i) = s.initial_state[std::size_t(i)];
    typename Plant::State projected = x;
    plant.project(projected);
    for (int i = 0; i < Plant::state_dim; ++i)
      if (!(projected(i) == x(i)))
        return detail::error("initial_state", double(x(i)), "outside the plant's range", i);
    return {};
  }
};

}  // namespace nanfsmc
