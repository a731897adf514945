#pragma once
// Gaussian radial-basis-function network, paper Eqs. (6)-(9).
//   h_i(x) = exp(-||x - c_i||^2 / (2 rho_i^2))      Eq. (8)
//   u_hat  = h(x)^T w                               Eq. (6)
// Sizes are compile-time; no allocation after construction.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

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

  RbfNetwork() { update_cache(); }
  explicit RbfNetwork(const Params& p) : params_(p) {
    throw_if_error(validate(p));
    update_cache();
  }
  /// Non-throwing configuration; leaves the network unchanged on error.
  ConfigError configure(const Params& p) {
    if (auto e = validate(p)) return e;
    params_ = p;
    update_cache();
    w_.setZero();
    return {};
  }

  /// h(x), Eq. (8).
  Activations activations(const Input& x) const {
    Activations h;
    for (int i = 0; i < Neurons; ++i)
      h(i) = std::exp(-(x - params_.centres.col(i)).squaredNorm() * inv_two_rho2_(i));
    return h;
  }
  /// u_hat = h^T w, Eq. (6).
  Scalar output(const Activations& h) const { return h.dot(w_); }
  Scalar output_at(const Input& x) const { return output(activations(x)); }

  const Weights& weights() const { return w_; }
  void set_weights(const Weights& w) { w_ = w; }
  void reset_weights() { w_.setZero(); }
  const Params& params() const { return params_; }

  // ---- centre layouts (configuration time) -------------------------------------
  /// Grid: the Cartesian product of one axis per input, first input varying slowest.
  /// Needs prod(axis sizes) == Neurons.
  static ConfigError grid_centres(const std::array<std::vector<Scalar>, std::size_t(Inputs)>& axes, Centres& out) {
    long n = 1;
    for (int j = 0; j < Inputs; ++j) {
      if (axes[std::size_t(j)].empty()) return detail::error("grid_axes.size", 0.0, "each axis needs >= 1 value", j);
      n *= static_cast<long>(axes[std::size_t(j)].size());
    }
    if (n != Neurons) return detail::error("grid_axes.product", double(n), "product of axis sizes must equal Neurons");
    std::array<std::size_t, std::size_t(Inputs)> idx{};
    for (int i = 0; i < Neurons; ++i) {
      for (int j = 0; j < Inputs; ++j) out(j, i) = axes[std::size_t(j)][idx[std::size_t(j)]];
      for (int j = Inputs - 1; j >= 0; --j) {  // odometer, last input fastest
        const auto ju = std::size_t(j);
        if (++idx[ju] < axes[ju].size()) break;
        idx[ju] = 0;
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
  void update_cache() {
    for (int i = 0; i < Neurons; ++i) inv_two_rho2_(i) = Scalar(1) / (Scalar(2) * params_.rho(i) * params_.rho(i));
  }
  Params params_{};
  Activations inv_two_rho2_ = Activations::Constant(Scalar(0.5));
  Weights w_ = Weights::Zero();
};

}  // namespace nanfsmc
