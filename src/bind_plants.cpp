// nanfsmc._core: plants (CoupledTank, paper Eq. (1) and Table I).
#include <nanfsmc/plants/coupled_tank.hpp>
#include <nanfsmc/presets/paper.hpp>

#include "bindings.hpp"

namespace nanfsmc::bindings {

using Tank = CoupledTank<double>;
using TankParams = Tank::Params;

static const KeywordTable<TankParams>& tank_keywords() {
  static const KeywordTable<TankParams> t = [] {
    KeywordTable<TankParams> k("CoupledTank");
    k.real("A1_cm2", "cross-section A1 of tank 1 [cm^2] (Table I).", [](TankParams& p) -> double& { return p.A1_cm2; })
        .real("A2_cm2", "cross-section A2 of tank 2 [cm^2] (Table I).", [](TankParams& p) -> double& { return p.A2_cm2; })
        .real("b1_cm2", "outlet area b1 of tank 1 [cm^2] (Table I).", [](TankParams& p) -> double& { return p.b1_cm2; })
        .real("b2_cm2", "outlet area b2 of tank 2 [cm^2] (Table I).", [](TankParams& p) -> double& { return p.b2_cm2; })
        .real("C1", "discharge coefficient C1 of tank 1 [-] (not in the paper; fitted to Fig. 15).", [](TankParams& p) -> double& { return p.C1; })
        .real("C2", "discharge coefficient C2 of tank 2 [-] (not in the paper; fitted to Fig. 15).", [](TankParams& p) -> double& { return p.C2; })
        .real("g_cm_s2", "gravity g [cm/s^2] (Table I).", [](TankParams& p) -> double& { return p.g_cm_s2; })
        .real("Kp_cm3_s_V", "pump gain Kp [cm^3/(s V)] (Table I).", [](TankParams& p) -> double& { return p.Kp_cm3_s_V; })
        .real("height_cm", "tank height, overflow level [cm] (not in the paper: 30 cm).", [](TankParams& p) -> double& { return p.height_cm; });
    return k;
  }();
  return t;
}

using Vec2 = Eigen::Vector2d;

static Tank::State to_state(py::handle h, const char* where) {
  const auto v = to_vector(h, where, "x", 2);
  return Tank::State(v[0], v[1]);
}

void bind_plants(py::module_& m) {
  const auto& kw = tank_keywords();
  py::class_<TankParams> cls(m, "CoupledTank",
                             ("Coupled tank system of the paper, Eq. (1) and Table I; levels x1, x2 [cm], pump "
                              "voltage u [V], output y = x2 [cm].\n\nKeyword arguments (defaults: the paper preset):\n" +
                              kw.doc(paper::coupled_tank<double>()))
                                 .c_str());
  cls.def(py::init([](py::kwargs k) {
            const auto& t = tank_keywords();
            auto p = t.parse(paper::coupled_tank<double>(), k);
            t.check(Tank::validate(p));
            return p;
          }),
          "CoupledTank(**params): the paper's tank with the given parameters changed.");
  add_keyword_properties(cls, kw, [](const TankParams& p) { return Tank::validate(p); });
  cls.def_property_readonly_static("state_dim", [](py::object) { return Tank::state_dim; }, "number of states (2)");
  cls.def(
      "derivative",
      [](const TankParams& p, py::handle x, py::handle u) {
        const Tank tank(p);
        Tank::Input in;
        in(0) = to_double(u, "CoupledTank.derivative()", "u");
        const auto d = tank.derivative(to_state(x, "CoupledTank.derivative()"), in);
        return to_numpy(std::vector<double>{d(0), d(1)});
      },
      py::arg("x"), py::arg("u"), "dx/dt [cm/s] at levels x = (x1, x2) [cm] and pump voltage u [V], Eq. (1).");
  cls.def(
      "steady_voltage_V", [](const TankParams& p, double level2_cm) { return Tank(p).steady_voltage_V(level2_cm); },
      py::arg("level2_cm"), "Pump voltage [V] that holds tank 2 at level2_cm [cm].");
  cls.def(
      "equilibrium",
      [](const TankParams& p, double voltage_V) {
        const auto x = Tank(p).equilibrium(voltage_V);
        return to_numpy(std::vector<double>{x(0), x(1)});
      },
      py::arg("voltage_V"), "Equilibrium levels (x1, x2) [cm] for a constant pump voltage voltage_V [V].");
  cls.def(
      "volume_cm3", [](const TankParams& p, py::handle x) { return Tank(p).volume_cm3(to_state(x, "CoupledTank.volume_cm3()")); },
      py::arg("x"), "Stored water volume [cm^3] at levels x = (x1, x2) [cm].");
}

}  // namespace nanfsmc::bindings
