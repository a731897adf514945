// nanfsmc._core: the rig, the scenarios, the recorded trace and the closed-loop simulation.
// `simulate` runs a whole experiment in C++ (GIL released) and returns a Trace whose columns are
// read-only NumPy views.
#include <nanfsmc/core/adaptive_neural_smc.hpp>
#include <nanfsmc/core/pid.hpp>
#include <nanfsmc/core/status.hpp>
#include <nanfsmc/plants/coupled_tank.hpp>
#include <nanfsmc/presets/paper.hpp>
#include <nanfsmc/sim/closed_loop.hpp>
#include <nanfsmc/sim/trace_csv.hpp>
#include <nanfsmc/presets/paper_benchmarks.hpp>
#include <nanfsmc/presets/dc_motor_arm.hpp>
#include <nanfsmc/presets/quadruple_tank.hpp>
#include <nanfsmc/plants/dc_motor_arm.hpp>
#include <nanfsmc/plants/quadruple_tank.hpp>
#include <nanfsmc/studies/engine.hpp>

#include <climits>

#include "bind_concepts.hpp"

namespace nanfsmc::bindings {

using RigP = RigConfig<double>;
using Sc = Scenario<double>;
using Tr = Trace<double>;

// ---- scenarios -----------------------------------------------------------------------------------

static ReferenceProfile<double> to_reference(py::handle h, const std::string& where) {
  const auto a = to_real_array(h, where, "reference");
  if (a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) < 1)
    value_error(
        where, "reference",
        "must be a sequence of (t_s, value) pairs, shape (n, 2) with n >= 1, got shape " + shape_str(a));
  ReferenceProfile<double> r;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) r.steps.push_back({a.at(i, 0), a.at(i, 1)});
  return r;
}

static std::vector<Disturbance<double>> to_disturbances(py::handle h, const std::string& where) {
  std::vector<Disturbance<double>> out;
  if (h.is_none()) return out;
  if (!py::isinstance<py::sequence>(h) || PyUnicode_Check(h.ptr()))
    type_error(where, "disturbances", "a sequence of (t_s, tank_index, delta_cm) tuples", h);
  const auto seq = py::reinterpret_borrow<py::sequence>(h);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const py::object item = seq[i];
    const std::string name = "disturbances[" + std::to_string(i) + "]";
    if (!py::isinstance<py::sequence>(item) || PyUnicode_Check(item.ptr()) || py::len(item) != 3)
      value_error(where, name, "must be a (t_s, tank_index, delta_cm) triple, got " + repr_str(item));
    const auto t = py::reinterpret_borrow<py::sequence>(item);
    out.push_back({to_double(t[0], where, name + ".t_s"), int(to_int(t[1], where, name + ".tank_index")),
                   to_double(t[2], where, name + ".delta_cm")});
  }
  return out;
}

static void check_scenario(const Sc& s) {
  // The plant is not known yet: check all but the plant's state size (simulate checks that).
  const int state_dim = s.initial_state.empty() ? INT_MAX : int(s.initial_state.size());
  const ConfigError e = Sc::validate(s, int(s.reference.size()), state_dim);
  if (e) {
    std::string name = e.parameter;
    if (e.index >= 0) name += "[" + std::to_string(e.index) + "]";
    throw py::value_error("Scenario(): invalid argument '" + name + "' = " + fmt_number(e.value) + ": " +
                          e.requirement);
  }
}

static py::list steps_list(const ReferenceProfile<double>& r) {
  py::list l;
  for (const auto& st : r.steps) l.append(py::make_tuple(st.t_s, st.value));
  return l;
}

// ---- traces ----------------------------------------------------------------------------------------

static const char* const kTraceKeys[] = {"t_s",       "reference", "output_true", "output_measured",
                                         "command",   "u_hat",     "u_sd",        "S",
                                         "delta_bar", "w",         "status"};

static py::array trace_column(const Tr& tr, const std::string& key, py::handle self) {
  const std::size_t n = tr.size();
  if (key == "t_s") return column_view(tr.t_s, n, 1, self);
  if (key == "command") return column_view(tr.command, n, tr.inputs, self);
  if (key == "w") return column_view(tr.w, n, tr.channels, self, tr.weights);
  if (key == "status") return column_view(tr.status, n, 1, self);
  const std::pair<const char*, std::vector<double> Tr::*> per_channel[] = {
      {"reference", &Tr::reference},
      {"output_true", &Tr::output_true},
      {"output_measured", &Tr::output_measured},
      {"u_hat", &Tr::u_hat},
      {"u_sd", &Tr::u_sd},
      {"S", &Tr::S},
      {"delta_bar", &Tr::delta_bar}};
  for (const auto& [k, col] : per_channel)
    if (key == k) return column_view(tr.*col, n, tr.channels, self);
  throw py::key_error(key);
}

