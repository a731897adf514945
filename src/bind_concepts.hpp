#pragma once
// One binding template per concept, so that binding a class is a few lines (bind_*.cpp):
//   bind_controller<C>       a SISO controller (AdaptiveNeuralSmc of any gain policy, Pid)
//   bind_mimo_controller<C>  a MimoController of any channel
//   bind_plant<Plant>        a plant, bound as its Params (plants are values: Params -> Plant)
//   def_simulate<Plant, C>   simulate(plant, controller, scenario, rig) for one pair that fits
// Every controller: keyword arguments from its field table, `params`, repr with the parameters,
// step -> (command, Status), reset, state() / set_state() (dicts of NumPy arrays and numbers),
// the functional step next(state, ...) -> (command, status, state'), copy, deepcopy and pickle.
#include <nanfsmc/core/adaptive_neural_smc.hpp>
#include <nanfsmc/core/mimo_controller.hpp>
#include <nanfsmc/core/pid.hpp>
#include <nanfsmc/presets/paper.hpp>
#include <nanfsmc/presets/paper_benchmarks.hpp>
#include <nanfsmc/sim/closed_loop.hpp>

#include <unordered_set>

#include "bindings.hpp"

namespace nanfsmc::bindings {

// ---- the in-use lock: a controller a simulate() runs is not touched meanwhile ----------------------

/// The controllers simulate() is running, by address (read and written with the GIL held only).
inline std::unordered_set<const void*>& controllers_in_use() {
  static auto* s = new std::unordered_set<const void*>();  // lives as long as the interpreter
  return *s;
}
/// RuntimeError when a simulate() on another thread runs controller c.
inline void check_idle(const void* c, const std::string& where) {
  if (controllers_in_use().count(c))
    throw std::runtime_error(where +
                             ": the controller is in use by another simulate() (another thread); "
                             "give each thread its own controller (copy.copy(controller))");
}
/// c itself, after check_idle.
template <typename C>
C& idle(C& c, const std::string& where) {
  check_idle(&c, where);
  return c;
}
/// Holds a controller for one simulate() (made and destroyed with the GIL held).
class InUse {
 public:
  InUse(const void* c, const std::string& where) : c_(c) {
    check_idle(c, where);
    controllers_in_use().insert(c);
  }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;
  ~InUse() { controllers_in_use().erase(c_); }

 private:
  const void* c_;
};

/// nanfsmc.Status (an enum.IntFlag declared from the C++ enum in bind_controllers.cpp).
py::object status_of(Status s);

// ---- state <-> dict: a field table per State (the keys of state()) ----------------------------------

/// The fields of a SISO controller's State: w and the start-up clock (adaptive) or the integral
/// (PID), and what every one has: the derivative filter, the last command, the guard's memory.
template <typename C>
const st::FieldTable<typename C::State>& state_fields() {
  using S = typename C::State;
  constexpr bool adaptive = detail::weight_count<C>::value > 0;
  static const st::FieldTable<S> table = [] {
    st::FieldTable<S> t("state");
    if constexpr (adaptive)
      t.array(
          "w", "RBF weights", C::Neurons, [](S & s) -> auto& { return s.w; });
    else
      t.real(
          "integral", "int e2 dt", [](S & s) -> auto& { return s.integral; });
    t.real(
         "derivative_x_prev", "filter input", [](S & s) -> auto& { return s.derivative.x_prev; })
        .real(
            "derivative_d", "filtered derivative", [](S & s) -> auto& { return s.derivative.d; })
        .flag(
            "derivative_primed", "filter started", [](S & s) -> auto& { return s.derivative.primed; });
    if constexpr (adaptive)
      t.real(
           "elapsed_s", "start-up clock", [](S & s) -> auto& { return s.elapsed_s; })
          .real(
              "elapsed_carry", "its rounding carry", [](S & s) -> auto& { return s.elapsed_carry; });
    t.real(
         "u_last", "last command", [](S & s) -> auto& { return s.u_last; })
        .real(
            "guard_y_accepted", "last accepted y", [](S & s) -> auto& { return s.guard.y_accepted; })
        .real(
            "guard_since_accepted_s", "time since", [](S & s) -> auto& { return s.guard.since_accepted_s; })
        .real(
            "guard_held_s", "hold length", [](S & s) -> auto& { return s.guard.held_s; })
        .real(
            "guard_last_dt_s", "last dt", [](S & s) -> auto& { return s.guard.last_dt_s; })
        .flag(
            "guard_primed", "y accepted once", [](S & s) -> auto& { return s.guard.primed; });
    return t;
  }();
  return table;
}

/// A dict that holds exactly the fields of t (for a state: every key, no other).
template <typename P>
P from_exact_dict(const st::FieldTable<P>& t, py::handle h, const std::string& where) {
  if (!py::isinstance<py::dict>(h)) type_error(where, "state", "a dict (as state() returns)", h);
  const auto d = py::reinterpret_borrow<py::dict>(h);
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    if (!t.find(key)) value_error(where, "state", "has an unknown key '" + key + "'");
  }
  P p{};
  for (const auto& f : t.fields()) {
    if (!d.contains(f.name)) value_error(where, "state", "lacks '" + f.name + "'");
    set_field(f, p, d[py::str(f.name)], where);
  }
  return p;
}

