// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The variables of a plant FMU (plant_fmu.cpp): inputs u (the plant's inputs) and disturbance
// (instantaneous changes of the state, as a scenario's disturbance events), outputs y and the
// state x, then the plant's parameters from its field table (studies/params.hpp), the initial
// state x0 and the RK4 sub-steps per communication step. Same Variable list as model.hpp: the
// value reference is the index.
#include <string>
#include <vector>

#include "model.hpp"
#include "nanfsmc/plants/coupled_tank.hpp"
#include "nanfsmc/plants/dc_motor_arm.hpp"
#include "nanfsmc/plants/quadruple_tank.hpp"
#include "nanfsmc/studies/params.hpp"

namespace nanfsmc::fmu {

/// The field table of a plant type.
inline const auto& plant_table(const CoupledTank<double>*) { return studies::coupled_tank_fields(); }
inline const auto& plant_table(const QuadrupleTank<double>*) { return studies::quadruple_tank_fields(); }
inline const auto& plant_table(const DcMotorArm<double>*) { return studies::dc_motor_arm_fields(); }
template <typename P>
const auto& plant_table() {
  return plant_table(static_cast<const P*>(nullptr));
}

/// Signals of a plant FMU (Variable::signal holds them cast to Signal; Variable::index the element).
enum class PlantSignal { u = 100, y, x, x0, substeps, disturbance };

template <typename P>
std::vector<Variable> plant_variables(const typename P::Params& preset) {
  std::vector<Variable> v;
  const std::string yu = P::output_unit, uu = P::input_unit;
  auto at = [](const char* name, int i, int n) { return n > 1 ? std::string(name) + "[" + std::to_string(i) + "]" : std::string(name); };
  auto sig = [](PlantSignal s) { return Signal(int(s)); };
  for (int i = 0; i < P::input_dim; ++i)
    v.push_back({at("u", i, P::input_dim), "plant input u (held over the communication step) [" + uu + "]", uu, Type::real,
                 Causality::input, 0, -1, i, sig(PlantSignal::u), 0});
  for (int k = 0; k < P::state_dim; ++k)
    v.push_back({"disturbance[" + std::to_string(k) + "]",
                 "total instantaneous change of the state x[" + std::to_string(k) +
                     "] since the start (a tank: the level poured in): its change since the previous step is added to x[" +
                     std::to_string(k) + "] at the end of the next step, then x is projected to the physical range (the disturbance "
                     "events of a scenario, e.g. benchmark 2's water poured into the tank)",
                 "", Type::real, Causality::input, 0, -1, k, sig(PlantSignal::disturbance), 0});
  for (int j = 0; j < P::output_dim; ++j)
    v.push_back({at("y", j, P::output_dim), "plant output y = h(x) [" + yu + "]", yu, Type::real, Causality::output, 0, -1, j,
                 sig(PlantSignal::y), 0});
  for (int k = 0; k < P::state_dim; ++k)
    v.push_back({"x[" + std::to_string(k) + "]", "state x", "", Type::real, Causality::output, 0, -1, k, sig(PlantSignal::x), 0});
  const auto& fields = plant_table<P>().fields();
  for (int f = 0; f < int(fields.size()); ++f) {
    const auto& fd = fields[std::size_t(f)];
    v.push_back({fd.name, detail::described(fd.doc, fd.bounds), detail::unit_of(fd.doc, yu, uu), Type::real, Causality::parameter,
                 fd.get(preset, 0).number, f, -1, Signal::none, 0});
    detail::set_range(v.back(), fd.bounds);
  }
  for (int k = 0; k < P::state_dim; ++k)
    v.push_back({"x0[" + std::to_string(k) + "]", "initial state x(0) (projected to the physical range)", "", Type::real,
                 Causality::parameter, 0, -1, k, sig(PlantSignal::x0), 0});
  v.push_back({"substeps", "RK4 steps per communication step (>= 1), the rig's integrator", "", Type::integer, Causality::parameter, 1,
               -1, -1, sig(PlantSignal::substeps), 0, 1, 1e6});
  return v;
}

}  // namespace nanfsmc::fmu
