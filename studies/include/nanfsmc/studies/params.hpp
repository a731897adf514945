// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The field tables of every parameter struct a spec can change (see fields.hpp). A field's name
// is its C++ member's; nested members are flattened (derivative.tau_s -> derivative_tau_s,
// startup.Q_inv -> startup_Q_inv, law.Q_inv -> Q_inv, surface.k1 -> k1). A controller's State has a
// table too (state_fields): its keys in a front-end's state().
#include <cmath>
#include <string>
#include <type_traits>

#include "nanfsmc/core/adaptive_neural_smc.hpp"
#include "nanfsmc/core/pid.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"
#include "nanfsmc/plants/dc_motor_arm.hpp"
#include "nanfsmc/plants/quadruple_tank.hpp"
#include "nanfsmc/sim/rig.hpp"
#include "nanfsmc/studies/fields.hpp"

namespace nanfsmc::studies {

const FieldTable<CoupledTank<double>::Params>& coupled_tank_fields();
const FieldTable<QuadrupleTank<double>::Params>& quadruple_tank_fields();
const FieldTable<DcMotorArm<double>::Params>& dc_motor_arm_fields();
const FieldTable<RigConfig<double>>& rig_fields();
const FieldTable<Pid<double>::Params>& pid_fields();

/// True when the configuration error e names the field `field` of a table: its parameter with '.'
/// read as '_' ("startup.Q_inv" -> startup_Q_inv) or a nested struct's member under its prefix
/// ("measurement_min" of the guard -> guard_measurement_min).
inline bool names_field(const ConfigError& e, const std::string& field) {
  if (e.ok()) return false;
  std::string p = e.parameter;
  for (auto& c : p)
    if (c == '.') c = '_';
  return field == p || (field.size() > p.size() && field.compare(field.size() - p.size() - 1, std::string::npos, "_" + p) == 0);
}

namespace detail {
/// The plausibility guards of a controller (Params::guard, StepGuard), flattened as guard_*.
template <typename P>
void add_guard_fields(FieldTable<P>& t) {
  t.real("guard_measurement_min", "lowest plausible measurement [output unit] (-inf: no guard)",
         [](P& p) -> auto& { return p.guard.measurement_min; }, Bounds::of(-Bounds::inf, false, Bounds::inf, true))
      .real("guard_measurement_max", "highest plausible measurement [output unit] (inf: no guard)",
            [](P& p) -> auto& { return p.guard.measurement_max; }, Bounds::of(-Bounds::inf, true, Bounds::inf, false))
      .real("guard_measurement_rate_max", "highest plausible |dy/dt| [output unit/s] (inf: no guard)",
            [](P& p) -> auto& { return p.guard.measurement_rate_max; }, Bounds::of(0, true, Bounds::inf, false))
      .real("guard_reference_min", "lowest allowed reference [output unit] (clamped)", [](P& p) -> auto& { return p.guard.reference_min; },
            Bounds::not_nan())
      .real("guard_reference_max", "highest allowed reference [output unit] (clamped)", [](P& p) -> auto& { return p.guard.reference_max; },
            Bounds::not_nan())
      .real("guard_hold_timeout_s", "longest hold of the last command [s] before the safe command (inf: forever)",
            [](P& p) -> auto& { return p.guard.hold_timeout_s; }, Bounds::of(0, true, Bounds::inf, false))
      .real("guard_safe_command", "command after a hold time-out or before configuration [command unit]",
            [](P& p) -> auto& { return p.guard.safe_command; }, Bounds::finite())
      .real("guard_dt_max_s", "longest plausible dt_s [s]; a longer one is rejected as dt_invalid (inf: no bound)",
            [](P& p) -> auto& { return p.guard.dt_max_s; }, Bounds::of(0, true, Bounds::inf, false));
}
template <typename P>
void add_gain_fields(FieldTable<P>& t, const FixedGain<double>*) {
  t.real("delta_bar", "fixed robustness gain delta_bar of Eq. (28) after the start-up [command unit]",
         [](P& p) -> double& { return p.gain.delta_bar; }, Bounds::non_negative());
}
template <typename P, int B>
void add_gain_fields(FieldTable<P>& t, const FuzzyGain<double, B>*) {
  t.array("e", "breakpoints e_0 = 0 < e_1 < ... of the fuzzy gain table on |e2| [output unit], Sec. III.B", B,
          [](P& p) -> auto& { return p.gain.e; }, Bounds::non_negative().strictly_increasing())
      .array("delta_bar", "singleton outputs delta_bar_i of the fuzzy table [command unit], Eq. (30)", B,
             [](P& p) -> auto& { return p.gain.delta_bar; }, Bounds::non_negative())
      .custom({"delta_bar_scale", "multiplies every delta_bar_i of the fuzzy table (a scale of the table)", 1,
               [](P& p, int, const Value& v) -> std::string {
                 if (v.is_word || !std::isfinite(v.number) || v.number < 0) return "must be a finite number >= 0";
                 for (auto& d : p.gain.delta_bar) d *= v.number;
                 return {};
               },
               [](const P&, int) { return Value(1.0); }, FieldKind::derived, 1, {}, "delta_bar"});
}
}  // namespace detail

/// The fields of an adaptive controller's Params (NANFSMC, ANSMC, any network size).
template <typename Controller>
const FieldTable<typename Controller::Params>& adaptive_fields() {
  using P = typename Controller::Params;
  static const FieldTable<P> table = [] {
    FieldTable<P> t("adaptive controller");
    t.real("k1", "slope k1 of S = e_bar_dot + k1 e_bar, Eq. (16) [1/s]", [](P& p) -> double& { return p.surface.k1; }, Bounds::positive())
        .real("k_e2", "normalization gain of e2 [1/output unit]", [](P& p) -> double& { return p.surface.k_e2; }, Bounds::positive())
        .real("k_e2dot", "normalization gain of e2_dot [s/output unit]", [](P& p) -> double& { return p.surface.k_e2dot; },
              Bounds::positive())
        .flag("clip_normalized", "clip e_bar, e_bar_dot to [-1, 1]", [](P& p) -> bool& { return p.surface.clip_normalized; })
        .matrix("centres", "RBF centres c_i, one column per neuron: row 0 e_bar, row 1 e_bar_dot [normalized units], Fig. 5",
                Controller::Inputs, Controller::Neurons, [](P& p) -> auto& { return p.rbf.centres; }, Bounds::finite())
        .array("rho", "RBF widths rho_i, Eq. (8) [normalized units]", Controller::Neurons, [](P& p) -> auto& { return p.rbf.rho; },
              Bounds::positive())
        .custom({"rho2", "squared RBF widths rho_i^2 (every neuron)", 1,
                 [](P& p, int, const Value& v) -> std::string {
                   if (v.is_word || !(v.number > 0) || !std::isfinite(v.number)) return "must be finite and > 0";
                   p.rbf.rho.setConstant(std::sqrt(v.number));
                   return {};
                 },
                 [](const P& p, int) { return Value(double(p.rbf.rho(0) * p.rbf.rho(0))); }, FieldKind::derived, 1, {}, "rho"})
        .real("derivative_tau_s", "time constant of the filtered derivative of e2 [s] (0: raw difference)",
              [](P& p) -> double& { return p.derivative.tau_s; }, Bounds::non_negative())
        .real("Q_inv", "adaptation gain Q^-1 of Eq. (26) after the start-up", [](P& p) -> double& { return p.law.Q_inv; },
              Bounds::positive())
        .template choice<AdaptationForm>("form", "discrete form of Eq. (26)", [](P& p) -> AdaptationForm& { return p.law.form; },
                                         {{"per_sample", AdaptationForm::per_sample}, {"continuous", AdaptationForm::continuous}})
        .real("w_max", "bound |w_i| <= w_max (inf: the paper's law)", [](P& p) -> double& { return p.law.w_max; },
              Bounds::of(0, true, Bounds::inf, false))
        .real("sigma", "sigma-modification leakage of the adaptive law (0: the paper's law)", [](P& p) -> double& { return p.law.sigma; },
              Bounds::non_negative())
        .real("nu", "e-modification leakage of the adaptive law (0: the paper's law)", [](P& p) -> double& { return p.law.nu; },
              Bounds::non_negative())
        .real("dead_zone", "no adaptation while |S| <= dead_zone (0: the paper's law)", [](P& p) -> double& { return p.law.dead_zone; },
              Bounds::non_negative())
        .real("gamma", "gamma of Eq. (28)", [](P& p) -> double& { return p.smc.gamma; }, Bounds::non_negative())
        .real("b_lower", "lower bound of b(x) in Eq. (28)", [](P& p) -> double& { return p.smc.b_lower; }, Bounds::positive())
        .real("boundary_layer", "boundary layer phi of sat(S/phi) (0: sgn S, Eq. (28))",
              [](P& p) -> double& { return p.smc.boundary_layer; }, Bounds::non_negative())
        .real("startup_duration_s", "length of the start-up schedule [s]", [](P& p) -> double& { return p.startup.duration_s; },
              Bounds::non_negative())
        .real("startup_Q_inv", "Q^-1 during the start-up", [](P& p) -> double& { return p.startup.Q_inv; }, Bounds::positive())
        .real("startup_delta_bar", "delta_bar during the start-up", [](P& p) -> double& { return p.startup.delta_bar; },
              Bounds::non_negative())
        .real("u_min", "lower command limit [command unit]", [](P& p) -> double& { return p.u_min; },
              Bounds::of(-Bounds::inf, false, Bounds::inf, true))
        .real("u_max", "upper command limit [command unit]", [](P& p) -> double& { return p.u_max; },
              Bounds::of(-Bounds::inf, true, Bounds::inf, false))
        .template choice<UpdateOrder>("order", "order of the weight update and the output in a step",
                                      [](P& p) -> UpdateOrder& { return p.order; },
                                      {{"update_then_output", UpdateOrder::update_then_output},
                                       {"output_then_update", UpdateOrder::output_then_update}})
        .flag("freeze_adaptation_when_saturated", "skip the weight update while clipped in its direction",
              [](P& p) -> bool& { return p.freeze_adaptation_when_saturated; });
    detail::add_gain_fields(t, static_cast<const typename Controller::GainPolicy*>(nullptr));
    detail::add_guard_fields(t);
    return t;
  }();
  return table;
}

/// The fields of a SISO controller's State (the keys of its state() in front-ends): the RBF weights
/// w and the start-up clock (adaptive) or the integral (PID), and what every one has: the
/// derivative filter's memory, the last command and the plausibility guard's memory.
template <typename Controller>
const FieldTable<typename Controller::State>& state_fields() {
  using S = typename Controller::State;
  constexpr bool adaptive = !std::is_same_v<Controller, Pid<typename Controller::Scalar>>;
  static const FieldTable<S> table = [] {
    FieldTable<S> t("state");
    if constexpr (adaptive)
      t.array("w", "RBF weights", Controller::Neurons, [](S& s) -> auto& { return s.w; });
    else
      t.real("integral", "int e2 dt", [](S& s) -> auto& { return s.integral; });
    t.real("derivative_x_prev", "filter input", [](S& s) -> auto& { return s.derivative.x_prev; })
        .real("derivative_d", "filtered derivative", [](S& s) -> auto& { return s.derivative.d; })
        .flag("derivative_primed", "filter started", [](S& s) -> auto& { return s.derivative.primed; });
    if constexpr (adaptive)
      t.real("elapsed_s", "start-up clock", [](S& s) -> auto& { return s.elapsed_s; })
          .real("elapsed_carry", "its rounding carry", [](S& s) -> auto& { return s.elapsed_carry; });
    t.real("u_last", "last command", [](S& s) -> auto& { return s.u_last; })
        .real("guard_y_accepted", "last accepted y", [](S& s) -> auto& { return s.guard.y_accepted; })
        .real("guard_since_accepted_s", "time since", [](S& s) -> auto& { return s.guard.since_accepted_s; })
        .real("guard_held_s", "hold length", [](S& s) -> auto& { return s.guard.held_s; })
        .real("guard_last_dt_s", "last dt", [](S& s) -> auto& { return s.guard.last_dt_s; })
        .flag("guard_primed", "y accepted once", [](S& s) -> auto& { return s.guard.primed; });
    return t;
  }();
  return table;
}

}  // namespace nanfsmc::studies
