// nanfsmc._core: the MIMO quadruple tank. Johansson's plant and its two settings, the operating
// points and the linearization, and one run of the QTS benchmark (a 2-channel Trace). The QTS
// table is in bind_study.cpp (the study layer).
// Conversion only; runs release the GIL.
#include <pybind11/complex.h>

#include <nanfsmc/plants/quadruple_tank.hpp>
#include <nanfsmc/plants/quadruple_tank_linearization.hpp>
#include <nanfsmc/presets/quadruple_tank.hpp>

#include <complex>

#include "bind_concepts.hpp"

namespace nanfsmc::bindings {

using QT = QuadrupleTank<double>;
using QTP = QT::Params;
using QTLin = QuadrupleTankLinearization<double>;
using QTOp = QuadrupleTankOperatingPoint<double>;

// ---- argument conversions ----------------------------------------------------------------------------

/// The QTS controllers by their spec word (the keys of QTS_CONTROLLERS).
static const std::vector<std::pair<const char*, QtsController>>& qts_controllers() {
  using Q = QtsController;
  static const std::vector<std::pair<const char*, Q>> v = {
      {"nanfsmc", Q::nanfsmc}, {"ansmc", Q::ansmc}, {"pid", Q::pid}, {"nanfsmc_cross", Q::nanfsmc_cross}};
  return v;
}

/// A QTS controller by its spec word or its name ('nanfsmc' or 'NANFSMC', ...).
static QtsController to_qts_controller(py::handle h, const char* where) {
  auto words = qts_controllers();
  for (const auto& c : qts_controllers()) words.emplace_back(to_string(c.second), c.second);
  return to_word(h, where, "controller", words);
}

static QtsPairing to_pairing(py::handle h, const char* where) {
  using P = QtsPairing;
  return to_word<P>(h, where, "pairing",
                    {{"rga", P::rga}, {"diagonal", P::diagonal}, {"swapped", P::swapped}});
}

static const QTP& to_params(py::handle h, const char* where) {
  if (!py::isinstance<QTP>(h)) type_error(where, "params", "a QuadrupleTank", h);
  return h.cast<const QTP&>();
}

static py::array_t<std::complex<double>> to_numpy_complex(const std::array<std::complex<double>, 2>& z) {
  py::array_t<std::complex<double>> a(2);
  for (py::ssize_t i = 0; i < 2; ++i) a.mutable_at(i) = z[std::size_t(i)];
  return a;
}

// ---- bind --------------------------------------------------------------------------------------------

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
      [](py::handle s) {
        const auto v = quadruple_tank_v0<double>(to_setting(s, "quadruple_tank_v0()"));
        return to_numpy(v);
      },
      py::arg("setting"),
      "Johansson's operating voltages (v1, v2) [V] of setting 'P-' (3.00 V) or 'P+' (3.15 V).");

  // ---- operating points and linearization ----
  py::class_<QTOp>(m, "QuadrupleTankOperatingPoint", "Pump voltages and the equilibrium levels they give.")
      .def_property_readonly(
          "v_V", [](const QTOp& o) { return to_numpy(o.v_V); }, "pump voltages (v1, v2) [V]")
      .def_property_readonly(
          "h_cm", [](const QTOp& o) { return to_numpy(o.h_cm); }, "equilibrium levels (h1, h2, h3, h4) [cm]")
      .def_readonly(
          "feasible", &QTOp::feasible,
          "v finite and >= 0 and every level within [0, height_cm] (False e.g. for gamma1 + gamma2 = 1)")
      .def("__repr__", [](const QTOp& o) {
        return "QuadrupleTankOperatingPoint(v_V=(" + fmt_number(o.v_V(0)) + ", " + fmt_number(o.v_V(1)) +
               "), h_cm=(" + fmt_number(o.h_cm(0)) + ", " + fmt_number(o.h_cm(1)) + ", " +
               fmt_number(o.h_cm(2)) + ", " + fmt_number(o.h_cm(3)) +
               "), feasible=" + (o.feasible ? "True" : "False") + ")";
      });
  m.def(
      "quadruple_tank_equilibrium",
      [](py::handle params, py::handle v) {
        const char* w = "quadruple_tank_equilibrium()";
        const auto h =
            quadruple_tank_equilibrium<double>(to_params(params, w), to_fixed_vec<2>(v, w, "v_V", true));
        return to_numpy(h);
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

  py::class_<QTLin>(
      m, "QuadrupleTankLinearization",
      "Linear model at an operating point (Johansson Sec. III), deviation variables x = h - h0 [cm],\n"
      "u = v - v0 [V], y = kc (h1, h2) [V].")
      .def_readonly("plant", &QTLin::plant, "the QuadrupleTank linearized")
      .def_property_readonly(
          "v0_V", [](const QTLin& L) { return to_numpy(L.v0_V); }, "operating voltages (2,) [V]")
      .def_property_readonly(
          "h0_cm", [](const QTLin& L) { return to_numpy(L.h0_cm); }, "equilibrium levels (4,) [cm]")
      .def_property_readonly(
          "T_s", [](const QTLin& L) { return to_numpy(L.T_s); },
          "time constants T_i = A_i/a_i sqrt(2 h0_i/g) (4,) [s]")
      .def_property_readonly(
          "A", [](const QTLin& L) { return to_numpy_matrix(L.A); }, "A (4, 4) [1/s]")
      .def_property_readonly(
          "B", [](const QTLin& L) { return to_numpy_matrix(L.B); }, "B (4, 2) [cm/(V s)]")
      .def_property_readonly(
          "C", [](const QTLin& L) { return to_numpy_matrix(L.C); }, "C (2, 4) [V/cm]")
      .def_property_readonly(
          "dc_gain", [](const QTLin& L) { return to_numpy_matrix(L.dc_gain()); },
          "steady-state gain G(0) = -C A^-1 B (2, 2) [V/V]")
      .def_property_readonly(
          "rga", [](const QTLin& L) { return to_numpy_matrix(L.rga()); },
          "relative gain array G0 .* (G0^-1)^T (2, 2)")
      .def_property_readonly("lambda_", &QTLin::lambda,
                             "lambda = RGA_11 = gamma1 gamma2 / (gamma1 + gamma2 - 1) (Johansson Sec. IV)")
      .def_property_readonly(
          "transmission_zeros", [](const QTLin& L) { return to_numpy_complex(L.transmission_zeros()); },
          "the two transmission zeros [rad/s] (complex, real-valued), sorted by real part")
      .def_property_readonly("minimum_phase", &QTLin::minimum_phase,
                             "every transmission zero in the open left half plane (gamma1 + gamma2 > 1)")
      .def(
          "transfer_matrix",
          [](const QTLin& L, py::handle s) -> py::object {
            const char* w = "QuadrupleTankLinearization.transfer_matrix()";
            const bool number = !py::isinstance<py::array>(s) && !py::isinstance<py::sequence>(s);
            const auto in = to_array<std::complex<double>>(s, w, "s");
            if (number) return to_numpy_matrix(L.transfer_matrix(in.data()[0]));
            std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
            shape.insert(shape.end(), {2, 2});
            py::array_t<std::complex<double>> out(shape);
            for (py::ssize_t k = 0; k < in.size(); ++k) {
              const auto G = L.transfer_matrix(in.data()[k]);
              for (int i = 0; i < 4; ++i) out.mutable_data()[k * 4 + i] = G(i / 2, i % 2);
            }
            return std::move(out);
          },
          py::arg("s"),
          "G(s) = C (sI - A)^-1 B [V/V] at complex frequency s (e.g. 1j * omega): (2, 2) complex; for an "
          "array of s,\n"
          "shape s.shape + (2, 2).")
      .def("__repr__", [](const QTLin& L) {
        const auto z = L.transmission_zeros();
        return "<nanfsmc.QuadrupleTankLinearization v0=(" + fmt_number(L.v0_V(0)) + ", " +
               fmt_number(L.v0_V(1)) + ") V, zeros " + fmt_number(z[0].real()) + ", " +
               fmt_number(z[1].real()) + " rad/s, lambda " + fmt_number(L.lambda()) +
               (L.minimum_phase() ? ", minimum phase>" : ", non-minimum phase>");
      });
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

  // ---- the QTS benchmark ----
  py::dict names;
  for (const auto& c : qts_controllers()) names[c.first] = to_string(c.second);
  m.attr("QTS_CONTROLLERS") = names;
  m.attr("QTS_SETTINGS") = py::make_tuple("P-", "P+");

  m.def(
      "qts_pairing",
      [](py::handle s, py::handle p) {
        const char* w = "qts_pairing()";
        const auto a = qts::pairing(to_setting(s, w), to_pairing(p, w));
        return py::make_tuple(a[0], a[1]);
      },
      py::arg("setting") = "P-", py::arg("pairing") = "rga",
      "The pump (0-based) each channel drives: (pump of y1, pump of y2). 'rga': diagonal in P-, swapped in "
      "P+.");
  m.def(
      "qts_benchmark",
      [](py::handle k) {
        const double ks = to_double(k, "qts_benchmark()", "time_scale");
        if (!(std::isfinite(ks) && ks > 0))
          value_error("qts_benchmark()", "time_scale", "must be finite and > 0, got " + fmt_number(ks));
        return qts::benchmark<double>(ks);
      },
      py::arg("time_scale") = 1.0,
      "The QTS benchmark (2 channels, levels in cm, from empty tanks): y_d1 10 -> 13 (400 s) -> 9 (1200 s),\n"
      "y_d2 11 -> 14 (800 s); at 1500 s water equal to 5 cm of level poured into upper tank 3; 1800 s.\n"
      "time_scale < 1 shortens every time (the levels stay).");
  m.def(
      "qts_rig",
      [](py::handle seed, py::handle delay, py::handle noise) {
        const char* w = "qts_rig()";
        const long long s = to_int(seed, w, "seed");
        if (s < 0) value_error(w, "seed", "must be >= 0, got " + std::to_string(s));
        auto r = qts::rig<double>(std::uint64_t(s), to_double(delay, w, "delay_s"),
                                  to_double(noise, w, "noise_std"));
        check(RigConfig<double>::validate(r), "qts_rig");
        return r;
      },
      py::arg("seed") = 1, py::arg("delay_s") = 1.0, py::arg("noise_std") = 0.1,
      "The QTS rig: Ts = 0.01 s, 1 RK4 step per sample, pumps [0, 10] V, measurement delay [s], sensor\n"
      "noise [cm], noise seed; every 10th sample traced (0.1 s).");

  m.def(
      "qts_run",
      [](py::handle setting, py::handle controller, py::handle seed, py::handle pairing,
         py::handle time_scale, py::handle rig) {
        const char* w = "qts_run()";
        const auto s = to_setting(setting, w);
        const auto c = to_qts_controller(controller, w);
        const auto p = to_pairing(pairing, w);
        const double ks = to_double(time_scale, w, "time_scale");
        if (!(std::isfinite(ks) && ks > 0))
          value_error(w, "time_scale", "must be finite and > 0, got " + fmt_number(ks));
        RigConfig<double> r = qts::rig<double>();
        if (!rig.is_none()) {
          if (!py::isinstance<RigConfig<double>>(rig)) type_error(w, "rig", "a Rig or None", rig);
          r = rig.cast<RigConfig<double>>();
        }
        if (!seed.is_none()) {
          const long long v = to_int(seed, w, "seed");
          if (v < 0) value_error(w, "seed", "must be >= 0, got " + std::to_string(v));
          r.seed = std::uint64_t(v);
        }
        const auto sc = qts::benchmark<double>(ks);
        return qts::with_preset<double>(s, c, p, [&](const QT& plant, auto& controller) {
          return run_simulate(plant, controller, sc, r, py::int_(kDefaultMaxTraceBytes), true);
        });
      },
      py::arg("setting") = "P-", py::arg("controller") = "nanfsmc", py::arg("seed") = py::none(),
      py::arg("pairing") = "rga", py::kw_only(), py::arg("time_scale") = 1.0, py::arg("rig") = py::none(),
      "One run of the QTS benchmark, wholly in C++ (qts::run): setting 'P-' or 'P+'; controller 'nanfsmc',\n"
      "'ansmc', 'pid' or 'nanfsmc_cross' (NANFSMC+x, the other channel's error as a third RBF input), each "
      "with\n"
      "its preset for the setting; pairing 'rga' (diagonal in P-, swapped in P+), 'diagonal' or 'swapped'.\n"
      "rig: None for qts_rig() (1 s delay, 0.1 cm noise); seed (default: 1, or rig.seed when a rig is "
      "given)\n"
      "replaces the rig's noise seed. time_scale < 1 shortens the benchmark (qts_benchmark(time_scale)).\n"
      "Returns a Trace with channels = inputs = 2, one row per 0.1 s: reference, output_true,\n"
      "output_measured, u_hat, u_sd, S, delta_bar of shape (N, 2) [channel c = output y_c]; command (N, 2)\n"
      "[column i = pump i, after the pairing]; w (N, 2, n_weights) (15 per channel, 45 for nanfsmc_cross, 0 "
      "for PID).");
}

}  // namespace nanfsmc::bindings
