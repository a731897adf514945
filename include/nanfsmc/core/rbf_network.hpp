#pragma once
// Gaussian radial-basis-function network, paper Eqs. (6)-(9).
//   h_i(x) = exp(-||x - c_i||^2 / (2 rho_i^2))      Eq. (8)
//   u_hat  = h(x)^T w                               Eq. (6)
// Sizes are compile-time; no allocation after construction.
//
// Layout for speed (real-time reasons, same equations): the centres are stored per input over
// `Lanes` >= Neurons slots, Neurons rounded up to a multiple of Eigen's SIMD packet of Scalar (16
// for the paper's 15 neurons with SSE2/AVX; Lanes = Neurons without SIMD, e.g. on a Cortex-M4).
// Eq. (8) is then evaluated for all lanes at once with Eigen's packet exp (no libm call, no
// -ffast-math needed); the padding lanes are zeroed and never reach the output.
// Accuracy of Eigen's exp (Eigen 3.4, Cephes polynomial/rational forms) against std::exp over the
// arguments Eq. (8) can produce (tests/core/test_fast_paths.cpp, 10^6 random inputs): <= 1 ulp in
// float, <= 2 ulp in double; the relative error of h, and so of u_hat, is below 3e-16 / 1.2e-7.
// `Exp::std_exp` evaluates the same layout with std::exp (the reference path, and what a
// target without SIMD gets anyway, since Eigen's scalar exp is std::exp).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

/// How Eq. (8)'s exponentials are evaluated.
enum class RbfExp {
  packet,   ///< Eigen's vectorized exp over all lanes (default; <= 2 ulp from std::exp, 1 in float)
  std_exp,  ///< std::exp per neuron (reference)
};

template <typename Scalar_, int Inputs_, int Neurons_>
class RbfNetwork {
  static_assert(Inputs_ >= 1, "RbfNetwork: Inputs must be >= 1");
  static_assert(Neurons_ >= 1, "RbfNetwork: Neurons must be >= 1");

 public:
  using Scalar = Scalar_;
  static constexpr int Inputs = Inputs_;
  static constexpr int Neurons = Neurons_;
  using Input = Eigen::Matrix<Scalar, Inputs, 1>;
  using Activations = Eigen::Matrix<Scalar, Neurons, 1>;  ///< h, Eq. (7)
  using Weights = Eigen::Matrix<Scalar, Neurons, 1>;      ///< w, Eq. (9)
  using Centres = Eigen::Matrix<Scalar, Inputs, Neurons>; ///< column i = c_i
  /// Neurons rounded up to Eigen's packet size for Scalar (1 without SIMD).
  static constexpr int Packet = Eigen::internal::packet_traits<Scalar>::size;
  static constexpr int Lanes = (Neurons + Packet - 1) / Packet * Packet;
  using LaneArray = Eigen::Array<Scalar, Lanes, 1>;

  struct Params {
    Centres centres = Centres::Zero();             ///< c_i, in normalized units
    Activations rho = Activations::Constant(Scalar(1));  ///< widths rho_i (> 0)

    /// Equal widths rho_i = rho (the paper: rho^2 = 0.35).
    void set_equal_width(Scalar rho_all) { rho.setConstant(rho_all); }
  };

  static ConfigError validate(const Params& p) {
    for (int i = 0; i < Neurons; ++i) {
      if (auto e = detail::require_positive("rho", p.rho(i), i)) return e;
      for (int j = 0; j < Inputs; ++j)
        if (auto e = detail::require_finite("centres", p.centres(j, i), j * Neurons + i)) return e;
    }
    return {};
  }

  RbfNetwork() { store(Params{}); }
  explicit RbfNetwork(const Params& p) {
    throw_if_error(validate(p));
    store(p);
  }
  /// Non-throwing configuration; leaves the network unchanged on error.
  ConfigError configure(const Params& p) {
    if (auto e = validate(p)) return e;
    store(p);
    w_.setZero();
    return {};
  }

