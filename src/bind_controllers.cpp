// nanfsmc._core: the controllers NANFSMC, ANSMC (one class AdaptiveNeuralSmc with two gain
// policies) and PID, each with every parameter as a keyword argument over the paper preset, and
// the per-step interface for users who drive their own loop.
#include <nanfsmc/core/adaptive_neural_smc.hpp>
#include <nanfsmc/core/pid.hpp>
#include <nanfsmc/presets/paper.hpp>

#include "bindings.hpp"

namespace nanfsmc::bindings {

using NanfsmcC = paper::NanfsmcController<double>;
using AnsmcC = paper::AnsmcController<double>;
using PidC = Pid<double>;

// ---- keyword tables ------------------------------------------------------------------------------

template <typename C>
void add_adaptive_keywords(KeywordTable<typename C::Params>& k) {
  using P = typename C::Params;
  k.real("k1", "slope k1 of the sliding surface S = e_bar_dot + k1 e_bar, Eq. (16) [1/s].",
         [](P& p) -> double& { return p.surface.k1; })
      .real("k_e2", "normalization gain of e2, e_bar = k_e2 e2 [1/cm].", [](P& p) -> double& { return p.surface.k_e2; })
      .real("k_e2dot", "normalization gain of e2_dot, e_bar_dot = k_e2dot e2_dot [s/cm].",
            [](P& p) -> double& { return p.surface.k_e2dot; })
      .flag("clip_normalized", "clip e_bar and e_bar_dot to [-1, 1] (not in the paper).",
            [](P& p) -> bool& { return p.surface.clip_normalized; })
      .matrix("centres", "RBF centres c_i, shape (2, 15): row 0 e_bar, row 1 e_bar_dot [normalized units] (Fig. 5).",
              [](P& p) -> auto& { return p.rbf.centres; })
      .vector("rho", "RBF widths rho_i, Eq. (8): a scalar or shape (15,) [normalized units]; rho^2 = 0.35 in the paper.",
              [](P& p) -> auto& { return p.rbf.rho; }, C::Neurons, true)
      .custom({"rho2", "squared RBF widths rho_i^2 (alternative to rho): a scalar or shape (15,).", {},
               [](const P& p) { return py::object(to_numpy(p.rbf.rho.cwiseProduct(p.rbf.rho).eval())); },
               [](P& p, py::handle h, const std::string& w) {
                 typename C::Rbf::Activations r2;
                 if (!py::isinstance<py::array>(h) && !py::isinstance<py::sequence>(h)) {
                   r2.setConstant(to_double(h, w, "rho2"));
                 } else {
                   const auto v = to_vector(h, w, "rho2", C::Neurons);
                   for (int i = 0; i < C::Neurons; ++i) r2(i) = v[std::size_t(i)];
                 }
                 for (int i = 0; i < C::Neurons; ++i) {
                   if (!(r2(i) > 0) || !std::isfinite(r2(i)))
                     value_error(w, "rho2", "must be finite and > 0, got " + fmt_number(r2(i)));
                   p.rbf.rho(i) = std::sqrt(r2(i));
                 }
               },
               "rho"})
      .real("derivative_tau_s", "time constant of the filtered derivative of e2 [s] (0: raw difference).",
            [](P& p) -> double& { return p.derivative.tau_s; })
      .real("Q_inv", "adaptation gain Q^-1 of Eq. (26) after the start-up.", [](P& p) -> double& { return p.law.Q_inv; })
      .template choice<AdaptationForm>(
          "adaptation", "discrete form of Eq. (26): 'per_sample' (w += Q^-1 h S) or 'continuous' (w += Q^-1 h S dt).",
          [](P& p) -> AdaptationForm& { return p.law.form; },
          {{"per_sample", AdaptationForm::per_sample}, {"continuous", AdaptationForm::continuous}})
      .real("w_max", "bound |w_i| <= w_max on the weights (inf: the paper's law).", [](P& p) -> double& { return p.law.w_max; })
      .real("gamma", "gamma of Eq. (28) (bound on |b_dot|) [-]; 0 in the paper preset.", [](P& p) -> double& { return p.smc.gamma; })
      .real("b_lower", "lower bound b of b(x) in Eq. (28) [-].", [](P& p) -> double& { return p.smc.b_lower; })
      .real("boundary_layer", "boundary layer phi of sat(S/phi) replacing sgn(S) (0: sgn, as in Eq. (28)).",
            [](P& p) -> double& { return p.smc.boundary_layer; })
      .real("startup_duration_s", "length of the start-up schedule [s] (0: none).",
            [](P& p) -> double& { return p.startup.duration_s; }, {"startup.duration_s"})
      .real("startup_Q_inv", "adaptation gain Q_0^-1 during the start-up.", [](P& p) -> double& { return p.startup.Q_inv; },
            {"startup.Q_inv"})
      .real("startup_delta_bar", "robustness gain delta_bar during the start-up [V].",
            [](P& p) -> double& { return p.startup.delta_bar; }, {"startup.delta_bar"})
      .real("u_min", "lower command limit [V].", [](P& p) -> double& { return p.u_min; })
      .real("u_max", "upper command limit [V].", [](P& p) -> double& { return p.u_max; })
      .template choice<UpdateOrder>(
          "update_order", "'update_then_output' (Fig. 6: update w, then u_hat) or 'output_then_update'.",
          [](P& p) -> UpdateOrder& { return p.order; },
          {{"update_then_output", UpdateOrder::update_then_output}, {"output_then_update", UpdateOrder::output_then_update}})
      .flag("freeze_adaptation_when_saturated",
            "skip the weight update while the command is clipped in the direction it would push (not in the paper).",
            [](P& p) -> bool& { return p.freeze_adaptation_when_saturated; });
}

static const KeywordTable<NanfsmcC::Params>& nanfsmc_keywords() {
  static const KeywordTable<NanfsmcC::Params> t = [] {
    using P = NanfsmcC::Params;
    KeywordTable<P> k("Nanfsmc");
    add_adaptive_keywords<NanfsmcC>(k);
    k.vector("e", "breakpoints e_0 = 0 < e_1 < ... < e_15 of the fuzzy gain table, shape (16,) [cm] (Sec. III.B).",
             [](P& p) -> auto& { return p.gain.e; }, paper::kBreakpoints, false)
        .vector("delta_bar", "singleton outputs delta_bar_0..delta_bar_15 of the fuzzy table, shape (16,) [V], Eq. (30).",
                [](P& p) -> auto& { return p.gain.delta_bar; }, paper::kBreakpoints, false);
    return k;
  }();
  return t;
}

static const KeywordTable<AnsmcC::Params>& ansmc_keywords() {
  static const KeywordTable<AnsmcC::Params> t = [] {
    using P = AnsmcC::Params;
    KeywordTable<P> k("Ansmc");
    add_adaptive_keywords<AnsmcC>(k);
    k.real("delta_bar", "fixed robustness gain delta_bar of Eq. (28) after the start-up [V].",
           [](P& p) -> double& { return p.gain.delta_bar; });
    return k;
  }();
  return t;
}

static const KeywordTable<PidC::Params>& pid_keywords() {
  static const KeywordTable<PidC::Params> t = [] {
    using P = PidC::Params;
    KeywordTable<P> k("Pid");
    k.real("kp", "proportional gain kp [V/cm], Eq. (31).", [](P& p) -> double& { return p.kp; })
        .real("ki", "integral gain ki [V/(cm s)], Eq. (31).", [](P& p) -> double& { return p.ki; })
        .real("kd", "derivative gain kd [V s/cm], Eq. (31).", [](P& p) -> double& { return p.kd; })
        .real("derivative_tau_s", "time constant of the filtered derivative [s] (0: raw difference).",
              [](P& p) -> double& { return p.derivative.tau_s; })
        .real("u_min", "lower command limit [V].", [](P& p) -> double& { return p.u_min; })
        .real("u_max", "upper command limit [V].", [](P& p) -> double& { return p.u_max; })
        .choice<AntiWindup>("anti_windup", "'none' (Eq. (31) as written), 'clamping' or 'back_calculation'.",
                            [](P& p) -> AntiWindup& { return p.anti_windup; },
                            {{"none", AntiWindup::none}, {"clamping", AntiWindup::clamping},
                             {"back_calculation", AntiWindup::back_calculation}})
        .real("kt", "back-calculation tracking gain [1/s].", [](P& p) -> double& { return p.kt; })
        .choice<DerivativeOn>("derivative_on", "'error' (Eq. (31)) or 'measurement'.",
                              [](P& p) -> DerivativeOn& { return p.derivative_on; },
                              {{"error", DerivativeOn::error}, {"measurement", DerivativeOn::measurement}});
    return k;
  }();
  return t;
}

// ---- shared per-step interface -------------------------------------------------------------------

template <typename C, typename Cls>
void add_step_interface(Cls& cls) {
  cls.def(
      "step",
      [](C& c, py::handle yd, py::handle y, py::handle dt) {
        const auto r = c.step(to_double(yd, "step()", "reference"), to_double(y, "step()", "measurement"),
                              to_double(dt, "step()", "dt_s"));
        return py::make_tuple(r.command, int(r.status));
      },
      py::arg("reference"), py::arg("measurement"), py::arg("dt_s"),
      "One control step: reference y_d [cm], measured level y [cm], time since the last step [s].\n"
      "Returns (command, status): the command [V] and the Status bits (nanfsmc.Status). A non-finite input or\n"
      "dt_s <= 0 leaves the state untouched and returns the last command with a fault bit set.");
  cls.def("reset", &C::reset, "Restart from the initial state (weights 0, filters and start-up clock restarted).");
  cls.def_property_readonly("diagnostics", [](const C& c) { return c.diagnostics(); },
                            "What the last step computed: Diagnostics (NANFSMC, ANSMC) or PidDiagnostics (PID).");
  cls.def_property_readonly("last_command", &C::last_command, "the last command [V]");
}

template <typename C, typename Cls>
void add_adaptive_interface(Cls& cls) {
  cls.def_property_readonly("weights", [](const C& c) { return to_numpy(c.weights()); },
                            "RBF output weights w, shape (15,) [V] (a copy).");
  cls.def_property_readonly("elapsed_s", &C::elapsed_s, "time since configuration or reset [s]");
  cls.def_property_readonly("in_startup", &C::in_startup, "True while the start-up schedule applies");
  cls.def(
      "activations",
      [](const C& c, double e_bar, double e_bar_dot) {
        typename C::Rbf::Input x(e_bar, e_bar_dot);
        return to_numpy(c.network().activations(x));
      },
      py::arg("e_bar"), py::arg("e_bar_dot"), "RBF activations h(x), Eq. (8), shape (15,), at normalized inputs.");
  cls.def("delta_bar_of", [](const C& c, py::handle e2) {
            return map_real(e2, "delta_bar_of()", "e2", [&c](double e) { return c.gain_policy().delta_bar(e); });
          },
          py::arg("e2"), "delta_bar [V] the gain policy gives for the tracking error e2 [cm] after the start-up.");
}

template <typename C>
void bind_adaptive(py::module_& m, const char* name, const KeywordTable<typename C::Params>& kw,
                   typename C::Params (*preset)(), const char* what) {
  using P = typename C::Params;
  const std::string doc = std::string(what) +
                          "\n\nEvery parameter is a keyword argument; defaults are the paper preset (Sec. IV).\n"
                          "Keyword arguments:\n" + kw.doc(preset());
  py::class_<C> cls(m, name, doc.c_str());
  cls.def(py::init([&kw, preset](py::kwargs k) {
    P p = kw.parse(preset(), k);
    kw.check(C::validate(p));
    return C(p);
  }));
  cls.def_property_readonly("params", [&kw](const C& c) { return kw.to_dict(c.params()); },
                            "Every keyword argument and its value (type(c)(**c.params) is an equal, fresh controller).");
  cls.def("__repr__", [name](const C&) { return std::string("<nanfsmc.") + name + ">"; });
  add_step_interface<C>(cls);
  add_adaptive_interface<C>(cls);
}

void bind_controllers(py::module_& m) {
  py::class_<ChannelDiagnostics<double>>(m, "Diagnostics", "What one step of NANFSMC / ANSMC computed.")
      .def_readonly("e2", &ChannelDiagnostics<double>::e2, "e2 = y_d - y, Eq. (17) [cm]")
      .def_readonly("e2_dot", &ChannelDiagnostics<double>::e2_dot, "filtered e2_dot [cm/s]")
      .def_readonly("S", &ChannelDiagnostics<double>::S, "sliding surface S, Eq. (16) [-]")
      .def_readonly("u_hat", &ChannelDiagnostics<double>::u_hat, "RBF output u_hat, Eq. (6) [V]")
      .def_readonly("u_sd", &ChannelDiagnostics<double>::u_sd, "SMC term u_sd, Eq. (28) [V]")
      .def_readonly("delta_bar", &ChannelDiagnostics<double>::delta_bar, "robustness gain in use [V]")
      .def_readonly("Q_inv", &ChannelDiagnostics<double>::Q_inv, "adaptation gain in use")
      .def_readonly("command", &ChannelDiagnostics<double>::command, "u = u_hat + u_sd after limits, Eq. (13) [V]")
      .def_property_readonly("status", [](const ChannelDiagnostics<double>& d) { return int(d.status); }, "Status bits")
      .def("__repr__", [](const ChannelDiagnostics<double>& d) {
        return "Diagnostics(e2=" + fmt_number(d.e2) + ", e2_dot=" + fmt_number(d.e2_dot) +
               ", S=" + fmt_number(d.S) + ", u_hat=" + fmt_number(d.u_hat) + ", u_sd=" + fmt_number(d.u_sd) +
               ", delta_bar=" + fmt_number(d.delta_bar) + ", Q_inv=" + fmt_number(d.Q_inv) + ", command=" + fmt_number(d.command) +
               ", status=" + std::to_string(int(d.status)) + ")";
      });
  py::class_<PidDiagnostics<double>>(m, "PidDiagnostics", "What one step of the PID of Eq. (31) computed.")
      .def_readonly("e2", &PidDiagnostics<double>::e2, "e2 = y_d - y, Eq. (17) [cm]")
      .def_readonly("e2_dot", &PidDiagnostics<double>::e2_dot, "filtered e2_dot [cm/s]")
      .def_readonly("p", &PidDiagnostics<double>::p, "proportional term kp e2 [V]")
      .def_readonly("i", &PidDiagnostics<double>::i, "integral term ki int e2 dt [V]")
      .def_readonly("d", &PidDiagnostics<double>::d, "derivative term kd e2_dot [V] (derivative_on='measurement': kd d(-y)/dt)")
      .def_readonly("raw_command", &PidDiagnostics<double>::raw_command, "p + i + d before the limits [V]")
      .def_readonly("command", &PidDiagnostics<double>::command, "command after limits [V]")
      .def_property_readonly("status", [](const PidDiagnostics<double>& d) { return int(d.status); }, "Status bits")
      .def("__repr__", [](const PidDiagnostics<double>& d) {
        return "PidDiagnostics(e2=" + fmt_number(d.e2) + ", e2_dot=" + fmt_number(d.e2_dot) + ", p=" + fmt_number(d.p) +
               ", i=" + fmt_number(d.i) + ", d=" + fmt_number(d.d) + ", raw_command=" + fmt_number(d.raw_command) +
               ", command=" + fmt_number(d.command) + ", status=" + std::to_string(int(d.status)) + ")";
      });

  bind_adaptive<NanfsmcC>(m, "Nanfsmc", nanfsmc_keywords(), &paper::nanfsmc<double>,
                          "NANFSMC: adaptive neural sliding-mode control with the fuzzy-tuned robustness gain "
                          "delta_bar(e2) of Eq. (30) (15 RBF neurons, 16-breakpoint TS table).");
  bind_adaptive<AnsmcC>(m, "Ansmc", ansmc_keywords(), &paper::ansmc<double>,
                        "ANSMC: adaptive neural sliding-mode control with a fixed robustness gain delta_bar.");

  const auto& kw = pid_keywords();
  const std::string doc = "PID of Eq. (31) with a filtered derivative.\n\n"
                          "case: Table II case 1..7 whose kp, ki, kd are the defaults (1, the paper's choice).\n"
                          "Every other parameter is a keyword argument (defaults: the paper preset):\n" +
                          kw.doc(paper::pid<double>(1));
  py::class_<PidC> pid(m, "Pid", doc.c_str());
  pid.def(py::init([](py::kwargs k) {
    const auto& t = pid_keywords();
    int case_no = 1;
    py::dict rest;
    for (const auto& item : k) {
      if (py::str(item.first).cast<std::string>() == "case") {
        const long long c = to_int(item.second, "Pid()", "case");
        if (c < 1 || c > 7) value_error("Pid()", "case", "must be a Table II case 1..7, got " + std::to_string(c));
        case_no = int(c);
      } else {
        rest[item.first] = item.second;
      }
    }
    auto p = t.parse(paper::pid<double>(case_no), rest);
    t.check(PidC::validate(p));
    return PidC(p);
  }));
  pid.def_property_readonly("params", [](const PidC& c) { return pid_keywords().to_dict(c.params()); },
                            "Every keyword argument and its value (Pid(**c.params) is an equal, fresh controller).");
  pid.def_property_readonly("integral", &PidC::integral, "integral of e2 [cm s]");
  pid.def("__repr__", [](const PidC& c) {
    return "<nanfsmc.Pid kp=" + fmt_number(c.params().kp) + " ki=" + fmt_number(c.params().ki) +
           " kd=" + fmt_number(c.params().kd) + ">";
  });
  add_step_interface<PidC>(pid);
}

}  // namespace nanfsmc::bindings
