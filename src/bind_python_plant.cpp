// SPDX-License-Identifier: BSD-3-Clause
// nanfsmc._core: a plant written in Python (two callables), integrated by the same rig as the C++
// plants (RK4 in C++, calling back into Python for every derivative), for prototyping. Its state
// lives in a fixed vector of kMaxStates entries; only the first state_dim are the plant's, the
// others stay 0 (their derivative is 0), so one C++ instantiation serves every size: an initial
// state of state_dim entries is padded with those zeros. A non-finite state, dx/dt or output stops
// the run with a ValueError naming the sample time, the state and the callable (a plant that
// diverges would otherwise hand the controller NaN measurements for the rest of the run).
#include <nanfsmc/presets/quadruple_tank.hpp>

#include "bind_concepts.hpp"
#include "bind_records.hpp"

namespace nanfsmc::bindings {

constexpr int kMaxStates = 8;

struct PythonPlantSpec {
  py::object rhs, output;
  int state_dim = 1, input_dim = 1, output_dim = 1;
  std::string output_unit, input_unit;
};

/// The plant interface (plants/plant.hpp) over Python callables; the GIL must be held.
template <int NU, int NY>
class PythonPlant : public PlantTypes<double, kMaxStates, NU, NY> {
 public:
  using Base = PlantTypes<double, kMaxStates, NU, NY>;
  using State = typename Base::State;
  using Input = typename Base::Input;
  using Output = typename Base::Output;
  using Params = PythonPlantSpec;
  static constexpr const char* output_unit = "";  // the spec's units are set on the trace
  static constexpr const char* input_unit = "";
  explicit PythonPlant(const Params& p) : p_(p) {}
  static ConfigError validate(const Params&) { return {}; }

  State derivative(const State& x, const Input& u) const {
    if (!head(x).allFinite()) throw PlantFault("the PythonPlant's state is not finite", "x = " + list(head(x)));
    const auto d = to_vector(p_.rhs(head(x), u), "PythonPlant.rhs", "return value", p_.state_dim);
    State out = State::Zero();
    for (int i = 0; i < p_.state_dim; ++i) out(i) = d[std::size_t(i)];
    if (!out.allFinite())
      throw PlantFault("PythonPlant.rhs returned a non-finite dx/dt = " + list(out.head(p_.state_dim)),
                       "x = " + list(head(x)) + ", u = " + list(u));
    return out;
  }
  Output output(const State& x) const {
    if (!head(x).allFinite()) throw PlantFault("the PythonPlant's state is not finite", "x = " + list(head(x)));
    const py::object y = p_.output(head(x));
    Output out;
    if (NY == 1 && !py::isinstance<py::sequence>(y) && !py::isinstance<py::array>(y))
      out = Output::Constant(to_double(y, "PythonPlant.output", "return value"));
    else
      out = to_fixed_vec<NY>(y, "PythonPlant.output", "return value");
    if (!out.allFinite())
      throw PlantFault("PythonPlant.output returned a non-finite y = " + list(out), "x = " + list(head(x)));
    return out;
  }
  void project(State&) const {}

 private:
  Eigen::VectorXd head(const State& x) const { return x.head(p_.state_dim); }
  template <typename V>
  static std::string list(const V& v) {
    std::string s;
    for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt_number(double(v(i)));
    return "[" + s + "]";
  }
  Params p_;
};

template <typename Plant, typename C>
void def_simulate_python_one(py::module_& m) {
  m.def(
      "simulate",
      [](const PythonPlantSpec& plant, C& controller, const Scenario<double>& scenario,
         const RigConfig<double>& rig, py::handle max_trace_bytes) {
        if (plant.input_dim != Plant::input_dim || plant.output_dim != Plant::output_dim)
          throw py::type_error("simulate(): the PythonPlant's inputs/outputs do not fit this controller");
        const std::size_t n = scenario.initial_state.size();
        if (n != 0 && n != std::size_t(plant.state_dim))
          value_error("simulate()", "scenario.initial_state",
                      "must be empty or have the plant's state_dim = " + std::to_string(plant.state_dim) +
                          " entries, got " + std::to_string(n));
        for (const auto& d : scenario.disturbances)
          if (d.state_index >= plant.state_dim)
            value_error("simulate()", "scenario.disturbances", "names a state beyond state_dim");
        Scenario<double> padded = scenario;  // the plant's states, then the unused ones at 0
        if (n != 0) padded.initial_state.resize(kMaxStates, 0.0);
        Trace<double> tr =
            run_simulate(Plant(plant), controller, padded, rig, max_trace_bytes, false);  // calls Python
        tr.output_unit = plant.output_unit;
        tr.input_unit = plant.input_unit;
        return tr;
      },
      py::arg("plant"), py::arg("controller"), py::arg("scenario"), py::arg("rig") = paper::rig<double>(),
      py::kw_only(), py::arg("max_trace_bytes") = kDefaultMaxTraceBytes);
}

/// simulate(python_plant, controller, ...) for each of the controllers Cs.
template <typename Plant, typename... Cs>
void def_simulate_python(py::module_& m) {
  (def_simulate_python_one<Plant, Cs>(m), ...);
}

void bind_python_plant(py::module_& m) {
  using S = PythonPlantSpec;
  bind_record<S>(m, "PythonPlant",
                 "A plant given as Python callables, simulated by the rig like the C++ plants (RK4 in C++):\n"
                 "  rhs(x, u) -> dx/dt (state_dim,), output(x) -> y (a float, or (output_dim,)),\n"
                 "x a float64 array (state_dim,), u (input_dim,). For prototyping: every derivative is a "
                 "Python call.",
                 field("state_dim", &S::state_dim, "number of states"), field("input_dim", &S::input_dim, "number of inputs"),
                 field("output_dim", &S::output_dim, "number of outputs"), field("output_unit", &S::output_unit, "unit of y"),
                 field("input_unit", &S::input_unit, "unit of u"))
      .def(py::init([](py::object rhs, py::object output, int state_dim, int input_dim, int output_dim,
                       std::string ou, std::string iu) {
             const char* w = "PythonPlant()";
             if (!PyCallable_Check(rhs.ptr())) type_error(w, "rhs", "a callable rhs(x, u)", rhs);
             if (!PyCallable_Check(output.ptr())) type_error(w, "output", "a callable output(x)", output);
             if (state_dim < 1 || state_dim > kMaxStates)
               value_error(
                   w, "state_dim",
                   "must be in 1.." + std::to_string(kMaxStates) + ", got " + std::to_string(state_dim));
             if (!((input_dim == 1 && output_dim == 1) || (input_dim == 2 && output_dim == 2)))
               value_error(w, "input_dim",
                           "and output_dim must be 1 and 1 (SISO) or 2 and 2 (the MIMO controllers)");
             return S{rhs, output, state_dim, input_dim, output_dim, ou, iu};
           }),
           py::arg("rhs"), py::arg("output"), py::kw_only(), py::arg("state_dim"), py::arg("input_dim") = 1,
           py::arg("output_dim") = 1, py::arg("output_unit") = "", py::arg("input_unit") = "");

  def_simulate_python<PythonPlant<1, 1>, paper::NanfsmcController<double>, paper::AnsmcController<double>,
                      Pid<double>>(m);
  def_simulate_python<PythonPlant<2, 2>, qts::NanfsmcController<double>, qts::AnsmcController<double>,
                      qts::PidController<double>, qts::NanfsmcCrossController<double>>(m);
}

}  // namespace nanfsmc::bindings
