// SPDX-License-Identifier: BSD-3-Clause
// nanfsmc._core: the MIMO quadruple tank. Johansson's two settings, the operating points and the
// linearization, the QTS benchmark's scenario, rig and pairing (nanfsmc.qts_run runs it from
// Python). The QTS table is in bind_study.cpp (the study layer). Conversion only.
#include <pybind11/complex.h>

#include <nanfsmc/plants/quadruple_tank_linearization.hpp>
#include <nanfsmc/presets/quadruple_tank.hpp>

#include <complex>

#include "bind_concepts.hpp"
#include "bind_records.hpp"

namespace nanfsmc::bindings {

using QTP = QuadrupleTank<double>::Params;
using QTLin = QuadrupleTankLinearization<double>;
using QTOp = QuadrupleTankOperatingPoint<double>;
using Complex = std::complex<double>;

static const QTP& to_params(py::handle h, const char* where) {
  if (!py::isinstance<QTP>(h)) type_error(where, "params", "a QuadrupleTank", h);
  return h.cast<const QTP&>();
}

/// G(s) at a complex s (-> (2, 2)) or at every element of an array of s (-> s.shape + (2, 2)).
static py::object transfer_matrix(const QTLin& L, py::handle s) {
  const auto in = to_array<Complex>(s, "QuadrupleTankLinearization.transfer_matrix()", "s");
  if (!py::isinstance<py::array>(s) && !py::isinstance<py::sequence>(s))
    return py::cast(L.transfer_matrix(in.data()[0]));
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  shape.insert(shape.end(), {2, 2});
  py::array_t<Complex> out(shape);
  for (py::ssize_t k = 0; k < in.size(); ++k) {
    const auto G = L.transfer_matrix(in.data()[k]);
    for (int i = 0; i < 4; ++i) out.mutable_data()[k * 4 + i] = G(i / 2, i % 2);
  }
  return std::move(out);
}

void bind_mimo(py::module_& m) {
  m.def("quadruple_tank_minimum_phase", &quadruple_tank_minimum_phase<double>,
        "Setting P- (Johansson Table 2): k1 = 3.33, k2 = 3.35 cm^3/(V s), gamma1 = 0.70, gamma2 = 0.60.");
  m.def("quadruple_tank_nonminimum_phase", &quadruple_tank_nonminimum_phase<double>,
        "Setting P+ (Johansson Table 2): k1 = 3.14, k2 = 3.29 cm^3/(V s), gamma1 = 0.43, gamma2 = 0.34.");
  m.def(
      "quadruple_tank_params",
      [](py::handle s) { return quadruple_tank_params<double>(to_setting(s, "quadruple_tank_params()")); },
      py::arg("setting"), "The plant of setting 'P-' or 'P+'.");
  m.def(
      "quadruple_tank_v0",
      [](py::handle s) { return quadruple_tank_v0<double>(to_setting(s, "quadruple_tank_v0()")); },
      py::arg("setting"),
      "Johansson's operating voltages (v1, v2) [V] of setting 'P-' (3.00 V) or 'P+' (3.15 V).");

  // ---- operating points and linearization ----
  bind_record<QTOp>(
      m, "QuadrupleTankOperatingPoint", "Pump voltages and the equilibrium levels they give.",
      field("v_V", &QTOp::v_V, "pump voltages (v1, v2) [V]"),
      field("h_cm", &QTOp::h_cm, "equilibrium levels (h1, h2, h3, h4) [cm]"),
      field("feasible", &QTOp::feasible,
            "v finite and >= 0 and every level within [0, height_cm] (False e.g. for gamma1 + gamma2 = 1)"));
  m.def(
      "quadruple_tank_equilibrium",
      [](py::handle params, py::handle v) {
        const char* w = "quadruple_tank_equilibrium()";
        return quadruple_tank_equilibrium<double>(to_params(params, w), to_fixed_vec<2>(v, w, "v_V", true));
      },
      py::arg("params"), py::arg("v_V"),
      "Equilibrium levels (h1, h2, h3, h4) [cm] for constant pump voltages v_V (a pair, or one value for "
      "both) [V].\n"
      "Levels above the tank height are returned as computed (the tank would overflow).");
  m.def(
      "quadruple_tank_operating_point",
      [](py::handle params, py::handle h1, py::handle h2) {
        const char* w = "quadruple_tank_operating_point()";
        return quadruple_tank_operating_point<double>(to_params(params, w), to_double(h1, w, "h1_cm"),
                                                      to_double(h2, w, "h2_cm"));
      },
      py::arg("params"), py::arg("h1_cm"), py::arg("h2_cm"),
      "The voltages that hold the lower tanks at (h1_cm, h2_cm) [cm] at equilibrium, with all four levels.");

  bind_record<QTLin>(
      m, "QuadrupleTankLinearization",
      "Linear model at an operating point (Johansson Sec. III), deviation variables x = h - h0 "
      "[cm],\nu = v - v0 [V], y = kc (h1, h2) [V].",
      field("plant", &QTLin::plant, "the QuadrupleTank linearized"),
      field("v0_V", &QTLin::v0_V, "operating voltages (2,) [V]"),
      field("h0_cm", &QTLin::h0_cm, "equilibrium levels (4,) [cm]"),
      field("T_s", &QTLin::T_s, "time constants T_i = A_i/a_i sqrt(2 h0_i/g) (4,) [s]"),
      field("A", &QTLin::A, "A (4, 4) [1/s]"), field("B", &QTLin::B, "B (4, 2) [cm/(V s)]"),
      field("C", &QTLin::C, "C (2, 4) [V/cm]"))
      .def_property_readonly("dc_gain", &QTLin::dc_gain, "steady-state gain G(0) = -C A^-1 B (2, 2) [V/V]")
      .def_property_readonly("rga", &QTLin::rga, "relative gain array G0 .* (G0^-1)^T (2, 2)")
      .def_property_readonly("lambda_", &QTLin::lambda,
                             "lambda = RGA_11 = gamma1 gamma2 / (gamma1 + gamma2 - 1) (Johansson Sec. IV)")
      .def_property_readonly(
          "transmission_zeros",
          [](const QTLin& L) {
            const auto z = L.transmission_zeros();
            return Eigen::Vector2cd(z[0], z[1]);
          },
          "the two transmission zeros [rad/s] (complex, real-valued), sorted by real part")
      .def_property_readonly("minimum_phase", &QTLin::minimum_phase,
                             "every transmission zero in the open left half plane (gamma1 + gamma2 > 1)")
      .def("transfer_matrix", &transfer_matrix, py::arg("s"),
           "G(s) = C (sI - A)^-1 B [V/V] at complex frequency s (e.g. 1j * omega): (2, 2) complex; for an "
           "array of s,\nshape s.shape + (2, 2).");
  m.def(
      "quadruple_tank_linearize",
      [](py::handle params, py::handle v0) {
        const char* w = "quadruple_tank_linearize()";
        return quadruple_tank_linearize<double>(to_params(params, w), to_fixed_vec<2>(v0, w, "v0_V", true));
      },
      py::arg("params"), py::arg("v0_V"),
      "Linearization of params at the equilibrium of the pump voltages v0_V (a pair, or one value for both) "
      "[V];\n"
      "e.g. quadruple_tank_linearize(quadruple_tank_params('P+'), quadruple_tank_v0('P+')).");

  // ---- the QTS benchmark: its words, pairing, scenario and rig ----
  using C = QtsController;
  using P = QtsPairing;
  py::dict names;  // spec word -> name
  for (const auto& [word, c] : std::vector<std::pair<const char*, C>>{{"nanfsmc", C::nanfsmc},
                                                                      {"ansmc", C::ansmc},
                                                                      {"pid", C::pid},
                                                                      {"nanfsmc_cross", C::nanfsmc_cross}})
    names[word] = to_string(c);
  m.attr("QTS_CONTROLLERS") = names;
  m.attr("QTS_SETTINGS") = py::make_tuple("P-", "P+");
  const std::vector<std::pair<const char*, P>> pairings = {
      {"rga", P::rga}, {"diagonal", P::diagonal}, {"swapped", P::swapped}};
  m.attr("QTS_PAIRINGS") = py::make_tuple(pairings[0].first, pairings[1].first, pairings[2].first);
  m.def(
      "qts_pairing",
      [pairings](py::handle s, py::handle p) {
        const char* w = "qts_pairing()";
        const auto a = qts::pairing(to_setting(s, w), to_word(p, w, "pairing", pairings));
        return std::make_pair(a[0], a[1]);
      },
      py::arg("setting") = "P-", py::arg("pairing") = "rga",
      "The pump (0-based) each channel drives: (pump of y1, pump of y2). 'rga': diagonal in P-, swapped in "
      "P+.");
  m.def(
      "qts_benchmark",
      [](py::handle k) {
        const double ks = to_positive_double(k, "qts_benchmark()", "time_scale");
        return qts::benchmark<double>(ks);
      },
      py::arg("time_scale") = 1.0,
      "The QTS benchmark (2 channels, levels in cm, from empty tanks): y_d1 10 -> 13 (400 s) -> 9 (1200 s),\n"
      "y_d2 11 -> 14 (800 s); at 1500 s water equal to 5 cm of level poured into upper tank 3; 1800 s.\n"
      "time_scale < 1 shortens every time (the levels stay).");
  m.def(
      "qts_rig",
      [](py::handle seed, py::handle delay_s, py::handle noise_std) {
        const char* w = "qts_rig()";
        const auto r = qts::rig<double>(to_uint64(seed, w, "seed"), to_double(delay_s, w, "delay_s"),
                                        to_double(noise_std, w, "noise_std"));
        check(RigConfig<double>::validate(r), "qts_rig");
        return r;
      },
      py::arg("seed") = 1, py::arg("delay_s") = 1.0, py::arg("noise_std") = 0.1,
      "The QTS rig: Ts = 0.01 s, 1 RK4 step per sample, pumps [0, 10] V, measurement delay [s], sensor\n"
      "noise [cm], noise seed; every 10th sample traced (0.1 s).");
}

}  // namespace nanfsmc::bindings