template <typename C>
py::dict state_dict(const typename C::State& s) {
  if constexpr (detail::is_mimo<C>::value) {
    py::list l;
    for (const auto& c : s.channel) l.append(to_dict(state_fields<typename C::Channel>(), c));
    py::dict d;
    d["channel"] = l;
    return d;
  } else {
    return to_dict(state_fields<C>(), s);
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
    const auto l = py::reinterpret_borrow<py::sequence>(d["channel"]);
    for (std::size_t k = 0; k < n; ++k)
      s.channel[k] = from_exact_dict(state_fields<typename C::Channel>(), l[k], where);
  } else {
    s = from_exact_dict(state_fields<C>(), h, where);
  }
  if (const ConfigError e = c.validate_state(s))
    throw py::value_error(where + ": invalid state '" + config_name(e) + "' = " + fmt_number(e.value) + ": " +
                          e.requirement);
  return s;
}

// ---- what every controller has ---------------------------------------------------------------------

/// A reference or measurement as C takes it: a number (SISO) or one per channel (MIMO).
template <typename C>
auto to_signal(py::handle h, const std::string& where, const char* arg) {
  if constexpr (detail::is_mimo<C>::value)
    return to_fixed_vec<C::channels>(h, where, arg);
  else
    return to_double(h, where, arg);
}
/// A command as Python sees it: a float (SISO) or an array per plant input (MIMO).
template <typename T>
auto command_py(const T& u) {
  if constexpr (std::is_arithmetic_v<T>)
    return double(u);
  else
    return to_numpy(u);
}

/// C(**kwargs) through make(dict of keywords) -> Params, `params` through to_d(Params) -> dict, step,
/// the functional step next, last_command, state() / set_state(), reset, copy, deepcopy and pickle.
template <typename C, typename Make, typename ToDict>
void add_controller_interface(py::class_<C>& cls, const std::string& name, Make make, ToDict to_d,
                              const char* step_doc) {
  cls.def(py::init([make](py::kwargs k) {
    py::dict d(k);
    return C(make(d));
  }));
  cls.def_property_readonly(
      "params", [to_d](const C& c) { return to_d(c.params()); },
      "Every keyword argument and its value (type(c)(**c.params) is an equal, fresh controller).");
  cls.def(
      "step",
      [name](C& c, py::handle yd, py::handle y, py::handle dt) {
        const std::string w = name + ".step()";
        const auto r = idle(c, w).step(to_signal<C>(yd, w, "reference"), to_signal<C>(y, w, "measurement"),
                                       to_double(dt, w, "dt_s"));
        if constexpr (detail::is_mimo<C>::value) {
          py::tuple channels(C::channels);
          for (std::size_t k = 0; k < channels.size(); ++k) channels[k] = status_of(r.channel_status[k]);
          return py::make_tuple(command_py(r.command), status_of(r.status), channels);
        } else {
          return py::make_tuple(command_py(r.command), status_of(r.status));
        }
      },
      py::arg("reference"), py::arg("measurement"), py::arg("dt_s"), step_doc);
  cls.def(
      "next",
      [name](const C& c, py::handle s, py::handle yd, py::handle y, py::handle dt) {
        const std::string w = name + ".next()";
        const auto tr = c.next(state_from(c, s, w), to_signal<C>(yd, w, "reference"),
                               to_signal<C>(y, w, "measurement"), to_double(dt, w, "dt_s"));
        return py::make_tuple(command_py(tr.result.command), status_of(tr.result.status),
                              state_dict<C>(tr.state));
      },
      py::arg("state"), py::arg("reference"), py::arg("measurement"), py::arg("dt_s"),
      "The functional step: (command, status, next_state) from `state`, as step() would give from it;\n"
      "this controller is not changed.");
  cls.def_property_readonly(
      "last_command", [name](const C& c) { return command_py(idle(c, name).last_command()); },
      "the last command [input unit] (MIMO: per plant input)");
  cls.def(
      "state", [name](const C& c) { return state_dict<C>(idle(c, name + ".state()").state()); },
      "The whole internal state as a dict of NumPy arrays and numbers (a copy; see the C++ State).");
  cls.def(
      "set_state",
      [name](C& c, py::handle s) {
        (void)idle(c, name + ".set_state()").set_state(state_from(c, s, name + ".set_state()"));
      },
      py::arg("state"),
      "Restores a state() (validated: keys, shapes, finite values, u_last within the limits).");
  cls.def(
      "reset", [name](C& c) { idle(c, name + ".reset()").reset(); },
      "Restart from the initial state (weights 0, filters and start-up clock restarted).");
  cls.def("__copy__", [name](const C& c) { return C(idle(c, name + ".__copy__()")); });
  cls.def(
      "__deepcopy__", [name](const C& c, py::dict) { return C(idle(c, name + ".__deepcopy__()")); },
      py::arg("memo"));
  cls.def(py::pickle(
      [to_d, name](const C& c) {
        return py::make_tuple(to_d(c.params()), state_dict<C>(idle(c, name + ".__getstate__()").state()));
      },
      [make, name](const py::tuple& t) {
        if (t.size() != 2) throw py::value_error(name + ".__setstate__(): expected (params, state)");
        py::dict d = t[0].cast<py::dict>();
        C c(make(d));
        (void)c.set_state(state_from(c, t[1], name + ".__setstate__()"));
        return c;
      }));
}