static void bind_trace(py::module_& m) {
  py::class_<Tr> cls(
      m, "Trace",
      "A recorded closed-loop run: one row per recorded sample. Columns are read-only NumPy arrays,\n"
      "as attributes or by key (trace['command']); channel-wise columns have shape (N,) for one output:\n"
      "  t_s [s], reference, output_true, output_measured [output_unit], command, u_hat, u_sd [input_unit],\n"
      "  S [-], delta_bar [input_unit], w (N, n_weights) [input_unit], status (uint16 Status bits).\n"
      "output_unit / input_unit are the plant's (the coupled tank: 'cm', 'V').");
  for (const char* key : kTraceKeys) {
    const std::string k = key;
    cls.def_property_readonly(key,
                              [k](py::object self) { return trace_column(self.cast<const Tr&>(), k, self); });
  }
  cls.def("__getitem__", [](py::object self, const std::string& key) {
    return trace_column(self.cast<const Tr&>(), key, self);
  });
  cls.def("__contains__", [](const Tr&, const std::string& key) {
    for (const char* k : kTraceKeys)
      if (key == k) return true;
    return false;
  });
  cls.def("keys", [](const Tr&) {
    py::list l;
    for (const char* k : kTraceKeys) l.append(k);
    return l;
  });
  cls.def(
      "to_dict",
      [](py::object self) {
        py::dict d;
        for (const char* k : kTraceKeys) d[k] = trace_column(self.cast<const Tr&>(), k, self);
        return d;
      },
      "The columns as a dict of read-only NumPy arrays.");
  cls.def("__len__", &Tr::size);
  cls.def_readonly("channels", &Tr::channels, "output channels");
  cls.def_readonly("inputs", &Tr::inputs, "plant inputs");
  cls.def_readonly("n_weights", &Tr::weights, "RBF weights per channel (0 for PID)");
  cls.def_readonly("output_unit", &Tr::output_unit,
                   "the plant's output unit: reference, output_true, output_measured (e.g. 'cm')");
  cls.def_readonly("input_unit", &Tr::input_unit,
                   "the plant's input unit: command, u_hat, u_sd, delta_bar (e.g. 'V')");
  cls.def(
      "to_csv",
      [](const Tr& tr, const std::string& path) {
        if (!write_trace_csv(tr, path))
          throw py::value_error("Trace.to_csv(): argument 'path': cannot write " + path);
      },
      py::arg("path"), "Writes the trace as CSV (the format of the C++ example's traces/*.csv).");
  cls.def("__repr__", [](const Tr& tr) {
    return "<nanfsmc.Trace " + std::to_string(tr.size()) + " samples, " + std::to_string(tr.channels) +
           " channel(s), " + std::to_string(tr.weights) + " weights>";
  });
}

