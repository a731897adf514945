// SPDX-License-Identifier: BSD-3-Clause
// The FMI 2.0 co-simulation API over one SISO controller (fmu_config.hpp names it and its preset).
// A thin wrapper: fmi2DoStep is the controller's step(reference, measurement, h) with the
// communication step h as the sample time; parameters go through the controller's field table and
// its configure() checks; the FMU state is the controller's State (state_fields). Nothing here
// throws across the C boundary: every entry point catches and answers fmi2Error.
//
// States: fmi_common.hpp (configure() at ExitInitializationMode; Reset restores the preset). A
// call in the wrong state answers fmi2Error and logs why.
#include <cmath>
#include <cstdarg>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fmi_common.hpp"
#include "fmu_config.hpp"
#include "model.hpp"

namespace {
using namespace nanfsmc;
using namespace nanfsmc::fmu;
using C = config::Controller;
using T = Traits<C>;
using Params = typename C::Params;
using Channel = typename T::Channel;
const studies::FieldTable<typename Channel::Params>& fields() { return table<Channel>(); }

const std::vector<Variable>& vars() {
  static const std::vector<Variable> v = variables<C>(config::preset(), config::kOutputUnit, config::kCommandUnit);
  return v;
}

/// Everything an FMU state holds: the parameters, the controller (its State inside), the inputs,
/// the last outputs, the time and the mode.
struct Data {
  Mode mode = Mode::instantiated;
  Params params = config::preset();
  C controller{};
  double reference[T::channels] = {};
  double measurement[T::channels] = {};
  double command[T::channels] = {};
  StatusBits status = 0;
  double time = 0;
};

struct Instance : Logger {
  Data d;
  bool allowed(const char* fn, unsigned modes) const { return Logger::allowed(fn, modes, d.mode); }
};

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

// (Templates on the controller type, so that the branch of the other kind is discarded.)
/// The outputs after configure(): the held commands, no status bit.
template <typename Ctl>
void refresh(const Ctl& ctl, double* command, StatusBits& status) {
  if constexpr (Traits<Ctl>::mimo)
    for (int i = 0; i < T::channels; ++i) command[i] = double(ctl.last_command()(i));
  else
    command[0] = double(ctl.diagnostics().command);
  status = 0;
}
void refresh(Data& d) { refresh(d.controller, d.command, d.status); }

/// The pairing of a MIMO controller's parameters (0 for a SISO one).
template <typename P>
double pairing_of(const P& p, int c) {
  if constexpr (T::mimo)
    return double(p.pairing[std::size_t(c)]);
  else
    return (void)p, (void)c, 0.0;
}
template <typename P>
void set_pairing(P& p, int c, int x) {
  if constexpr (T::mimo)
    p.pairing[std::size_t(c)] = x;
  else
    (void)p, (void)c, (void)x;
}

/// One step on the inputs: the controller's step() with the communication step h as dt.
template <typename Ctl>
void step(Ctl& ctl, Data& d, double h) {
  if constexpr (Traits<Ctl>::mimo) {
    typename Ctl::Vector r, y;
    for (int c = 0; c < T::channels; ++c) {
      r(c) = d.reference[c];
      y(c) = d.measurement[c];
    }
    const auto res = ctl.step(r, y, h);
    for (int i = 0; i < T::channels; ++i) d.command[i] = double(res.command(i));
    d.status = StatusBits(res.status);
  } else {
    const auto res = ctl.step(d.reference[0], d.measurement[0], h);
    d.command[0] = double(res.command);
    d.status = StatusBits(res.status);
  }
}

/// u_hat, u_sd, delta_bar of the last accepted step (adaptive controllers only).
template <typename G>
double diagnostic(const G& g, Signal s) {
  if constexpr (std::is_same_v<G, ChannelDiagnostics<typename Channel::Scalar>>) {
    if (s == Signal::u_hat) return double(g.u_hat);
    if (s == Signal::u_sd) return double(g.u_sd);
    if (s == Signal::delta_bar) return double(g.delta_bar);
  }
  (void)g;
  (void)s;
  return 0;
}

double output_value(const Data& d, const Variable& v) {
  switch (v.signal) {
    case Signal::reference: return d.reference[v.channel];
    case Signal::measurement: return d.measurement[v.channel];
    case Signal::command: return d.command[v.channel];
    case Signal::status: return double(d.status);
    default: break;
  }
  return diagnostic(T::diagnostics(d.controller, v.channel), v.signal);
}

/// A parameter's value as a number (an Enumeration: its item number).
double parameter_value(const Params& p, const Variable& v) {
  if constexpr (T::mimo)
    if (v.signal == Signal::pairing) return pairing_of(p, v.channel);
  const auto& f = fields().fields()[std::size_t(v.field)];
  const studies::Value x = f.get(T::channel_params(p, v.channel), v.index < 0 ? 0 : v.index);
  if (f.kind == studies::FieldKind::choice) {
    for (std::size_t w = 0; w < f.words.size(); ++w)
      if (f.words[w] == x.word) return double(w + 1);
    return 0;
  }
  return x.number;
}

/// ConfigError's parameter as a field name ("startup.Q_inv" -> "startup_Q_inv").
bool names_field(const ConfigError& e, const std::string& field, int channel) {
  if (e.ok() || (e.channel >= 0 && e.channel != channel)) return false;
  std::string p = e.parameter;
  for (auto& c : p)
    if (c == '.') c = '_';
  return field == p || (field.size() > p.size() && field.compare(field.size() - p.size() - 1, std::string::npos, "_" + p) == 0);
}

/// Sets parameter v to x (a number; an Enumeration's item number). Refused (fmi2Error, nothing
/// changed) when the field's setter refuses it or configure()'s checks then name this parameter;
/// a combination of parameters is checked as a whole at fmi2ExitInitializationMode.
fmi2Status set_parameter(Instance& in, const Variable& v, double x, bool check = true) {
  if constexpr (T::mimo)
    if (v.signal == Signal::pairing) {  // a permutation: checked as a whole at initialization (a swap sets two)
      if (!(x == std::floor(x) && x >= 0 && x < T::channels))
        return in.error("nanfsmc: invalid parameter " + v.name + " = " + studies::Value(x).text() + ": must be a plant input 0.." +
                        std::to_string(T::channels - 1));
      set_pairing(in.d.params, v.channel, int(x));
      return fmi2OK;
    }
  const auto& f = fields().fields()[std::size_t(v.field)];
  studies::Value value(x);
  if (f.kind == studies::FieldKind::choice) {
    const double item = std::floor(x);
    if (!(item == x && item >= 1 && item <= double(f.words.size())))
      return in.error("nanfsmc: invalid parameter " + v.name + " = " + value.text() + ": must be an item 1.." + std::to_string(f.words.size()));
    value = studies::Value(f.words[std::size_t(item) - 1]);
  }
  Params p = in.d.params;
  const std::string key = v.index < 0 ? f.name : f.name + "[" + std::to_string(v.index) + "]";
  if (const std::string e = fields().set(T::channel_params(p, v.channel), key, value); !e.empty())
    return in.error(std::string("nanfsmc: ") + (T::mimo ? "channel[" + std::to_string(v.channel) + "]: " : "") + e);
  C probe;
  if (const ConfigError e = check ? probe.configure(p) : ConfigError{}; names_field(e, f.name, v.channel)) return in.error(e.message());
  in.d.params = p;
  return fmi2OK;
}

template <typename F>
fmi2Status guarded(fmi2Component c, F&& f) {
  return fmu::guarded<Instance>(c, std::forward<F>(f));
}

/// Looks vr up; fmi2Error (logged) when it is not a variable of `type`.
const Variable* lookup(Instance& in, fmi2ValueReference vr, Type type, const char* fn) {
  const auto& v = vars();
  if (vr >= v.size() || v[vr].type != type) {
    (void)in.error(std::string(fn) + ": no variable of this type has value reference " + std::to_string(vr));
    return nullptr;
  }
  return &v[vr];
}

template <typename Value>
fmi2Status get_values(fmi2Component c, const fmi2ValueReference vr[], size_t n, Value out[], Type type, const char* fn) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed(fn, kAfterInit)) return fmi2Error;
    if (n > 0 && (!vr || !out)) return in.error(std::string(fn) + ": null array");
    for (size_t k = 0; k < n; ++k) {
      const Variable* v = lookup(in, vr[k], type, fn);
      if (!v) return fmi2Error;
      const double x = v->causality == Causality::parameter ? parameter_value(in.d.params, *v) : output_value(in.d, *v);
      out[k] = Value(x);
    }
    return fmi2OK;
  });
}

