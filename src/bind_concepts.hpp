// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One binding template per concept, so that binding a class is a few lines (bind_*.cpp):
//   bind_controller<C>       a controller: AdaptiveNeuralSmc of any gain policy, Pid, a MimoController
//   bind_plant<Plant>        a plant, bound as its Params (plants are values: Params -> Plant)
//   def_simulate<Plant, C>   simulate(plant, controller, scenario, rig) for one pair that fits
// Every controller: keyword arguments from its field table, `params`, repr with the parameters,
// step -> (command, Status), reset, state() / set_state() (dicts of NumPy arrays and numbers; the
// keys: studies::state_fields), the functional step next(state, ...) -> (command, status, state'),
// copy, deepcopy and pickle.
#include <nanfsmc/core/adaptive_neural_smc.hpp>
#include <nanfsmc/core/mimo_controller.hpp>
#include <nanfsmc/core/pid.hpp>
#include <nanfsmc/presets/paper.hpp>
#include <nanfsmc/presets/paper_benchmarks.hpp>
#include <nanfsmc/sim/closed_loop.hpp>

#include <chrono>
#include <climits>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <unordered_set>

#include "bindings.hpp"

namespace nanfsmc::bindings {

// ---- the in-use lock: a controller a simulate() runs is not touched meanwhile ----------------------

/// The controllers simulate() is running, by address (read and written with the GIL held only).
inline std::unordered_set<const void*>& controllers_in_use() {
  static auto* s = new std::unordered_set<const void*>();  // lives as long as the interpreter
  return *s;
}
/// c itself; RuntimeError when a simulate() on another thread runs it.
template <typename C>
C& idle(C& c, const std::string& where) {
  if (controllers_in_use().count(&c))
    throw std::runtime_error(where +
                             ": the controller is in use by another simulate() (another thread); "
                             "give each thread its own controller (copy.copy(controller))");
  return c;
}
/// Holds a controller for one simulate() (made and destroyed with the GIL held).
template <typename C>
struct InUse {
  InUse(C& c, const std::string& where) : c_(&idle(c, where)) { controllers_in_use().insert(c_); }
  InUse(const InUse&) = delete;
  ~InUse() { controllers_in_use().erase(c_); }
  const void* c_;
};

/// nanfsmc.Status (an enum.IntFlag declared from the C++ enum in bind_controllers.cpp).
py::object status_of(Status s);

// ---- state <-> dict: the field table of each State (studies::state_fields) ---------------------------

/// The state of one SISO controller C in the dict d: every key of its table and no other.
template <typename C>
typename C::State from_exact_dict(py::handle h, const std::string& where) {
  const auto& t = st::state_fields<C>();
  if (!py::isinstance<py::dict>(h)) type_error(where, "state", "a dict (as state() returns)", h);
  const auto d = py::reinterpret_borrow<py::dict>(h);
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    if (!t.find(key)) value_error(where, "state", "has an unknown key '" + key + "'");
  }
  typename C::State s{};
  for (const auto& f : t.fields()) {
    if (!d.contains(f.name)) value_error(where, "state", "lacks '" + f.name + "'");
    set_field(f, s, d[py::str(f.name)], where);
  }
  return s;
}

template <typename C>
py::dict state_dict(const typename C::State& s) {
  if constexpr (detail::is_mimo<C>::value) {
    py::list l;
    for (const auto& c : s.channel) l.append(to_dict(st::state_fields<typename C::Channel>(), c));
    return py::dict(py::arg("channel") = l);
  } else {
    return to_dict(st::state_fields<C>(), s);
  }
}

