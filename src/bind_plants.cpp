// SPDX-License-Identifier: BSD-3-Clause
// nanfsmc._core: the plants, each bound as its Params over bind_plant: the coupled tank of the
// paper (Eq. (1), Table I), the DC-motor arm and Johansson's quadruple tank (its settings and
// linearization are in bind_mimo.cpp); and the presets of the paper and of the arm.
#include <nanfsmc/plants/dc_motor_arm.hpp>
#include <nanfsmc/presets/dc_motor_arm.hpp>
#include <nanfsmc/presets/quadruple_tank.hpp>

#include <cmath>

#include "bind_concepts.hpp"

namespace nanfsmc::bindings {

using Rig = RigConfig<double>;

void bind_plants(py::module_& m) {
  using Tank = CoupledTank<double>;
  using TP = Tank::Params;
  auto tank = bind_plant<Tank>(
      m, "CoupledTank",
      "Coupled tank system of the paper, Eq. (1) and Table I; levels x1, x2 [cm], pump voltage u [V],\n"
      "output y = x2 [cm].",
      st::coupled_tank_fields(), &paper::coupled_tank<double>);
  tank.def(
      "steady_voltage_V", [](const TP& p, double level2_cm) { return Tank(p).steady_voltage_V(level2_cm); },
      py::arg("level2_cm"), "Pump voltage [V] that holds tank 2 at level2_cm [cm].");
  tank.def(
      "equilibrium", [](const TP& p, double voltage_V) { return Tank(p).equilibrium(voltage_V); },
      py::arg("voltage_V"), "Equilibrium levels (x1, x2) [cm] for a constant pump voltage voltage_V [V].");
  tank.def(
      "volume_cm3",
      [](const TP& p, py::handle x) {
        return Tank(p).volume_cm3(to_fixed_vec<2>(x, "CoupledTank.volume_cm3()", "x"));
      },
      py::arg("x"), "Stored water volume [cm^3] at levels x = (x1, x2) [cm].");

  bind_plant<DcMotorArm<double>>(
      m, "DcMotorArm",
      "DC motor driving a pendulum arm against gravity and friction: state (theta [deg], omega "
      "[deg/s], ...),\n"
      "armature voltage u [V], output y = theta [deg].",
      st::dc_motor_arm_fields(), &dc_motor_arm::plant<double>);
  using QT = QuadrupleTank<double>;
  bind_plant<QT>(
      m, "QuadrupleTank",
      "Johansson's quadruple-tank process (IEEE TCST 2000, Eq. (1)): levels x = (h1, h2, h3, h4) [cm]\n"
      "(1, 2 lower, 3, 4 upper), pump voltages u = (v1, v2) [V], output y = (h1, h2) [cm]. Pump 1 feeds\n"
      "tank 1 (gamma1) and tank 4; pump 2 feeds tank 2 (gamma2) and tank 3; tank 3 drains into 1, 4 into 2.\n"
      "Defaults: Johansson's geometry with the minimum-phase setting P-.",
      st::quadruple_tank_fields(), [] { return QT::Params{}; })
      .def(
          "volume_cm3",
          [](const QT::Params& p, py::handle x) {
            return QT(p).volume_cm3(to_fixed_vec<4>(x, "QuadrupleTank.volume_cm3()", "x"));
          },
          py::arg("x"), "Stored water volume [cm^3] at levels x (4,) [cm].");
}

/// The presets of the paper and of the arm (after the rig, the scenario and the controllers are bound).
void bind_plant_presets(py::module_& m) {
  m.def(
      "benchmark",
      [](py::handle which) {
        const long long b = to_int(which, "benchmark()", "which");
        if (b != 1 && b != 2)
          value_error("benchmark()", "which",
                      "must be 1 or 2 (the paper's benchmarks), got " + std::to_string(b));
        return paper::benchmark<double>(int(b));
      },
      py::arg("which"),
      "The paper's benchmark 1 (reference 10 -> 17 -> 22 -> 13 cm at 0/200/400/600 s, 800 s) or 2\n"
      "(10 -> 17 -> 20 -> 13 cm, +7 cm of water into tank 2 at 300 s and 500 s).");
  m.def(
      "paper_rig",
      [](py::handle delay_s, py::handle noise_std, py::handle seed) {
        const char* w = "paper_rig()";
        const auto r = paper::rig<double>(to_double(delay_s, w, "delay_s"), to_double(noise_std, w, "noise_std"),
                                          to_uint64(seed, w, "seed"));
        check(Rig::validate(r), "paper_rig");
        return r;
      },
      py::arg("delay_s") = 0.0, py::arg("noise_std") = 0.0, py::arg("seed") = 1,
      "The paper rig (Ts = 0.01 s, 1 RK4 step per sample, pump 0..12 V) with the given delay [s], noise\n"
      "[cm] and seed.");
  m.def(
      "dc_motor_arm_benchmark",
      [](py::handle k) {
        const double ks = to_positive_double(k, "dc_motor_arm_benchmark()", "time_scale");
        return dc_motor_arm::benchmark<double>(ks);
      },
      py::arg("time_scale") = 1.0,
      "theta_d 30 -> 90 (5 s) -> 60 (10 s) -> -45 deg (15 s), 20 s, a knock at 17.5 s (omega += 200 deg/s).");
  m.def(
      "dc_motor_arm_rig",
      [](py::handle seed, py::handle delay_s, py::handle noise_std) {
        const char* w = "dc_motor_arm_rig()";
        const auto r = dc_motor_arm::rig<double>(to_uint64(seed, w, "seed"), to_double(delay_s, w, "delay_s"),
                                                 to_double(noise_std, w, "noise_std"));
        check(Rig::validate(r), "dc_motor_arm_rig");
        return r;
      },
      py::arg("seed") = 1, py::arg("delay_s") = 0.002, py::arg("noise_std") = 0.05,
      "The arm's rig: Ts = 1 ms, 2 RK4 sub-steps, voltage [-12, 12] V, delay [s], encoder-like noise [deg].");
  m.def(
      "dc_motor_arm_nanfsmc",
      [] { return dc_motor_arm::NanfsmcController<double>(dc_motor_arm::nanfsmc<double>()); },
      "NANFSMC with the arm's preset (a Nanfsmc; its params are the preset's keywords).");
  m.def(
      "dc_motor_arm_ansmc",
      [] { return dc_motor_arm::AnsmcController<double>(dc_motor_arm::ansmc<double>()); },
      "ANSMC with the arm's preset.");
  m.def(
      "dc_motor_arm_pid", [] { return Pid<double>(dc_motor_arm::pid<double>()); },
      "PID with the arm's preset.");
}

}  // namespace nanfsmc::bindings