  /// h(x), Eq. (8), on all lanes (padding lanes are 0).
  template <RbfExp E = RbfExp::packet>
  LaneArray lane_activations(const Input& x) const {
    LaneArray d2 = (c_.col(0) - x(0)).square();
    for (int j = 1; j < Inputs; ++j) d2 += (c_.col(j) - x(j)).square();
    LaneArray arg = -d2 * inv_two_rho2_;
    LaneArray h;
    if constexpr (E == RbfExp::packet) {
      h = arg.exp();
    } else {
      for (int i = 0; i < Lanes; ++i) h(i) = std::exp(arg(i));
    }
    if constexpr (Lanes > Neurons) h.template tail<Lanes - Neurons>().setZero();
    return h;
  }
  /// h(x), Eq. (8).
  template <RbfExp E = RbfExp::packet>
  Activations activations(const Input& x) const {
    return lane_activations<E>(x).template head<Neurons>().matrix();
  }
  /// u_hat = h^T w, Eq. (6).
  Scalar output(const Activations& h) const { return h.dot(w_); }
  Scalar output_at(const Input& x) const { return output(activations(x)); }

  const Weights& weights() const { return w_; }
  void set_weights(const Weights& w) { w_ = w; }
  void reset_weights() { w_.setZero(); }
  /// The parameters as configured (rebuilt from the stored layout: centres are not kept twice).
  Params params() const {
    Params p;
    p.centres = c_.template topRows<Neurons>().transpose();
    p.rho = rho_;
    return p;
  }

  // ---- centre layouts (configuration time) -------------------------------------
  /// Grid: the Cartesian product of one axis per input, first input varying slowest.
  /// Needs prod(axis sizes) == Neurons.
  static ConfigError grid_centres(const std::array<std::vector<Scalar>, Inputs>& axes, Centres& out) {
    long n = 1;
    for (int j = 0; j < Inputs; ++j) {
      if (axes[j].empty()) return detail::error("grid_axes.size", 0.0, "each axis needs >= 1 value", j);
      n *= static_cast<long>(axes[j].size());
    }
    if (n != Neurons) return detail::error("grid_axes.product", double(n), "product of axis sizes must equal Neurons");
    std::array<std::size_t, Inputs> idx{};
    for (int i = 0; i < Neurons; ++i) {
      for (int j = 0; j < Inputs; ++j) out(j, i) = axes[j][idx[j]];
      for (int j = Inputs - 1; j >= 0; --j) {  // odometer, last input fastest
        if (++idx[j] < axes[j].size()) break;
        idx[j] = 0;
      }
    }
    return {};
  }
  /// Diagonal: centre i = (c_i, ..., c_i) on every input (RBF-control textbook layout),
  /// with c evenly spaced on [lo, hi].
  static Centres diagonal_centres(Scalar lo, Scalar hi) {
    Centres c;
    for (int i = 0; i < Neurons; ++i) {
      const Scalar v = Neurons == 1 ? (lo + hi) / 2 : lo + (hi - lo) * Scalar(i) / Scalar(Neurons - 1);
      c.col(i).setConstant(v);
    }
    return c;
  }

 private:
  void store(const Params& p) {
    c_.setZero();
    inv_two_rho2_.setZero();
    c_.template topRows<Neurons>() = p.centres.transpose();
    rho_ = p.rho;
    for (int i = 0; i < Neurons; ++i) inv_two_rho2_(i) = Scalar(1) / (Scalar(2) * p.rho(i) * p.rho(i));
  }
  Eigen::Array<Scalar, Lanes, Inputs> c_;  ///< column j: input j of every centre (structure of arrays)
  LaneArray inv_two_rho2_;                 ///< 1 / (2 rho_i^2); 0 on padding lanes
  Activations rho_;                        ///< rho_i as given (kept for params())
  Weights w_ = Weights::Zero();
};

}  // namespace nanfsmc
