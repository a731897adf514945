// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// N independent single-channel adaptive neural sliding-mode controllers stepped at once, one per
// lane of a batch (lanes/batch.hpp): LaneSmc<Controller, N> with Controller an AdaptiveNeuralSmc
// in double with two RBF inputs (NANFSMC or ANSMC). Each lane has its own Params (every number may
// differ: network, surface, law, start-up, gain table, limits, guards) and its own state; the
// structure (neurons, breakpoints, gain policy) is the Controller's.
//
// The step is the scalar step (core/adaptive_neural_smc.hpp) with each branch on a value made a
// per-lane select, the same operations in the same order:
//   e2 = y_d - y (17);  S = e_bar_dot + k1 e_bar (16);  h = RBF(e_bar, e_bar_dot) (8)
//   w <- w + Q^-1 h S (26);  u_hat = h^T w (6);  u_sd = (delta_bar + gamma/(2 b^2)|S|) sgn S (28)
//   u = u_hat + u_sd (13), clipped to [u_min, u_max],
// with the guards' screening, the start-up schedule, saturation, the freeze option, the hold and
// its time-out per lane, and a Status per lane. A lane whose sample is rejected (NaN, bad dt,
// implausible, internal fault) keeps its state and holds its command; the other lanes step.
// So every lane gives the scalar controller's command, status, diagnostics and weights bit for bit
// when the compiler contracts no multiply-add (any x86-64 build without -march: no FMA
// instruction; tests/lanes/test_lane_controller.cpp). The TS table (Eq. 30) is evaluated per lane
// by the lane's own gain policy (a table look-up: a gather, not a vector operation).
//
// Why a class of its own rather than AdaptiveNeuralSmc<Batch>: the scalar class holds Eigen
// matrices, constexpr validation and branches whose scalar form is what the firmware and the
// scalar benchmark compile; its code and speed stay as they are, and no SIMD type reaches it.
#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/lanes/batch.hpp"
#include "nanfsmc/lanes/exp.hpp"

namespace nanfsmc::lanes {

/// N controllers of type Controller (an AdaptiveNeuralSmc in double, 2 RBF inputs), one per lane.
template <typename Controller, int N>
class LaneSmc {
  static_assert(std::is_same_v<typename Controller::Scalar, double>, "LaneSmc: double controllers");
  static_assert(Controller::Inputs == 2, "LaneSmc: single-channel controllers (two RBF inputs)");
  static_assert(N >= 1, "LaneSmc: at least one lane");

 public:
  /// The batch of one value per lane.
  using V = Batch<double, N>;
  /// A per-lane condition.
  using M = Mask<double, N>;
  /// One lane's parameters.
  using Params = typename Controller::Params;
  /// The scalar type of every lane.
  using Scalar = double;
  /// The scalar controller each lane reproduces.
  using ScalarController = Controller;
  /// The RBF network type of one lane (its layout fixes the summation order of Eq. 6).
  using Rbf = typename Controller::Rbf;
  /// The gain policy of one lane.
  using GainPolicy = typename Controller::GainPolicy;
  /// Number of lanes.
  static constexpr int lanes = N;
  /// Number of RBF neurons.
  static constexpr int Neurons = Controller::Neurons;
  static constexpr std::size_t kSlots = Rbf::kLanes;  ///< neuron slots of the scalar layout (padding h = w = 0)

  /// Commands and statuses of one step of every lane.
  struct Result {
    V command;              ///< per lane, always finite
    Statuses<N> status{};   ///< per lane
  };

  /// Unconfigured: step() returns not_configured in every lane until configure() succeeds.
  LaneSmc() = default;