/// The state in h (a dict as state() returns), checked by c.validate_state.
template <typename C>
typename C::State state_from(const C& c, py::handle h, const std::string& where) {
  typename C::State s;
  if constexpr (detail::is_mimo<C>::value) {
    constexpr std::size_t n = C::channels;
    if (!py::isinstance<py::dict>(h)) type_error(where, "state", "a dict (as state() returns)", h);
    const auto d = py::reinterpret_borrow<py::dict>(h);
    if (d.size() != 1 || !d.contains("channel") || !py::isinstance<py::sequence>(d["channel"]) ||
        py::len(d["channel"]) != n)
      value_error(where, "state",
                  "must hold 'channel' alone: a list of " + std::to_string(n) + " channel states");
    const py::object l = d["channel"];
    for (std::size_t k = 0; k < n; ++k)
      s.channel[k] = from_exact_dict<typename C::Channel>(l[py::int_(k)], where);
  } else {
    s = from_exact_dict<C>(h, where);
  }
  check(c.validate_state(s), where, "", ": invalid state '");
  return s;
}

// ---- what every controller has ---------------------------------------------------------------------

/// A params or state dict as nested tuples of plain values (arrays as their elements), comparable by ==.
inline py::object plain(py::handle h) {
  py::list out;
  if (py::isinstance<py::dict>(h)) {
    for (const auto& kv : py::reinterpret_borrow<py::dict>(h)) out.append(py::make_tuple(kv.first, plain(kv.second)));
  } else if (py::isinstance<py::array>(h)) {
    return py::tuple(h.attr("ravel")().attr("tolist")());
  } else if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
    for (const auto x : h) out.append(plain(x));
  } else {
    return py::reinterpret_borrow<py::object>(h);
  }
  return py::tuple(out);
}

/// A reference or measurement as C takes it: a number (SISO) or one per channel (MIMO).
template <typename C>
auto to_signal(py::handle h, const std::string& where, const char* arg) {
  if constexpr (detail::is_mimo<C>::value)
    return to_fixed_vec<C::channels>(h, where, arg);
  else
    return to_double(h, where, arg);
}

/// A sequence of n integers (indices: a pairing, cross inputs); no float is truncated to one.
inline std::vector<int> to_ints(py::handle h, const std::string& where, const std::string& arg, int n,
                                const char* what) {
  const std::string expected = "a sequence of " + std::to_string(n) + " integers";
  if (PyUnicode_Check(h.ptr()) || PyBytes_Check(h.ptr()) || !py::isinstance<py::sequence>(h))
    type_error(where, arg, expected, h);
  const auto seq = py::reinterpret_borrow<py::sequence>(h);
  if (seq.size() != std::size_t(n))
    value_error(where, arg,
                "must hold " + std::to_string(n) + " " + what + ", got " + std::to_string(seq.size()));
  std::vector<int> out;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string name = arg + "[" + std::to_string(i) + "]";
    const long long x = to_int(seq[i], where, name);
    if (x < INT_MIN || x > INT_MAX) value_error(where, name, "is out of range: " + std::to_string(x));
    out.push_back(int(x));
  }
  return out;
}

