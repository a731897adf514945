// SPDX-License-Identifier: BSD-3-Clause
// nanfsmc._core: the rig, the scenarios, the recorded trace and the closed-loop simulation.
// `simulate` runs a whole experiment in C++ (GIL released) and returns a Trace whose columns are
// read-only NumPy views. Conveniences over these (`key in trace`, to_dict, reprs, a scenario's
// reference and channels) are Python: nanfsmc/_sim.py.
#include <nanfsmc/plants/dc_motor_arm.hpp>
#include <nanfsmc/presets/quadruple_tank.hpp>
#include <nanfsmc/sim/trace_csv.hpp>
#include <nanfsmc/studies/engine.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <tuple>

#include "bind_concepts.hpp"

namespace nanfsmc::bindings {

using RigP = RigConfig<double>;
using Sc = Scenario<double>;
using Tr = Trace<double>;

// ---- scenarios -----------------------------------------------------------------------------------

static ReferenceProfile<double> to_reference(py::handle h, const std::string& where,
                                             const std::string& arg = "reference") {
  const auto a = to_real_array(h, where, arg);
  if (a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) < 1)
    value_error(
        where, arg,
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

/// Scenario::validate without the plant's state size (simulate checks that).
static void check_scenario(const Sc& s) {
  const int state_dim = s.initial_state.empty() ? INT_MAX : int(s.initial_state.size());
  const ConfigError e = Sc::validate(s, int(s.reference.size()), state_dim);
  if (e) {
    std::string name = e.parameter;
    if (e.index >= 0) name += "[" + std::to_string(e.index) + "]";
    throw py::value_error("Scenario(): invalid argument '" + name + "' = " + fmt_number(e.value) + ": " +
                          e.requirement);
  }
}

using Steps = std::vector<std::pair<double, double>>;
static Steps steps_of(const ReferenceProfile<double>& r) {
  Steps s;
  for (const auto& st : r.steps) s.emplace_back(st.t_s, st.value);
  return s;
}

static void bind_scenario(py::module_& m) {
  py::class_<Sc> sc(
      m, "Scenario",
      "A closed-loop experiment: a piecewise-constant reference, disturbances, initial state, duration.");
  sc.def(
      py::init([](py::handle reference, py::handle references, py::handle disturbances, py::handle duration_s,
                  py::handle initial_state, py::handle name) {
        const std::string w = "Scenario()";
        if (!reference.is_none() && !references.is_none())
          throw py::type_error(w + ": give 'reference' or 'references', not both ('reference' is 'references' "
                                   "of one output channel)");
        if (reference.is_none() && references.is_none())
          throw py::type_error(w + ": argument 'reference' is required: [(t_s, value), ...] (or 'references': "
                                   "one such list per output channel)");
        std::vector<ReferenceProfile<double>> refs;
        if (!reference.is_none()) {
          refs.push_back(to_reference(reference, w));
        } else {
          if (PyUnicode_Check(references.ptr()) || PyBytes_Check(references.ptr()) ||
              !py::isinstance<py::sequence>(references))
            type_error(w, "references", "a sequence of references, one [(t_s, value), ...] per output channel",
                       references);
          const auto seq = py::reinterpret_borrow<py::sequence>(references);
          if (seq.size() == 0)
            value_error(w, "references", "must hold one reference per output channel, got none");
          for (std::size_t c = 0; c < seq.size(); ++c) {
            const std::string arg = "references[" + std::to_string(c) + "]";
            refs.push_back(to_reference(seq[c], w, arg));
            if (const ConfigError e = ReferenceProfile<double>::validate(refs.back())) {
              std::string name = e.parameter;  // reference.t_s -> references[c].t_s
              name = arg + name.substr(std::min(name.size(), std::string("reference").size()));
              if (e.index >= 0) name += "[" + std::to_string(e.index) + "]";
              throw py::value_error(w + ": invalid argument '" + name + "' = " + fmt_number(e.value) + ": " +
                                    e.requirement);
            }
          }
        }
        Sc s{to_str(name, w, "name"), to_double(duration_s, w, "duration_s"), std::move(refs),
             to_disturbances(disturbances, w),
             initial_state.is_none() ? std::vector<double>() : to_vector(initial_state, w, "initial_state")};
        check_scenario(s);
        return s;
      }),
      py::kw_only(), py::arg("reference") = py::none(), py::arg("references") = py::none(),
      py::arg("disturbances") = py::list(), py::arg("duration_s") = 800.0, py::arg("initial_state") = py::none(),
      py::arg("name") = "",
      "reference: [(t_s, value), ...] in increasing t_s; y_d(t) is the level of the last step with t_s <= "
      "t.\n"
      "references: instead of reference, one such list per output channel (a MIMO plant: the quadruple\n"
      "  tank's y1, y2); the scenario's channels are its length.\n"
      "disturbances: [(t_s, tank_index, delta_cm), ...]: at the first sample >= t_s, delta_cm [cm] is "
      "added at once\n"
      "  to the level of tank tank_index (0-based; the coupled tank's measured tank is 1).\n"
      "duration_s: length [s]. initial_state: initial levels [cm] (None: empty tanks).");
  sc.def_readonly("name", &Sc::name, "the name tables and files use");
  sc.def_readonly("duration_s", &Sc::duration_s, "[s]");
  sc.def_property_readonly(
      "references",
      [](const Sc& s) {
        std::vector<Steps> v;
        for (const auto& r : s.reference) v.push_back(steps_of(r));
        return v;
      },
      "one [(t_s, value), ...] per output channel (a MIMO scenario, e.g. qts_benchmark(), has several)");
  sc.def_property_readonly(
      "disturbances",
      [](const Sc& s) {
        std::vector<std::tuple<double, int, double>> v;
        for (const auto& d : s.disturbances) v.emplace_back(d.t_s, d.state_index, d.delta);
        return v;
      },
      "[(t_s, tank_index, delta_cm), ...]");
  sc.def_property_readonly(
      "initial_state", [](const Sc& s) { return to_numpy(s.initial_state); }, "[cm] (empty: zeros)");
  sc.def_property_readonly("event_times_s", &studies::event_times,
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
}

// ---- traces ----------------------------------------------------------------------------------------

/// Column `key` of the Trace self (Trace::columns() or "status"), a read-only NumPy view.
static py::array trace_column(py::object self, const std::string& key) {
  const Tr& tr = self.cast<const Tr&>();
  if (key == "status") return column_view(tr.status, tr.size(), 1, self);
  for (const auto& c : Tr::columns()) {
    if (key != c.name) continue;
    if (c.width == Tr::Width::weights) return column_view(tr.w, tr.size(), tr.channels, self, tr.weights);
    return column_view(tr.*c.values, tr.size(), tr.per_sample(c.width), self);
  }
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
  std::vector<std::string> keys;
  for (const auto& c : Tr::columns()) keys.emplace_back(c.name);
  keys.emplace_back("status");
  const auto column_doc = [](const std::string& k) -> const char* {
    if (k == "t_s") return "sample times [s], shape (N,)";
    if (k == "reference") return "reference y_d [output_unit]";
    if (k == "output_true") return "the plant's true output y [output_unit]";
    if (k == "output_measured") return "what the sensor showed the controller [output_unit]";
    if (k == "command") return "the command applied to the plant, per plant input [input_unit]";
    if (k == "u_hat") return "RBF output u_hat, Eq. (6) [input_unit] (0 for PID)";
    if (k == "u_sd") return "sliding-mode term u_sd, Eq. (28) [input_unit] (0 for PID)";
    if (k == "S") return "sliding surface S, Eq. (16) (0 for PID)";
    if (k == "delta_bar") return "robustness gain in use [input_unit] (0 for PID)";
    if (k == "w") return "RBF weights, shape (N, n_weights) or (N, channels, n_weights) [input_unit]";
    if (k == "status") return "Status bits of each sample, OR-ed over channels (uint16)";
    return "a column of the trace";
  };
  for (const auto& k : keys)
    cls.def_property_readonly(k.c_str(), [k](py::object self) { return trace_column(self, k); }, column_doc(k));
  cls.def("__getitem__", &trace_column, py::arg("key"));
  cls.def(
      "keys", [keys](const Tr&) { return keys; }, "The column names.");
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
      [](const Tr& tr, py::handle p) {
        const char* w = "Trace.to_csv()";
        if (!PyUnicode_Check(p.ptr()) && !py::isinstance(p, py::module_::import("os").attr("PathLike")))
          type_error(w, "path", "a path (str or os.PathLike)", p);
        const py::object fs = py::module_::import("os").attr("fspath")(p);
        if (!PyUnicode_Check(fs.ptr())) type_error(w, "path", "a path (str or os.PathLike of str)", fs);
        const std::string path = fs.cast<std::string>();
        if (!write_trace_csv(tr, path))
          throw py::value_error("Trace.to_csv(): argument 'path': cannot write " + path);
      },
      py::arg("path"), "Writes the trace as CSV (the format of the C++ example's traces/*.csv).");
}

/// A one-channel Trace from columns recorded elsewhere (nanfsmc.pil.run: the firmware's run):
/// t_s, reference, output_true, output_measured, command and status, equal lengths; the
/// controller's inner signals (u_hat, u_sd, S, delta_bar) are not sent by the firmware: zeros.
static Tr trace_from_columns(const py::dict& cols) {
  const char* w = "_trace_from_columns()";
  Tr tr;
  tr.output_unit = "cm";
  tr.input_unit = "V";
  std::size_t n = 0;
  bool first = true;
  const auto column = [&](const char* key) {
    if (!cols.contains(key)) value_error(w, "cols", std::string("lacks the column '") + key + "'");
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(cols[key]);
    if (!a || a.ndim() != 1) value_error(w, "cols", std::string("column '") + key + "' must be a 1-D array of reals");
    const std::size_t len = std::size_t(a.shape(0));
    if (first) n = len;
    else if (len != n) value_error(w, "cols", std::string("column '") + key + "' has " + std::to_string(len) + " rows, not " + std::to_string(n));
    first = false;
    return std::vector<double>(a.data(), a.data() + len);
  };
  tr.t_s = column("t_s");
  tr.reference = column("reference");
  tr.output_true = column("output_true");
  tr.output_measured = column("output_measured");
  tr.command = column("command");
  const auto status = column("status");
  for (double b : status) {
    if (!(b >= 0 && b <= 65535 && b == std::floor(b))) value_error(w, "cols", "column 'status' must hold 16-bit Status bits");
    tr.status.push_back(StatusBits(b));
  }
  tr.u_hat.assign(n, 0.0);
  tr.u_sd.assign(n, 0.0);
  tr.S.assign(n, 0.0);
  tr.delta_bar.assign(n, 0.0);
  return tr;
}

void bind_sim(py::module_& m) {
  auto rig = bind_params<RigP>(
      m, "Rig",
      "The virtual rig: sample time, RK4 sub-steps, measurement delay, sensor noise, actuator limits\n"
      "(defaults: the paper rig, no delay and no noise).",
      st::rig_fields(), [] { return paper::rig<double>(); }, [](const RigP& r) { return RigP::validate(r); });
  rig.def_property_readonly("delay_samples", &RigP::delay_samples, "the delay in whole samples");
  bind_scenario(m);
  bind_trace(m);
  // after Trace, so that its signature names the returned type
  m.def("_trace_from_columns", &trace_from_columns, py::arg("cols"),
        "A one-channel Trace (cm, V) from a dict of equal-length columns t_s, reference, output_true,\n"
        "output_measured, command, status (nanfsmc.pil.run); u_hat, u_sd, S, delta_bar are zeros.");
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