/// A SISO controller C configured by keyword arguments over preset(kwargs) (which may take
/// keywords of its own, e.g. Pid's `case`), checked by its field table `t`.
template <typename C, typename Preset>
py::class_<C> bind_controller(py::module_& m, const char* name, const std::string& what,
                              const st::FieldTable<typename C::Params>& t, Preset preset,
                              py::list extra_sig = py::list()) {
  using P = typename C::Params;
  py::dict none;
  const P defaults = preset(none);
  const std::string owner = name;
  const std::string doc =
      what + "\n\nKeyword arguments (defaults: the paper preset):\n" + kwargs_doc(t, defaults);
  py::class_<C> cls(m, name, doc.c_str());
  auto make = [&t, preset, owner](py::dict k) {
    P p = preset(k);  // takes its own keywords out of k
    p = parse_kwargs(t, p, k, owner);
    check(C::validate(p), owner);
    return p;
  };
  add_controller_interface(
      cls, owner, make, [&t](const P& p) { return to_dict(t, p); },
      "One control step: reference y_d and measurement y [output unit], time since the last\n"
      "step [s]. Returns (command, status): the command [input unit] and a nanfsmc.Status. A\n"
      "non-finite input or dt_s <= 0 leaves the state untouched and returns the last command\n"
      "with a fault bit set.");
  set_signature(cls, t, defaults, extra_sig);
  cls.def("__repr__", [&t, owner](const C& c) { return params_repr(t, c.params(), owner); });
  cls.def_property_readonly(
      "diagnostics", [owner](const C& c) { return idle(c, owner).diagnostics(); },
      "What the last step computed: Diagnostics (NANFSMC, ANSMC) or PidDiagnostics (PID).");
  return cls;
}

/// What an adaptive controller has besides: weights, the start-up clock, the network and the gain.
template <typename C>
void add_adaptive_interface(py::class_<C>& cls) {
  cls.def_property_readonly(
      "weights", [](const C& c) { return to_numpy(idle(c, "weights").weights()); },
      "RBF output weights w (a copy).");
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
        x(0) = e_bar;
        x(1) = e_bar_dot;
        return to_numpy(c.network().activations(x));
      },
      py::arg("e_bar"), py::arg("e_bar_dot"), "RBF activations h(x), Eq. (8), at normalized inputs.");
  cls.def(
      "delta_bar_of",
      [](const C& c, py::handle e2) {
        return map_real(e2, "delta_bar_of()", "e2", [&c](double e) { return c.gain_policy().delta_bar(e); });
      },
      py::arg("e2"),
      "delta_bar [input unit] the gain policy gives for the tracking error e2 after the start-up.");
}

// ---- MIMO controllers --------------------------------------------------------------------------------

template <int N>
py::tuple int_tuple(const std::array<int, N>& a) {
  py::tuple t(N);
  for (int i = 0; i < N; ++i) t[std::size_t(i)] = a[std::size_t(i)];
  return t;
}

