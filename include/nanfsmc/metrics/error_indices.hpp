#pragma once
// Error-based performance indices (Tables III-V), standard definitions in seconds, computed by
// the rectangle rule on the samples of e = y_d - y:
//   IAE = sum |e_k| Ts        [out s]       ISE = sum e_k^2 Ts   [cm^2 s]
//   MAE = mean |e_k|          [cm]        ITAE = sum t_k |e_k| Ts  [cm s^2]
// The paper's tables use another scale (IAE/MAE ~ 590 s in runs of ~800 s, ITAE/IAE ~ 5900 s;
// paper-reading note 11): compare ours with theirs by ratios between controllers.
#include <cmath>
#include <cstddef>
#include <vector>

namespace nanfsmc {

struct ErrorIndices {
  double IAE = 0, ISE = 0, MAE = 0, ITAE = 0;
  std::size_t samples = 0;
};

/// e = reference - output over samples [begin, end) of equally spaced samples t_k.
template <typename Scalar>
ErrorIndices error_indices(const std::vector<Scalar>& t_s, const std::vector<Scalar>& reference,
                           const std::vector<Scalar>& output, std::size_t begin = 0,
                           std::size_t end = static_cast<std::size_t>(-1)) {
  ErrorIndices m;
  end = std::min(end, t_s.size());
  if (end <= begin + 1) return m;
  const double Ts = double(t_s[begin + 1] - t_s[begin]);
  for (std::size_t k = begin; k < end; ++k) {
    const double e = double(reference[k]) - double(output[k]);
    m.IAE += std::fabs(e) * Ts;
    m.ISE += e * e * Ts;
    m.ITAE += double(t_s[k]) * std::fabs(e) * Ts;
  }
  m.samples = end - begin;
  m.MAE = m.IAE / (Ts * double(m.samples));
  return m;
}

/// Total variation of a command, sum |u_k - u_{k-1}| [input unit].
template <typename Scalar>
double total_variation(const std::vector<Scalar>& u, std::size_t begin = 0, std::size_t end = static_cast<std::size_t>(-1)) {
  end = std::min(end, u.size());
  double tv = 0;
  for (std::size_t k = begin + 1; k < end; ++k) tv += std::fabs(double(u[k]) - double(u[k - 1]));
  return tv;
}

}  // namespace nanfsmc
