// nanfsmc._core: the SISO plants, the coupled tank of the paper (Eq. (1), Table I) and the DC-motor
// arm; the quadruple tank is in bind_mimo.cpp. Each is bound as its Params over bind_plant.
#include <nanfsmc/plants/coupled_tank.hpp>
#include <nanfsmc/plants/dc_motor_arm.hpp>
#include <nanfsmc/plants/quadruple_tank.hpp>
#include <nanfsmc/presets/dc_motor_arm.hpp>
#include <nanfsmc/presets/paper.hpp>

#include "bind_concepts.hpp"

namespace nanfsmc::bindings {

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
      "equilibrium", [](const TP& p, double voltage_V) { return to_numpy(Tank(p).equilibrium(voltage_V)); },
      py::arg("voltage_V"), "Equilibrium levels (x1, x2) [cm] for a constant pump voltage voltage_V [V].");
  tank.def(
      "volume_cm3",
      [](const TP& p, py::handle x) {
        return Tank(p).volume_cm3(to_fixed_vec<2>(x, "CoupledTank.volume_cm3()", "x"));
      },
      py::arg("x"), "Stored water volume [cm^3] at levels x = (x1, x2) [cm].");

  using Arm = DcMotorArm<double>;
  bind_plant<Arm>(m, "DcMotorArm",
                  "DC motor driving a pendulum arm against gravity and friction: state (theta [deg], omega "
                  "[deg/s], ...),\n"
                  "armature voltage u [V], output y = theta [deg].",
                  st::dc_motor_arm_fields(), &dc_motor_arm::plant<double>);
  using QT = QuadrupleTank<double>;
  auto qt = bind_plant<QT>(
      m, "QuadrupleTank",
      "Johansson's quadruple-tank process (IEEE TCST 2000, Eq. (1)): levels x = (h1, h2, h3, h4) [cm]\n"
      "(1, 2 lower, 3, 4 upper), pump voltages u = (v1, v2) [V], output y = (h1, h2) [cm]. Pump 1 feeds\n"
      "tank 1 (gamma1) and tank 4; pump 2 feeds tank 2 (gamma2) and tank 3; tank 3 drains into 1, 4 into 2.\n"
      "Defaults: Johansson's geometry with the minimum-phase setting P-.",
      st::quadruple_tank_fields(), [] { return QT::Params{}; });
  qt.def(
      "volume_cm3",
      [](const QT::Params& p, py::handle x) {
        return QT(p).volume_cm3(to_fixed_vec<4>(x, "QuadrupleTank.volume_cm3()", "x"));
      },
      py::arg("x"), "Stored water volume [cm^3] at levels x (4,) [cm].");
}

/// The arm's presets (after the rig, the scenario and the controllers are bound).
void bind_plant_presets(py::module_& m) {
  m.def(
      "dc_motor_arm_benchmark", [](double k) { return dc_motor_arm::benchmark<double>(k); },
      py::arg("time_scale") = 1.0,
      "theta_d 30 -> 90 (5 s) -> 60 (10 s) -> -45 deg (15 s), 20 s, a knock at 17.5 s (omega += 200 deg/s).");
  m.def(
      "dc_motor_arm_rig",
      [](std::uint64_t seed, double delay_s, double noise_std) {
        auto r = dc_motor_arm::rig<double>(seed, delay_s, noise_std);
        check(RigConfig<double>::validate(r), "dc_motor_arm_rig");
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