template <typename Value>
fmi2Status set_values(fmi2Component c, const fmi2ValueReference vr[], size_t n, const Value in_values[], Type type, const char* fn) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed(fn, kBeforeRun | bit(Mode::step_complete))) return fmi2Error;
    if (n > 0 && (!vr || !in_values)) return in.error(std::string(fn) + ": null array");
    for (size_t k = 0; k < n; ++k) {
      const Variable* v = lookup(in, vr[k], type, fn);
      if (!v) return fmi2Error;
      const double x = double(in_values[k]);
      if (v->causality == Causality::output) return in.error(std::string(fn) + ": " + v->name + " is an output");
      if (v->causality == Causality::input) {
        (v->signal == Signal::reference ? in.d.reference : in.d.measurement)[v->channel] = x;  // checked by step()
        continue;
      }
      if (in.d.mode == Mode::step_complete)
        return in.error(std::string(fn) + ": parameter " + v->name + " is fixed: set it before fmi2ExitInitializationMode");
      if (const fmi2Status s = set_parameter(in, *v, x); s != fmi2OK) return s;
    }
    return fmi2OK;
  });
}

// Serialized FMU state: a header, then doubles: mode, time, status, inputs, commands, every
// parameter element (as get/set by the field table), then, when configured, every State element.
constexpr char kMagic[8] = {'n', 'a', 'n', 'f', 's', 'm', 'c', '1'};