/// A MimoController C: `channel` (a list of one keyword dict per channel, or one dict for every
/// channel), `pairing` (the plant input of each channel) and, with cross inputs, `cross`, over
/// preset(kwargs) (which may take keywords of its own, e.g. `setting`).
template <typename C, typename Preset>
py::class_<C> bind_mimo_controller(py::module_& m, const char* name, const std::string& what,
                                   const st::FieldTable<typename C::ChannelParams>& t, Preset preset) {
  using P = typename C::Params;
  constexpr int N = C::channels;
  const std::string owner = name;
  auto make = [&t, preset, owner](py::dict k) {
    P p = preset(k);
    for (const auto& item : k) {
      const std::string key = py::str(item.first);
      const std::string w = owner + "()";
      if (key == "channel") {
        const bool one = py::isinstance<py::dict>(item.second);
        if (!one && (!py::isinstance<py::sequence>(item.second) || py::len(item.second) != std::size_t(N)))
          type_error(w, "channel",
                     "a dict of channel keywords or a list of " + std::to_string(N) + " of them",
                     item.second);
        for (int c = 0; c < N; ++c) {
          py::object d = one ? py::reinterpret_borrow<py::object>(item.second)
                             : py::reinterpret_borrow<py::sequence>(item.second)[std::size_t(c)];
          if (!py::isinstance<py::dict>(d)) type_error(w, "channel[" + std::to_string(c) + "]", "a dict", d);
          p.channel[std::size_t(c)] = parse_kwargs(t, p.channel[std::size_t(c)], d.cast<py::dict>(),
                                                   owner + ".channel[" + std::to_string(c) + "]");
        }
      } else if (key == "pairing") {
        const auto v = to_vector(item.second, w, "pairing", N);
        for (int c = 0; c < N; ++c) p.pairing[std::size_t(c)] = int(v[std::size_t(c)]);
      } else if (key == "cross" && C::ExtraInputs > 0) {
        const auto a = to_real_array(item.second, w, "cross");
        if (a.ndim() != 2 || a.shape(0) != N || a.shape(1) != C::ExtraInputs)
          value_error(w, "cross",
                      "must have shape (" + std::to_string(N) + ", " + std::to_string(C::ExtraInputs) +
                          "), got " + shape_str(a));
        for (int c = 0; c < N; ++c)
          for (int j = 0; j < C::ExtraInputs; ++j) p.cross[std::size_t(c)][std::size_t(j)] = int(a.at(c, j));
      } else {
        throw py::type_error(w + " got an unexpected keyword argument '" + key +
                             "' (valid: channel, pairing" + (C::ExtraInputs > 0 ? ", cross" : "") +
                             ", setting)");
      }
    }
    check(C::validate(p), owner);
    return p;
  };
  auto to_d = [&t](const P& p) {
    py::list ch;
    for (const auto& c : p.channel) ch.append(to_dict(t, c));
    py::dict d;
    d["channel"] = ch;
    d["pairing"] = int_tuple<N>(p.pairing);
    if constexpr (C::ExtraInputs > 0) {
      py::list x;
      for (const auto& row : p.cross) x.append(int_tuple<C::CrossSlots>(row));
      d["cross"] = x;
    }
    return d;
  };
  py::class_<C> cls(m, name,
                    (what + "\n\nKeywords: channel (a dict of channel keywords, or one per channel:\n" +
                     kwargs_doc(t,
                                [&] {
                                  py::dict none;
                                  return preset(none);
                                }()
                                    .channel[0]) +
                     "), pairing (plant input per channel)" +
                     (C::ExtraInputs > 0 ? ", cross (the channels whose e_bar feed each RBF)" : "") + ".")
                        .c_str());
  add_controller_interface(
      cls, owner, make, to_d,
      "One step: references and measurements per channel (N,), dt [s]. Returns (command per\n"
      "plant input (N,), Status, per-channel Status). Atomic: a fault on any channel leaves\n"
      "every channel untouched.");
  cls.def("__repr__", [&t, owner](const C& c) {
    std::string s = owner + "(pairing=" + repr_str(int_tuple<N>(c.params().pairing)) + ", channel=[";
    for (int k = 0; k < N; ++k)
      s += (k ? ", " : "") + params_repr(t, c.params().channel[std::size_t(k)], "dict");
    return s + "])";
  });
  cls.def_property_readonly_static(
      "channels", [](py::object) { return N; }, "number of channels");
  cls.def(
      "diagnostics",
      [](const C& c, int k) {
        if (k < 0 || k >= N) throw py::index_error("diagnostics(): channel out of range");
        return idle(c, "diagnostics()").diagnostics(k);
      },
      py::arg("channel"), "What the last step computed on channel `channel`.");
  if constexpr (detail::weight_count<C>::value > 0)
    cls.def(
        "weights",
        [](const C& c, int k) {
          if (k < 0 || k >= N) throw py::index_error("weights(): channel out of range");
          return to_numpy(idle(c, "weights()").weights(k));
        },
        py::arg("channel"), "RBF weights of channel `channel` (a copy).");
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
  cls.def(
      "derivative",
      [n](const P& p, py::handle x, py::handle u) {
        const std::string w = n + ".derivative()";
        return to_numpy(Plant(p).derivative(to_fixed_vec<Plant::state_dim>(x, w, "x"),
                                            to_fixed_vec<Plant::input_dim>(u, w, "u", true)));
      },
      py::arg("x"), py::arg("u"), "dx/dt at state x and input u (a number: every input).");
  cls.def(
      "output",
      [n](const P& p, py::handle x) {
        return to_numpy(Plant(p).output(to_fixed_vec<Plant::state_dim>(x, n + ".output()", "x")));
      },
      py::arg("x"), "y = h(x) [output unit].");
  cls.def(
      "step_zoh",
      [n](const P& p, py::handle x, py::handle u, double dt_s, int substeps) {
        const std::string w = n + ".step_zoh()";
        if (!(dt_s > 0) || substeps < 1) value_error(w, "dt_s", "must be > 0 with substeps >= 1");
        return to_numpy(integrate_zoh(
            Plant(p), typename Plant::State(to_fixed_vec<Plant::state_dim>(x, w, "x")),
            typename Plant::Input(to_fixed_vec<Plant::input_dim>(u, w, "u", true)), dt_s, substeps));
      },
      py::arg("x"), py::arg("u"), py::arg("dt_s"), py::arg("substeps") = 4,
      "The state after dt_s with the input held (zero-order hold), substeps RK4 steps: the rig's "
      "integrator.");
  return cls;
}