/// The Params of a MimoController C from keywords over p: `channel` (a dict of channel keywords for
/// every channel, or a list of one per channel), `pairing` and, with cross inputs, `cross`.
template <typename C>
typename C::Params mimo_params(const st::FieldTable<typename C::ChannelParams>& t, typename C::Params p,
                               const py::dict& k, const std::string& owner) {
  constexpr int N = C::channels;
  const std::string w = owner + "()";
  for (const auto& [key, v] : k) {
    const std::string kw = py::str(key);
    if (kw == "channel") {
      const bool one = py::isinstance<py::dict>(v);
      if (!one && (!py::isinstance<py::sequence>(v) || py::len(v) != std::size_t(N)))
        type_error(w, "channel", "a dict of channel keywords or a list of " + std::to_string(N) + " of them",
                   v);
      for (std::size_t c = 0; c < std::size_t(N); ++c) {
        const py::object d = one ? py::reinterpret_borrow<py::object>(v) : py::object(v[py::int_(c)]);
        const std::string ch = "channel[" + std::to_string(c) + "]";
        if (!py::isinstance<py::dict>(d)) type_error(w, ch, "a dict", d);
        p.channel[c] = parse_kwargs(t, p.channel[c], d.cast<py::dict>(), owner + "." + ch);
      }
    } else if (kw == "pairing") {
      const auto a = to_ints(v, w, "pairing", N, "plant inputs");
      for (std::size_t c = 0; c < std::size_t(N); ++c) p.pairing[c] = a[c];
    } else if (kw == "cross" && C::ExtraInputs > 0) {
      if (PyUnicode_Check(v.ptr()) || !py::isinstance<py::sequence>(v))
        type_error(w, "cross", "a sequence of " + std::to_string(N) + " rows of channel indices", v);
      const auto rows = py::reinterpret_borrow<py::sequence>(v);
      if (rows.size() != std::size_t(N))
        value_error(w, "cross", "must hold " + std::to_string(N) + " rows, got " + std::to_string(rows.size()));
      for (std::size_t c = 0; c < std::size_t(N); ++c) {
        const auto row = to_ints(rows[c], w, "cross[" + std::to_string(c) + "]", C::ExtraInputs, "channel indices");
        for (std::size_t j = 0; j < std::size_t(C::ExtraInputs); ++j) p.cross[c][j] = row[j];
      }
    } else {
      throw py::type_error(w + " got an unexpected keyword argument '" + kw + "' (valid: channel, pairing" +
                           (C::ExtraInputs > 0 ? ", cross" : "") + ", setting)");
    }
  }
  check(C::validate(p), owner, "()", ": invalid argument '", keywords_of(t));
  return p;
}