  /// Checks every lane's parameters with Controller::verify (the scalar controller's checks) and
  /// configures; resets the state. On error nothing changes and *bad_lane (when given) names the lane.
  ConfigError configure(const std::array<Params, std::size_t(N)>& p, int* bad_lane = nullptr) {
    std::array<GainPolicy, std::size_t(N)> gain{};
    for (int l = 0; l < N; ++l) {
      ConfigError e = Controller::verify(p[std::size_t(l)]);
      if (e.ok()) e = gain[std::size_t(l)].configure(p[std::size_t(l)].gain);
      if (!e.ok()) {
        if (bad_lane != nullptr) *bad_lane = l;
        return e;
      }
    }
    gain_ = gain;
    auto each = [&](auto f) { return gather<double, N>([&](int l) { return f(p[std::size_t(l)]); }); };
    auto mask = [&](auto f) {
      M m(false);
      for (int l = 0; l < N; ++l) m[std::size_t(l)] = f(p[std::size_t(l)]);
      return m;
    };
    for (std::size_t i = 0; i < kSlots; ++i) {
      const bool real = i < std::size_t(Neurons);
      const int k = int(i);
      for (int j = 0; j < 2; ++j) c_[j][i] = each([&](const Params& q) { return real ? q.rbf.centres(j, k) : 0.0; });
      inv_two_rho2_[i] = each([&](const Params& q) { return real ? 1.0 / (2.0 * q.rbf.rho(k) * q.rbf.rho(k)) : 0.0; });
    }
    k1_ = each([](const Params& q) { return q.surface.k1; });
    k_e2_ = each([](const Params& q) { return q.surface.k_e2; });
    k_e2dot_ = each([](const Params& q) { return q.surface.k_e2dot; });
    clip_ = mask([](const Params& q) { return q.surface.clip_normalized; });
    tau_ = each([](const Params& q) { return q.derivative.tau_s; });
    Q_inv_ = each([](const Params& q) { return q.law.Q_inv; });
    continuous_ = mask([](const Params& q) { return q.law.form == AdaptationForm::continuous; });
    w_max_ = each([](const Params& q) { return q.law.w_max; });
    box_ = mask([](const Params& q) { return q.law.projection == WeightProjection::box; });
    sigma_ = each([](const Params& q) { return q.law.sigma; });
    nu_ = each([](const Params& q) { return q.law.nu; });
    dead_zone_ = each([](const Params& q) { return q.law.dead_zone; });
    gamma_k_ = each([](const Params& q) { return q.smc.gamma / (2.0 * q.smc.b_lower * q.smc.b_lower); });
    phi_ = each([](const Params& q) { return q.smc.boundary_layer; });
    startup_s_ = each([](const Params& q) { return q.startup.duration_s; });
    startup_Q_inv_ = each([](const Params& q) { return q.startup.Q_inv; });
    startup_delta_ = each([](const Params& q) { return q.startup.delta_bar; });
    u_min_ = each([](const Params& q) { return q.u_min; });
    u_max_ = each([](const Params& q) { return q.u_max; });
    output_first_ = mask([](const Params& q) { return q.order == UpdateOrder::output_then_update; });
    freeze_ = mask([](const Params& q) { return q.freeze_adaptation_when_saturated; });
    y_min_ = each([](const Params& q) { return q.guard.measurement_min; });
    y_max_ = each([](const Params& q) { return q.guard.measurement_max; });
    rate_max_ = each([](const Params& q) { return q.guard.measurement_rate_max; });
    r_min_ = each([](const Params& q) { return q.guard.reference_min; });
    r_max_ = each([](const Params& q) { return q.guard.reference_max; });
    hold_timeout_ = each([](const Params& q) { return q.guard.hold_timeout_s; });
    dt_max_ = each([](const Params& q) { return q.guard.dt_max_s; });
    safe_ = each([](const Params& q) { return StepGuard<double>::safe_command(q.guard, q.u_min, q.u_max); });
    configured_ = true;
    reset();
    return {};
  }

  /// Every lane: w <- 0, derivative filter and start-up clock restarted, held command <- 0 clipped.
  void reset() {
    for (auto& w : w_) w = V(0);
    x_prev_ = d_ = V(0);
    d_primed_ = M(false);
    elapsed_ = carry_ = V(0);
    y_acc_ = since_ = held_ = last_dt_ = V(0);
    g_primed_ = M(false);
    u_last_ = clamp(V(0), u_min_, u_max_);
    e2_ = e2_dot_ = S_ = u_hat_ = u_sd_ = delta_bar_ = Q_used_ = V(0);
    status_ = Statuses<N>{};
    abs_w_max_ = V(0);
  }