std::vector<double> serialize(const Data& d) {
  std::vector<double> out{double(int(d.mode)), d.time, double(d.status)};
  for (int c = 0; c < T::channels; ++c) out.insert(out.end(), {d.reference[c], d.measurement[c], d.command[c]});
  for (const auto& v : vars())
    if (v.causality == Causality::parameter) out.push_back(parameter_value(d.params, v));
  if (d.mode != Mode::instantiated && d.mode != Mode::initialization) {
    auto s = d.controller.state();
    for (int c = 0; c < T::channels; ++c)
      for (const auto& f : studies::state_fields<Channel>().fields())
        for (int i = 0; i < f.size; ++i) out.push_back(f.get(T::channel_state(s, c), i).number);
  }
  return out;
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t, const fmi2String[]) {
  return guarded(c, [&](Instance& in) {
    in.logging = on != fmi2False;
    return fmi2OK;
  });
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String, const fmi2CallbackFunctions* functions,
                              fmi2Boolean, fmi2Boolean logging) {
  auto fail = [&](const std::string& why) -> fmi2Component {
    if (functions && functions->logger) functions->logger(functions->componentEnvironment, name ? name : "", fmi2Error, "logStatusError",
                                                          "%s", why.c_str());
    return nullptr;
  };
  if (!functions || !functions->logger) return nullptr;
  if (!name || !*name) return fail("fmi2Instantiate: the instance name is empty");
  if (type != fmi2CoSimulation) return fail("fmi2Instantiate: this FMU is for co-simulation only");
  if (!guid || std::strcmp(guid, config::kGuid) != 0)
    return fail(std::string("fmi2Instantiate: GUID ") + (guid ? guid : "(null)") + " is not this FMU's " + config::kGuid);
  try {
    auto in = std::make_unique<Instance>();
    in->name = name;
    in->cb = *functions;
    in->logging = logging != fmi2False;
    (void)vars();  // build the variable list now, not in a step
    return in.release();
  } catch (const std::exception& e) {
    return fail(std::string("fmi2Instantiate: ") + e.what());
  }
}