/// A controller C configured by keyword arguments over preset(kwargs) (which may take keywords of its
/// own, e.g. Pid's `case`, the MIMO `setting`), checked by the field table `t` of its (channel)
/// parameters: C(**kwargs), `params`, step, the functional step next, last_command, state() /
/// set_state(), reset, copy, deepcopy, pickle, repr and diagnostics; an adaptive controller's weights,
/// start-up clock, network and gain. Commands are a float (SISO) or an array per plant input (MIMO).
template <typename C, typename Q, typename Preset>
py::class_<C> bind_controller(py::module_& m, const char* name, const std::string& what,
                              const st::FieldTable<Q>& t, Preset preset, py::list extra_sig = py::list()) {
  using P = typename C::Params;
  constexpr bool mimo = detail::is_mimo<C>::value, adaptive = detail::weight_count<C>::value > 0;
  py::dict none;
  const P defaults = preset(none);
  const std::string owner = name;
  std::string doc = what + "\n\nKeyword arguments (defaults: the paper preset):\n";
  if constexpr (mimo)
    doc = what + "\n\nKeywords: channel (a dict of channel keywords, or one per channel:\n" +
          kwargs_doc(t, defaults.channel[0]) + "), pairing (plant input per channel)" +
          (C::ExtraInputs > 0 ? ", cross (the channels whose e_bar feed each RBF)" : "") + ".";
  else
    doc += kwargs_doc(t, defaults);
  py::class_<C> cls(m, name, doc.c_str());
  const auto make = [&t, preset, owner](py::dict k) {
    if constexpr (mimo)
      return mimo_params<C>(t, preset(k), k, owner);
    else
      return make_params(t, preset(k), k, owner, [](const P& p) { return C::validate(p); });
  };
  const auto to_d = [&t](const P& p) {
    if constexpr (mimo) {
      py::list ch;
      for (const auto& c : p.channel) ch.append(to_dict(t, c));
      py::dict d(py::arg("channel") = ch, py::arg("pairing") = py::tuple(py::cast(p.pairing)));
      if constexpr (C::ExtraInputs > 0) {
        py::list cross;
        for (const auto& row : p.cross) cross.append(py::tuple(py::cast(row)));
        d["cross"] = cross;
      }
      return d;
    } else {
      return to_dict(t, p);
    }
  };
  cls.def(py::init([make](py::kwargs k) { return C(make(k)); }));
  cls.def_property_readonly(
      "params", [to_d](const C& c) { return to_d(c.params()); },
      "Every keyword argument and its value (type(c)(**c.params) is an equal, fresh controller).");
  cls.def(
      "step",
      [owner](C& c, py::handle yd, py::handle y, py::handle dt) {
        const std::string w = owner + ".step()";
        const auto r = idle(c, w).step(to_signal<C>(yd, w, "reference"), to_signal<C>(y, w, "measurement"),
                                       to_double(dt, w, "dt_s"));
        if constexpr (mimo) {
          py::list channels;
          for (const Status s : r.channel_status) channels.append(status_of(s));
          return py::make_tuple(r.command, status_of(r.status), py::tuple(channels));
        } else {
          return py::make_tuple(r.command, status_of(r.status));
        }
      },
      py::arg("reference"), py::arg("measurement"), py::arg("dt_s"),
      mimo ? "One step: references and measurements per channel (N,), dt [s]. Returns (command per\n"
             "plant input (N,), Status, per-channel Status). Atomic: a fault on any channel leaves\n"
             "every channel untouched."
           : "One control step: reference y_d and measurement y [output unit], time since the last\n"
             "step [s]. Returns (command, status): the command [input unit] and a nanfsmc.Status. A\n"
             "non-finite input or dt_s <= 0 leaves the state untouched and returns the last command\n"
             "with a fault bit set.");
  cls.def(
      "next",
      [owner](const C& c, py::handle s, py::handle yd, py::handle y, py::handle dt) {
        const std::string w = owner + ".next()";
        const auto tr = c.next(state_from(c, s, w), to_signal<C>(yd, w, "reference"),
                               to_signal<C>(y, w, "measurement"), to_double(dt, w, "dt_s"));
        return py::make_tuple(tr.result.command, status_of(tr.result.status), state_dict<C>(tr.state));
      },
      py::arg("state"), py::arg("reference"), py::arg("measurement"), py::arg("dt_s"),
      "The functional step: (command, status, next_state) from `state`, as step() would give from it;\n"
      "this controller is not changed.");
  cls.def_property_readonly(
      "last_command", [owner](const C& c) { return idle(c, owner).last_command(); },
      "the last command [input unit] (MIMO: per plant input)");
  cls.def(
      "state", [owner](const C& c) { return state_dict<C>(idle(c, owner + ".state()").state()); },
      "The whole internal state as a dict of NumPy arrays and numbers (a copy; see the C++ State).");
  cls.def(
      "set_state",
      [owner](C& c, py::handle s) {
        const std::string w = owner + ".set_state()";
        (void)idle(c, w).set_state(state_from(c, s, w));
      },
      py::arg("state"),
      "Restores a state() (validated: keys, shapes, finite values, u_last within the limits).");
  cls.def(
      "reset", [owner](C& c) { idle(c, owner + ".reset()").reset(); },
      "Restart from the initial state (weights 0, filters and start-up clock restarted).");
  cls.def("__copy__", [owner](const C& c) { return C(idle(c, owner + ".__copy__()")); });
  cls.def(
      "__deepcopy__", [owner](const C& c, py::dict) { return C(idle(c, owner + ".__deepcopy__()")); },
      py::arg("memo"));
  cls.def(py::pickle(
      [to_d, owner](const C& c) {
        return py::make_tuple(to_d(c.params()), state_dict<C>(idle(c, owner + ".__getstate__()").state()));
      },
      [make, owner](const py::tuple& s) {
        if (s.size() != 2) throw py::value_error(owner + ".__setstate__(): expected (params, state)");
        C c(make(s[0].cast<py::dict>()));
        (void)c.set_state(state_from(c, s[1], owner + ".__setstate__()"));
        return c;
      }));
  cls.def(
      "__eq__",
      [to_d, owner](const C& a, py::object other) -> py::object {
        if (!py::isinstance<C>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        const C& b = other.cast<const C&>();
        const std::string w = owner + ".__eq__()";
        return py::bool_(plain(to_d(a.params())).equal(plain(to_d(b.params()))) &&
                         plain(state_dict<C>(idle(a, w).state())).equal(plain(state_dict<C>(idle(b, w).state()))));
      },
      py::arg("other"), py::is_operator(),
      "Equal params and equal state: type(c)(**c.params) equals a fresh c, a copy equals c until one steps.");
  cls.attr("__hash__") = py::none();  // a controller changes as it steps
  cls.def("__repr__", [&t, owner](const C& c) {
    if constexpr (mimo) {
      std::string s = owner + "(pairing=" + repr_str(py::tuple(py::cast(c.params().pairing))) + ", channel=[";
      for (const auto& ch : c.params().channel)
        s += (s.back() == '[' ? "" : ", ") + params_repr(t, ch, "dict");
      return s + "])";
    } else {
      return params_repr(t, c.params(), owner);
    }
  });
  if constexpr (mimo) {
    cls.def_property_readonly_static(
        "channels", [](py::object) { return C::channels; }, "number of channels");
    const auto channel = [](const C& c, int k, const char* where) -> const C& {
      if (k < 0 || k >= C::channels) throw py::index_error(std::string(where) + ": channel out of range");
      return idle(c, where);
    };
    cls.def(
        "diagnostics", [channel](const C& c, int k) { return channel(c, k, "diagnostics()").diagnostics(k); },
        py::arg("channel"), "What the last step computed on channel `channel`.");
    if constexpr (adaptive)
      cls.def(
          "weights", [channel](const C& c, int k) { return channel(c, k, "weights()").weights(k); },
          py::arg("channel"), "RBF weights of channel `channel` (a copy).");
  } else {
    set_signature(cls, t, defaults, extra_sig);
    cls.def_property_readonly(
        "diagnostics", [owner](const C& c) { return idle(c, owner).diagnostics(); },
        "What the last step computed: Diagnostics (NANFSMC, ANSMC) or PidDiagnostics (PID).");
  }
  if constexpr (!mimo && adaptive) {
    cls.def_property_readonly(
        "weights", [](const C& c) { return idle(c, "weights").weights(); }, "RBF output weights w (a copy).");
    cls.def_property_readonly(
        "elapsed_s", [](const C& c) { return idle(c, "elapsed_s").elapsed_s(); },
        "time since configuration or reset [s]");
    cls.def_property_readonly(
        "in_startup", [](const C& c) { return idle(c, "in_startup").in_startup(); },
        "True while the start-up schedule applies");
    cls.def(
        "activations",
        [](const C& c, double e_bar, double e_bar_dot) {
          typename C::Rbf::Input x = C::Rbf::Input::Zero();
          x.template head<2>() << e_bar, e_bar_dot;
          return to_numpy(c.network().activations(x));
        },
        py::arg("e_bar"), py::arg("e_bar_dot"), "RBF activations h(x), Eq. (8), at normalized inputs.");
    cls.def(
        "delta_bar_of",
        [](const C& c, py::handle e2) {
          return map_real(e2, "delta_bar_of()", "e2",
                          [&c](double e) { return c.gain_policy().delta_bar(e); });
        },
        py::arg("e2"),
        "delta_bar [input unit] the gain policy gives for the tracking error e2 after the start-up.");
  } else if constexpr (!mimo) {
    cls.def_property_readonly(
        "integral", [](const C& c) { return idle(c, "integral").integral(); }, "int e2 dt [output unit s]");
  }
  return cls;
}

// ---- plants ----------------------------------------------------------------------------------------------

/// A plant, bound as its Params (a value), with its dimensions, units, derivative and output.
template <typename Plant>
py::class_<typename Plant::Params> bind_plant(py::module_& m, const char* name, const char* what,
                                              const st::FieldTable<typename Plant::Params>& t,
                                              typename Plant::Params (*preset)()) {
  using P = typename Plant::Params;
  auto cls = bind_params<P>(m, name, what, t, preset, [](const P& p) { return Plant::validate(p); });
  cls.def_property_readonly_static(
      "state_dim", [](py::object) { return Plant::state_dim; }, "number of states");
  cls.def_property_readonly_static(
      "input_dim", [](py::object) { return Plant::input_dim; }, "number of inputs");
  cls.def_property_readonly_static(
      "output_dim", [](py::object) { return Plant::output_dim; }, "number of outputs");
  cls.def_property_readonly_static(
      "output_unit", [](py::object) { return Plant::output_unit; }, "unit of y");
  cls.def_property_readonly_static(
      "input_unit", [](py::object) { return Plant::input_unit; }, "unit of u");
  const std::string n = name;
  using X = typename Plant::State;
  using U = typename Plant::Input;
  cls.def(
      "derivative",
      [n](const P& p, py::handle x, py::handle u) {
        const std::string w = n + ".derivative()";
        return Plant(p).derivative(to_fixed_vec<Plant::state_dim>(x, w, "x"),
                                   to_fixed_vec<Plant::input_dim>(u, w, "u", true));
      },
      py::arg("x"), py::arg("u"), "dx/dt at state x and input u (a number: every input).");
  cls.def(
      "output",
      [n](const P& p, py::handle x) {
        return Plant(p).output(to_fixed_vec<Plant::state_dim>(x, n + ".output()", "x"));
      },
      py::arg("x"), "y = h(x) [output unit].");
  cls.def(
      "step_zoh",
      [n](const P& p, py::handle x, py::handle u, py::handle dt, py::handle sub) {
        const std::string w = n + ".step_zoh()";
        const double dt_s = to_positive_double(dt, w, "dt_s");
        const long long substeps = to_int(sub, w, "substeps");
        if (substeps < 1 || substeps > INT_MAX)
          value_error(w, "substeps",
                      "must be in 1.." + std::to_string(INT_MAX) + ", got " + std::to_string(substeps));
        return integrate_zoh(Plant(p), X(to_fixed_vec<Plant::state_dim>(x, w, "x")),
                             U(to_fixed_vec<Plant::input_dim>(u, w, "u", true)), dt_s, int(substeps));
      },
      py::arg("x"), py::arg("u"), py::arg("dt_s"), py::arg("substeps") = 4,
      "The state after dt_s with the input held (zero-order hold), substeps RK4 steps: the rig's "
      "integrator.");
  return cls;
}

// ---- simulate ---------------------------------------------------------------------------------------------

constexpr long long kDefaultMaxTraceBytes = 1LL << 30;  ///< simulate()'s default max_trace_bytes (1 GiB)
inline std::string mib(double bytes) { return fmt_number(bytes / double(1 << 20)) + " MiB"; }

/// The stop() of a simulate() (closed_loop.hpp): asked before each sample and each RK4 sub-step,
/// it reads the clock every `every`-th time and, every kPoll of run, takes the GIL (when released)
/// for PyErr_CheckSignals: Ctrl-C stops the run within milliseconds whatever a sample costs.
class SignalPoll {
 public:
  static constexpr std::chrono::milliseconds kPoll{20};
  /// every: asks between two clock reads (1 when each ask is already costly, e.g. a Python plant).
  SignalPoll(bool release_gil, unsigned every) : release_gil_(release_gil), every_(every) {}
  bool operator()() {
    if (++asks_ < every_) return false;
    asks_ = 0;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return false;
    next_ = now + kPoll;
    std::optional<py::gil_scoped_acquire> gil;
    if (release_gil_) gil.emplace();
    interrupted_ = PyErr_CheckSignals() != 0;
    return interrupted_;
  }
  /// True when a signal handler raised (its exception is set: throw py::error_already_set()).
  bool interrupted() const { return interrupted_; }

 private:
  bool release_gil_;
  unsigned every_, asks_ = 0;
  bool interrupted_ = false;
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now() + kPoll;
};

/// A plant's fault found during a run (e.g. a PythonPlant's non-finite state); run_simulate names
/// the sample time: "simulate(): <what> at t = <t> s: <detail>".
struct PlantFault : std::runtime_error {
  PlantFault(const std::string& what, const std::string& detail)
      : std::runtime_error(what), detail(detail) {}
  std::string detail;
};

/// One simulate(): the controller held (InUse), the trace's memory checked against max_trace_bytes
/// before it is allocated, and signals polled by elapsed time (SignalPoll), which stops the run
/// and raises (KeyboardInterrupt on Ctrl-C). release_gil: the plant is C++ (not Python callables).
template <typename Plant, typename C>
Trace<double> run_simulate(const Plant& plant, C& controller, const Scenario<double>& scenario,
                           const RigConfig<double>& rig, py::handle max_trace_bytes, bool release_gil) {
  const char* w = "simulate()";
  const long long limit = to_int(max_trace_bytes, w, "max_trace_bytes");
  if (limit < 0) value_error(w, "max_trace_bytes", "must be >= 0, got " + std::to_string(limit));
  const InUse<C> lease(controller, w);
  validate_run(plant, scenario, rig);
  TraceRecorder<Plant, C> recorder(plant, rig);
  const std::size_t bytes = recorder.bytes(scenario);
  if (bytes > std::size_t(limit))
    throw py::value_error(
        std::string(w) + ": the trace would take " + mib(double(bytes)) + " (" +
        std::to_string(recorder.rows(scenario)) + " samples), more than max_trace_bytes = " +
        mib(double(limit)) + "; pass a larger max_trace_bytes=, record fewer samples " +
        "(Rig(record_every=...)), or, for the metrics alone, use run_batch(specs) with specs " +
        "without 'keep_trace' (they keep no trace)");
  recorder.reserve(scenario);
  double t_s = 0;  // the end of the sample being integrated: where a PlantFault is found
  auto observe = [&](const LoopSample<Plant>& s, const C& c) {
    t_s = double(s.t_s + rig.Ts_s);
    recorder(s, c);
  };
  SignalPoll poll(release_gil, release_gil ? 16 : 1);  // a C++ sub-step takes nanoseconds
  try {
    std::optional<py::gil_scoped_release> released;
    if (release_gil) released.emplace();
    run_closed_loop(plant, controller, scenario, rig, observe, poll);
  } catch (const PlantFault& e) {
    throw py::value_error(std::string(w) + ": " + e.what() + " at t = " + fmt_number(t_s) + " s: " + e.detail);
  }
  if (poll.interrupted()) throw py::error_already_set();  // the signal handler's exception
  return recorder.take();
}

template <typename Plant, typename C>
void def_simulate(py::module_& m) {
  m.def(
      "simulate",
      [](const typename Plant::Params& plant, C& controller, const Scenario<double>& scenario,
         const RigConfig<double>& rig, py::handle max_trace_bytes) {
        return run_simulate(Plant(plant), controller, scenario, rig, max_trace_bytes, true);
      },
      py::arg("plant"), py::arg("controller"), py::arg("scenario"), py::arg("rig") = paper::rig<double>(),
      py::kw_only(), py::arg("max_trace_bytes") = kDefaultMaxTraceBytes,
      "Runs scenario on the rig in closed loop, wholly in C++, and returns the Trace. The plant is\n"
      "CoupledTank, DcMotorArm (a SISO controller) or QuadrupleTank (a Mimo* controller), or a PythonPlant.\n"
      "The controller runs from its current state (a new controller is fresh; call reset() to restart)\n"
      "and keeps its final state; while it runs, using it from another thread raises RuntimeError.\n"
      "max_trace_bytes: the largest trace [bytes] (default 1 GiB), checked before anything is recorded.\n"
      "Ctrl-C stops the run within a few milliseconds (also inside a long sample) and raises\n"
      "KeyboardInterrupt.");
}
/// simulate(plant, controller, ...) for Plant with each of the controllers Cs.
template <typename Plant, typename... Cs>
void def_simulates(py::module_& m) {
  (def_simulate<Plant, Cs>(m), ...);
}

}  // namespace nanfsmc::bindings