  /// One control step of every lane: references y_d, measurements y [output unit], dt since the
  /// last step [s], one per lane.
  NANFSMC_LANES_FLATTEN Result step(V reference, const V& measurement, const V& dt) noexcept {
    Result out;
    if (!configured_) {
      out.command = safe_;
      for (auto& s : out.status) s = Status::not_configured;
      return out;
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Statuses<N>& st = out.status;
    // The guards' screening (StepGuard::screen), per lane.
    const M dt_ok = stdx::isfinite(dt) && dt > V(0) && dt <= dt_max_;
    const M y_bad = !stdx::isfinite(measurement);
    const M y_out = !y_bad && (measurement < y_min_ || measurement > y_max_);
    M y_jump = !y_bad && !y_out && g_primed_ && rate_max_ < V(kInf) && dt_ok;
    if (any(y_jump)) y_jump = y_jump && stdx::abs(measurement - y_acc_) > rate_max_ * (since_ + dt);
    const M r_bad = !stdx::isfinite(reference);
    const M r_out = !r_bad && (reference < r_min_ || reference > r_max_);
    reference = select(r_out, clamp(reference, r_min_, r_max_), reference);
    flag<N>(st, !dt_ok, Status::dt_invalid);
    flag<N>(st, y_bad, Status::measurement_invalid);
    flag<N>(st, y_out || y_jump, Status::measurement_implausible);
    flag<N>(st, r_bad, Status::reference_invalid);
    flag<N>(st, r_out, Status::reference_clamped);
    const M rejected = !dt_ok || y_bad || y_out || y_jump || r_bad;

    const V e2 = reference - measurement;  // Eq. (17)
    // Back after a timed-out hold, or before the first sample: e2_dot = 0.
    const V e2_dot = select(held_ >= hold_timeout_ || !d_primed_, V(0), (tau_ * d_ + (e2 - x_prev_)) / (tau_ + dt));
    V e_bar = k_e2_ * e2, e_bar_dot = k_e2dot_ * e2_dot;
    if (any(clip_)) {
      e_bar = select(clip_, clamp(e_bar, V(-1), V(1)), e_bar);
      e_bar_dot = select(clip_, clamp(e_bar_dot, V(-1), V(1)), e_bar_dot);
    }
    const V S = e_bar_dot + k1_ * e_bar;  // Eq. (16)
    V h[kSlots];
    for (std::size_t i = 0; i < kSlots; ++i) {
      if (i >= std::size_t(Neurons)) { h[i] = V(0); continue; }  // padding slot
      const V d0 = c_[0][i] - e_bar, d1 = c_[1][i] - e_bar_dot;
      h[i] = exp_nonpositive<N>(-(d0 * d0 + d1 * d1) * inv_two_rho2_[i]);  // Eq. (8)
    }

    const M startup = elapsed_ < startup_s_;
    const V Q_inv = select(startup, startup_Q_inv_, Q_inv_);
    const V u_hat_before = any(output_first_) ? output(h, w_) : V(0);
    V w[kSlots];
    update(Q_inv, w, h, S, dt);  // Eq. (26)
    const V hw = output(h, w);   // Eq. (6)
    const V u_hat = select(output_first_, u_hat_before, hw);

    const V delta_bar = select(startup, startup_delta_, gain_delta_bar(e2));  // Eq. (30)
    const V abs_s = stdx::abs(S);
    const V sgn = select(S > V(0), V(1), select(S < V(0), V(-1), V(0)));
    const V sw = any(phi_ > V(0)) ? select(phi_ > V(0), clamp(S / phi_, V(-1), V(1)), sgn) : sgn;
    const V u_sd = (delta_bar + gamma_k_ * abs_s) * sw;  // Eq. (28)
    V u = u_hat + u_sd;                                   // Eq. (13)
    const M internal = !rejected && !(stdx::isfinite(u) && stdx::isfinite(hw) && stdx::isfinite(e2_dot));
    const M high = u > u_max_;
    u = select(high, u_max_, u);
    const M low = u < u_min_;
    u = select(low, u_min_, u);
    const M ok = !rejected && !internal;
    const M frozen = freeze_ && ((high && S > V(0)) || (low && S < V(0)));
    if (any(internal))
      for (int l = 0; l < N; ++l) {
        const auto k = std::size_t(l);
        if (internal[k]) st[k] = Status::internal_fault;  // as the scalar step: the step is discarded
      }
    flag<N>(st, ok && high, Status::saturated_high);
    flag<N>(st, ok && low, Status::saturated_low);

    // Commit the accepted lanes (derivative filter, guard, weights, clock, command, diagnostics);
    // when every lane is accepted (the usual step) by plain copies.
    const bool all_ok = all(ok);
    auto take = [&](V& dst, const V& src) { dst = all_ok ? src : select(ok, src, dst); };
    take(x_prev_, e2);
    take(d_, e2_dot);
    d_primed_ = d_primed_ || ok;
    take(y_acc_, measurement);
    take(since_, V(0));
    take(held_, V(0));
    take(last_dt_, dt);
    g_primed_ = g_primed_ || ok;
    const M take_w = ok && !frozen;
    if (all(take_w)) {
      for (std::size_t i = 0; i < kSlots; ++i) w_[i] = w[i];
    } else if (any(take_w)) {
      for (std::size_t i = 0; i < kSlots; ++i) w_[i] = select(take_w, w[i], w_[i]);
    }
    const V y = dt - carry_;  // compensated (Kahan) sum of dt
    const V t = elapsed_ + y;
    take(carry_, (t - elapsed_) - y);
    take(elapsed_, t);
    take(u_last_, u);
    take(e2_, e2);
    take(e2_dot_, e2_dot);
    take(S_, S);
    take(u_hat_, u_hat);
    take(u_sd_, u_sd);
    take(delta_bar_, delta_bar);
    take(Q_used_, Q_inv);

    // Reject the others (StepGuard::reject): the hold grows by dt (the last valid dt when dt is bad).
    const M held = !ok;
    if (!all_ok) {
      constexpr double kMax = std::numeric_limits<double>::max();
      const V dt_hold = select(dt_ok, dt, last_dt_);
      const V since = since_ + dt_hold, held_s = held_ + dt_hold;
      since_ = select(held, select(V(kMax) < since, V(kMax), since), since_);
      held_ = select(held, select(V(kMax) < held_s, V(kMax), held_s), held_);
      const M timeout = held && held_ >= hold_timeout_;
      flag<N>(st, timeout, Status::hold_timeout);
      u_last_ = select(timeout, safe_, u_last_);
    }
    status_ = st;
    abs_w_max_ = stdx::abs(w_[0]);  // max_i |w_i| per lane, for the observers (one pass, not one per lane)
    for (std::size_t i = 1; i < std::size_t(Neurons); ++i) abs_w_max_ = stdx::max(abs_w_max_, stdx::abs(w_[i]));
    out.command = u_last_;
    return out;
  }

  /// Lane l's diagnostics, as the scalar controller's diagnostics() after the same steps.
  ChannelDiagnostics<double> diagnostics(int l) const {
    const auto k = std::size_t(l);
    return {e2_[k], e2_dot_[k], S_[k], u_hat_[k], u_sd_[k], delta_bar_[k], Q_used_[k], u_last_[k], status_[k]};
  }
  /// Lane l's weights w, Eq. (9).
  typename Controller::Weights weights(int l) const {
    typename Controller::Weights w;
    for (int i = 0; i < Neurons; ++i) w(i) = w_[std::size_t(i)][std::size_t(l)];
    return w;
  }
  /// max_i |w_i| of every lane after the last step (0 before the first).
  const V& max_abs_weight() const { return abs_w_max_; }
  /// The last command of every lane (the one held after a rejected sample).
  const V& last_command() const { return u_last_; }
  /// The statuses of the last step.
  const Statuses<N>& statuses() const { return status_; }

 private:
  // u_hat = h^T w, Eq. (6), summed in the scalar RbfNetwork::lane_output order: Packet partial
  // sums over the slots, then a halving tree.
  static V output(const V (&h)[kSlots], const V (&w)[kSlots]) {
    constexpr std::size_t P = std::size_t(Rbf::Packet);
    V acc[P];
    for (std::size_t j = 0; j < P; ++j) acc[j] = h[j] * w[j];
    for (std::size_t k = P; k < kSlots; k += P)
      for (std::size_t j = 0; j < P; ++j) acc[j] += h[k + j] * w[k + j];
    for (std::size_t n = P; n > 1; n /= 2)
      for (std::size_t j = 0; j < n / 2; ++j) acc[j] = acc[j] + acc[j + n / 2];
    return acc[0];
  }
  // AdaptiveLaw::update, per lane: dead zone, leakage, Eq. (26), projection; w from w_.
  void update(const V& Q_inv, V (&w)[kSlots], const V (&h)[kSlots], const V& S, const V& dt) const {
    const V abs_s = stdx::abs(S);
    const M adapt = !(abs_s <= dead_zone_ && dead_zone_ > V(0));
    const V gain = select(continuous_, Q_inv * dt, Q_inv);
    for (std::size_t i = 0; i < kSlots; ++i) w[i] = w_[i];
    const M leaky = sigma_ > V(0) || nu_ > V(0);
    if (any(leaky)) {
      const V leak = sigma_ + nu_ * abs_s;
      const M shrink = leaky && leak > V(0);
      const V f = fmax0(V(1) - gain * leak);  // never past zero
      for (std::size_t i = 0; i < kSlots; ++i) w[i] = select(shrink, w[i] * f, w[i]);
    }
    const V g = gain * S;
    for (std::size_t i = 0; i < kSlots; ++i) w[i] += g * h[i];
    const M bounded = w_max_ < V(std::numeric_limits<double>::infinity());
    if (any(bounded)) {
      const M box = bounded && box_, ball = bounded && !box_;
      for (std::size_t i = 0; i < kSlots; ++i)
        w[i] = select(box, select(w[i] < -w_max_, -w_max_, select(w[i] > w_max_, w_max_, w[i])), w[i]);
      if (any(ball)) {
        V n2(0);
        for (std::size_t i = 0; i < kSlots; ++i) n2 += w[i] * w[i];
        const V n = stdx::sqrt(n2);
        const M scale = ball && n > w_max_;
        const V f = w_max_ / n;
        for (std::size_t i = 0; i < kSlots; ++i) w[i] = select(scale, w[i] * f, w[i]);
      }
    }
    if (!all(adapt))
      for (std::size_t i = 0; i < kSlots; ++i) w[i] = select(adapt, w[i], w_[i]);  // dead zone: no update
  }
  // delta_bar of Eq. (30) from each lane's own gain policy (a table look-up per lane).
  V gain_delta_bar(const V& e2) const {
    return gather<double, N>([&](int l) { return gain_[std::size_t(l)].delta_bar(e2[std::size_t(l)]); });
  }

  // Settings, one value per lane.
  V c_[2][kSlots]{}, inv_two_rho2_[kSlots]{};
  V k1_{}, k_e2_{}, k_e2dot_{}, tau_{};
  V Q_inv_{}, w_max_{}, sigma_{}, nu_{}, dead_zone_{}, gamma_k_{}, phi_{};
  V startup_s_{}, startup_Q_inv_{}, startup_delta_{}, u_min_{}, u_max_{};
  V y_min_{}, y_max_{}, rate_max_{}, r_min_{}, r_max_{}, hold_timeout_{}, dt_max_{}, safe_{};
  M clip_{false}, continuous_{false}, box_{false}, output_first_{false}, freeze_{false};
  std::array<GainPolicy, std::size_t(N)> gain_{};
  // State, one value per lane.
  V w_[kSlots]{};
  V x_prev_{}, d_{}, elapsed_{}, carry_{}, u_last_{};
  V y_acc_{}, since_{}, held_{}, last_dt_{};
  M d_primed_{false}, g_primed_{false};
  // Diagnostics of the last step.
  V e2_{}, e2_dot_{}, S_{}, u_hat_{}, u_sd_{}, delta_bar_{}, Q_used_{};
  Statuses<N> status_{};
  V abs_w_max_{};
  bool configured_ = false;
};

}  // namespace nanfsmc::lanes