void fmi2FreeInstance(fmi2Component c) { delete as_instance(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start, fmi2Boolean, fmi2Real) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2SetupExperiment", bit(Mode::instantiated))) return fmi2Error;
    in.d.time = start;
    return fmi2OK;
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2EnterInitializationMode", bit(Mode::instantiated))) return fmi2Error;
    in.d.mode = Mode::initialization;
    return fmi2OK;
  });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2ExitInitializationMode", bit(Mode::initialization))) return fmi2Error;
    if (const ConfigError e = in.d.controller.configure(in.d.params)) return in.error(e.message());
    refresh(in.d);
    in.d.mode = Mode::step_complete;
    return fmi2OK;
  });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2Terminate", bit(Mode::step_complete))) return fmi2Error;
    in.d.mode = Mode::terminated;
    return fmi2OK;
  });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, [&](Instance& in) {
    in.d = Data{};
    return fmi2OK;
  });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  return get_values(c, vr, n, v, Type::real, "fmi2GetReal");
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
  // Integer and Enumeration variables share fmi2GetInteger.
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2GetInteger", kAfterInit)) return fmi2Error;
    if (n > 0 && (!vr || !v)) return in.error("fmi2GetInteger: null array");
    for (size_t k = 0; k < n; ++k) {
      const auto& all = vars();
      if (vr[k] >= all.size() || (all[vr[k]].type != Type::integer && all[vr[k]].type != Type::enumeration))
        return in.error("fmi2GetInteger: no Integer or Enumeration variable has value reference " + std::to_string(vr[k]));
      const Variable& x = all[vr[k]];
      v[k] = fmi2Integer(x.causality == Causality::parameter ? parameter_value(in.d.params, x) : output_value(in.d, x));
    }
    return fmi2OK;
  });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
  return get_values(c, vr, n, v, Type::boolean, "fmi2GetBoolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2String[]) {
  return guarded(c, [&](Instance& in) { return n == 0 ? fmi2OK : in.error("fmi2GetString: this FMU has no String variable"); });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
  return set_values(c, vr, n, v, Type::real, "fmi2SetReal");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
  return guarded(c, [&](Instance& in) {
    const auto& all = vars();
    for (size_t k = 0; k < n; ++k) {
      if (!vr || !v) return in.error("fmi2SetInteger: null array");
      const Type t = vr[k] < all.size() ? all[vr[k]].type : Type::real;
      const fmi2Status s = set_values(c, &vr[k], 1, &v[k], t == Type::enumeration ? Type::enumeration : Type::integer, "fmi2SetInteger");
      if (s != fmi2OK) return s;
    }
    return fmi2OK;
  });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
  return guarded(c, [&](Instance& in) {
    if (n > 0 && (!vr || !v)) return in.error("fmi2SetBoolean: null array");
    for (size_t k = 0; k < n; ++k) {
      const double x = v[k] != fmi2False ? 1.0 : 0.0;
      const fmi2Status s = set_values(c, &vr[k], 1, &x, Type::boolean, "fmi2SetBoolean");
      if (s != fmi2OK) return s;
    }
    return fmi2OK;
  });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t n, const fmi2String[]) {
  return guarded(c, [&](Instance& in) { return n == 0 ? fmi2OK : in.error("fmi2SetString: this FMU has no String variable"); });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2DoStep", bit(Mode::step_complete))) return fmi2Error;
    // A NaN / inf input or a bad h is the controller's to reject: held command, fault bit in status.
    step(in.d.controller, in.d, h);
    in.d.time = t + h;
    return fmi2OK;
  });
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2CancelStep: fmi2DoStep never runs asynchronously here"); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, [&](Instance& in) {
    if (!state) return in.error("fmi2GetFMUstate: null state pointer");
    if (*state)
      *static_cast<Data*>(*state) = in.d;
    else
      *state = new Data(in.d);
    return fmi2OK;
  });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, [&](Instance& in) {
    if (!state) return in.error("fmi2SetFMUstate: null state");
    in.d = *static_cast<const Data*>(state);
    return fmi2OK;
  });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, [&](Instance&) {
    if (state) {
      delete static_cast<Data*>(*state);
      *state = nullptr;
    }
    return fmi2OK;
  });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  return guarded(c, [&](Instance& in) {
    if (!state || !size) return in.error("fmi2SerializedFMUstateSize: null argument");
    *size = sizeof kMagic + sizeof(double) * serialize(*static_cast<const Data*>(state)).size();
    return fmi2OK;
  });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  return guarded(c, [&](Instance& in) {
    if (!state || !bytes) return in.error("fmi2SerializeFMUstate: null argument");
    const auto values = serialize(*static_cast<const Data*>(state));
    if (size != sizeof kMagic + sizeof(double) * values.size()) return in.error("fmi2SerializeFMUstate: wrong size");
    std::memcpy(bytes, kMagic, sizeof kMagic);
    std::memcpy(bytes + sizeof kMagic, values.data(), sizeof(double) * values.size());
    return fmi2OK;
  });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  return guarded(c, [&](Instance& in) {
    if (!bytes || !state) return in.error("fmi2DeSerializeFMUstate: null argument");
    if (size < sizeof kMagic + 3 * sizeof(double) || std::memcmp(bytes, kMagic, sizeof kMagic) != 0 ||
        (size - sizeof kMagic) % sizeof(double) != 0)
      return in.error("fmi2DeSerializeFMUstate: not a state of this FMU");
    std::vector<double> x((size - sizeof kMagic) / sizeof(double));
    std::memcpy(x.data(), bytes + sizeof kMagic, size - sizeof kMagic);
    std::size_t at = 0;
    auto next = [&]() -> double {
      if (at >= x.size()) throw std::runtime_error("fmi2DeSerializeFMUstate: state too short");
      return x[at++];
    };
    auto d = std::make_unique<Data>();
    const double mode = next();
    if (!(mode >= 0 && mode <= 3 && std::floor(mode) == mode)) return in.error("fmi2DeSerializeFMUstate: not a state of this FMU");
    d->mode = Mode(int(mode));
    d->time = next();
    const double status = next();
    if (!(status >= 0 && status <= 0xFFFF && std::floor(status) == status))
      return in.error("fmi2DeSerializeFMUstate: not a state of this FMU (status)");
    for (int ch = 0; ch < T::channels; ++ch) {
      d->reference[ch] = next();
      d->measurement[ch] = next();
      (void)next();  // the command: recomputed from the controller's state below
    }
    Instance scratch;  // parameters through the field table, then configure() checks them as a whole
    scratch.cb = in.cb;
    scratch.name = in.name;
    for (const auto& v : vars())
      if (v.causality == Causality::parameter && set_parameter(scratch, v, next(), false) != fmi2OK) return fmi2Error;
    d->params = scratch.d.params;
    if (d->mode != Mode::instantiated && d->mode != Mode::initialization) {
      if (const ConfigError e = d->controller.configure(d->params)) return in.error(e.message());
      typename C::State s = d->controller.state();
      for (int c = 0; c < T::channels; ++c)
        for (const auto& f : studies::state_fields<Channel>().fields())
          for (int i = 0; i < f.size; ++i)
            if (const std::string e = f.set(T::channel_state(s, c), i, studies::Value(next())); !e.empty())
              return in.error("fmi2DeSerializeFMUstate: state " + f.name + ": " + e);
      if (const ConfigError e = d->controller.set_state(s)) return in.error("fmi2DeSerializeFMUstate: " + e.message());
      refresh(*d);  // the held commands, from the restored state
      d->status = StatusBits(status);
    }
    if (at != x.size()) return in.error("fmi2DeSerializeFMUstate: not a state of this FMU (size)");
    if (*state) delete static_cast<Data*>(*state);
    *state = d.release();
    return fmi2OK;
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,
                                        const fmi2Real[], fmi2Real[]) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2GetDirectionalDerivative: not provided"); });
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2SetRealInputDerivatives: not provided"); });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2GetRealOutputDerivatives: not provided"); });
}
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2GetStatus: fmi2DoStep never returns fmi2Pending"); });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* v) {
  return guarded(c, [&](Instance& in) {
    if (k != fmi2LastSuccessfulTime || !v) return in.error("fmi2GetRealStatus: only fmi2LastSuccessfulTime");
    *v = in.d.time;
    return fmi2OK;
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2GetIntegerStatus: not provided"); });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean* v) {
  return guarded(c, [&](Instance& in) {
    if (k != fmi2Terminated || !v) return in.error("fmi2GetBooleanStatus: only fmi2Terminated");
    *v = fmi2False;
    return fmi2OK;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, [&](Instance& in) { return in.error("fmi2GetStringStatus: not provided"); });
}

}  // extern "C"