// ---- simulate ---------------------------------------------------------------------------------------------

constexpr long long kDefaultMaxTraceBytes = 1LL << 30;  ///< simulate()'s default max_trace_bytes (1 GiB)
constexpr long kSignalEvery = 2048;  ///< samples between two checks for Ctrl-C (a few ms of run)

inline std::string mib(double bytes) { return fmt_number(bytes / double(1 << 20)) + " MiB"; }

/// One simulate(): the controller held (InUse), the trace's memory checked against max_trace_bytes
/// before it is allocated, and every kSignalEvery samples a check for signals, which stops the run
/// and raises (KeyboardInterrupt on Ctrl-C). release_gil: the plant is C++ (not Python callables).
template <typename Plant, typename C>
Trace<double> run_simulate(const Plant& plant, C& controller, const Scenario<double>& scenario,
                           const RigConfig<double>& rig, py::handle max_trace_bytes, bool release_gil) {
  const char* w = "simulate()";
  const long long limit = to_int(max_trace_bytes, w, "max_trace_bytes");
  if (limit < 0) value_error(w, "max_trace_bytes", "must be >= 0, got " + std::to_string(limit));
  const InUse lease(&controller, w);
  validate_run(plant, scenario, rig);
  TraceRecorder<Plant, C> recorder(plant, rig);
  const std::size_t bytes = recorder.bytes(scenario);
  if (bytes > std::size_t(limit))
    throw py::value_error(
        std::string(w) + ": the trace would take " + mib(double(bytes)) + " (" +
        std::to_string(recorder.rows(scenario)) + " samples), more than max_trace_bytes = " +
        mib(double(limit)) + "; pass a larger max_trace_bytes=, record fewer samples " +
        "(Rig(record_every=...)), or use run_batch() with keep_trace=False for metrics alone");
  recorder.reserve(scenario);
  bool interrupted = false;
  auto observe = [&](const LoopSample<Plant>& s, const C& c) {
    recorder(s, c);
    if (s.k % kSignalEvery != kSignalEvery - 1) return true;
    if (release_gil) {
      py::gil_scoped_acquire gil;
      interrupted = PyErr_CheckSignals() != 0;
    } else {
      interrupted = PyErr_CheckSignals() != 0;
    }
    return !interrupted;
  };
  if (release_gil) {
    py::gil_scoped_release release;
    run_closed_loop(plant, controller, scenario, rig, observe);
  } else {
    run_closed_loop(plant, controller, scenario, rig, observe);
  }
  if (interrupted) throw py::error_already_set();  // the signal handler's exception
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
      "Ctrl-C stops the run within a few milliseconds and raises KeyboardInterrupt.");
}
/// simulate(plant, controller, ...) for Plant with each of the controllers Cs.
template <typename Plant, typename... Cs>
void def_simulates(py::module_& m) {
  (def_simulate<Plant, Cs>(m), ...);
}

}  // namespace nanfsmc::bindings