void bind_sim(py::module_& m) {
  auto rig = bind_params<RigP>(
      m, "Rig",
      "The virtual rig: sample time, RK4 sub-steps, measurement delay, sensor noise, actuator limits\n"
      "(defaults: the paper rig, no delay and no noise).",
      st::rig_fields(), [] { return paper::rig<double>(); }, [](const RigP& r) { return RigP::validate(r); });
  rig.def_property_readonly("delay_samples", &RigP::delay_samples, "the delay in whole samples");

  py::class_<Sc> sc(
      m, "Scenario",
      "A closed-loop experiment: a piecewise-constant reference, disturbances, initial state, duration.");
  sc.def(py::init([](py::handle reference, py::handle disturbances, py::handle duration_s,
                     py::handle initial_state, py::handle name) {
           const std::string w = "Scenario()";
           Sc s;
           s.reference = {to_reference(reference, w)};
           s.disturbances = to_disturbances(disturbances, w);
           s.duration_s = to_double(duration_s, w, "duration_s");
           if (!initial_state.is_none()) s.initial_state = to_vector(initial_state, w, "initial_state");
           s.name = to_str(name, w, "name");
           check_scenario(s);
           return s;
         }),
         py::kw_only(), py::arg("reference"), py::arg("disturbances") = py::list(),
         py::arg("duration_s") = 800.0, py::arg("initial_state") = py::none(), py::arg("name") = "",
         "reference: [(t_s, value), ...] in increasing t_s; y_d(t) is the level of the last step with t_s <= "
         "t.\n"
         "disturbances: [(t_s, tank_index, delta_cm), ...]: at the first sample >= t_s, delta_cm [cm] is "
         "added at once\n"
         "  to the level of tank tank_index (0-based; the coupled tank's measured tank is 1).\n"
         "duration_s: length [s]. initial_state: initial levels [cm] (None: empty tanks).");
  sc.def_readonly("name", &Sc::name);
  sc.def_readonly("duration_s", &Sc::duration_s, "[s]");
  sc.def_property_readonly(
      "reference", [](const Sc& s) { return s.reference.empty() ? py::list() : steps_list(s.reference[0]); },
      "[(t_s, value), ...] of channel 0 (see references)");
  sc.def_property_readonly(
      "references",
      [](const Sc& s) {
        py::list out;
        for (const auto& r : s.reference) out.append(steps_list(r));
        return out;
      },
      "one [(t_s, value), ...] per output channel (a MIMO scenario, e.g. qts_benchmark(), has several)");
  sc.def_property_readonly(
      "channels", [](const Sc& s) { return s.reference.size(); }, "number of output channels");
  sc.def_property_readonly(
      "disturbances",
      [](const Sc& s) {
        py::list l;
        for (const auto& d : s.disturbances) l.append(py::make_tuple(d.t_s, d.state_index, d.delta));
        return l;
      },
      "[(t_s, tank_index, delta_cm), ...]");
  sc.def_property_readonly(
      "initial_state", [](const Sc& s) { return to_numpy(s.initial_state); }, "[cm] (empty: zeros)");
  sc.def_property_readonly(
      "event_times_s", [](const Sc& s) { return studies::event_times(s); },
      "reference-step and disturbance times [s], sorted (the segments of transients())");
  sc.def(
      "reference_at",
      [](const Sc& s, py::handle t, py::handle channel) {
        const char* w = "Scenario.reference_at()";
        const long long c = to_int(channel, w, "channel");
        if (c < 0 || c >= (long long)s.reference.size())
          value_error(
              w, "channel",
              "must be in 0.." + std::to_string(s.reference.size() - 1) + ", got " + std::to_string(c));
        const auto& r = s.reference[std::size_t(c)];
        return map_real(t, w, "t_s", [&r](double x) { return r.at(x); });
      },
      py::arg("t_s"), py::arg("channel") = 0, "y_d(t) [cm] of output channel `channel` (0-based)");
  sc.def("__repr__", [](const Sc& s) {
    return "<nanfsmc.Scenario '" + s.name + "' " + fmt_number(s.duration_s) + " s, " +
           std::to_string(s.reference.empty() ? 0 : s.reference[0].steps.size()) + " reference steps, " +
           std::to_string(s.disturbances.size()) + " disturbances>";
  });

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
      [](double delay_s, double noise_std, std::uint64_t seed) {
        auto r = paper::rig<double>(delay_s, noise_std, seed);
        check(RigP::validate(r), "paper_rig");
        return r;
      },
      py::arg("delay_s") = 0.0, py::arg("noise_std") = 0.0, py::arg("seed") = 1,
      "The paper rig (Ts = 0.01 s, 1 RK4 step per sample, pump 0..12 V) with the given delay [s], noise\n"
      "[cm] and seed.");

  bind_trace(m);
}

/// After the plants and controllers are bound (their Python names then appear in the signatures).
void bind_simulate(py::module_& m) {
  def_simulates<CoupledTank<double>, paper::NanfsmcController<double>, paper::AnsmcController<double>,
                Pid<double>>(m);
  def_simulates<DcMotorArm<double>, paper::NanfsmcController<double>, paper::AnsmcController<double>,
                Pid<double>>(m);
  def_simulates<QuadrupleTank<double>, qts::NanfsmcController<double>, qts::AnsmcController<double>,
                qts::PidController<double>, qts::NanfsmcCrossController<double>>(m);
}

}  // namespace nanfsmc::bindings
