// SPDX-License-Identifier: BSD-3-Clause
// The FMI 2.0 co-simulation API over one plant (plant_config.hpp names it): fmi2DoStep integrates
// x over the communication step h with u held, in `substeps` RK4 steps (sim/rk4.hpp, the rig's
// integrator), so that a controller FMU and a plant FMU make the rig's closed loop. The output y =
// h(x) has no direct feedthrough of u. Parameters: the plant's field table, x0, substeps, checked
// by Plant::validate at fmi2ExitInitializationMode. A non-finite u or a bad h is refused
// (fmi2Error, logged) and leaves the state untouched.
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fmi_common.hpp"
#include "fmu_config.hpp"
#include "nanfsmc/sim/rk4.hpp"
#include "plant_model.hpp"

namespace {
using namespace nanfsmc;
using namespace nanfsmc::fmu;
using P = config::Plant;

const std::vector<Variable>& vars() {
  static const std::vector<Variable> v = plant_variables<P>(config::preset());
  return v;
}
PlantSignal signal_of(const Variable& v) { return PlantSignal(int(v.signal)); }

struct Data {
  Mode mode = Mode::instantiated;
  typename P::Params params = config::preset();
  typename P::State x0 = P::State::Zero();
  int substeps = 1;
  typename P::State x = P::State::Zero();
  typename P::Input u = P::Input::Zero();
  double time = 0;
};

struct Instance : Logger {
  Data d;
  bool allowed(const char* fn, unsigned modes) const { return Logger::allowed(fn, modes, d.mode); }
};

template <typename F>
fmi2Status guarded(fmi2Component c, F&& f) {
  return fmu::guarded<Instance>(c, std::forward<F>(f));
}

double value_of(const Data& d, const Variable& v) {
  switch (signal_of(v)) {
    case PlantSignal::u: return d.u(v.index);
    case PlantSignal::y: return P(d.params).output(d.x)(v.index);
    case PlantSignal::x: return d.x(v.index);
    case PlantSignal::x0: return d.x0(v.index);
    case PlantSignal::substeps: return d.substeps;
    default: break;
  }
  return plant_table<P>().fields()[std::size_t(v.field)].get(d.params, 0).number;
}

fmi2Status set_value(Instance& in, const Variable& v, double x) {
  if (v.causality == Causality::output) return in.error(v.name + " is an output");
  if (v.causality == Causality::input) {
    in.d.u(v.index) = x;  // checked by fmi2DoStep
    return fmi2OK;
  }
  if (in.d.mode != Mode::instantiated && in.d.mode != Mode::initialization)
    return in.error("parameter " + v.name + " is fixed: set it before fmi2ExitInitializationMode");
  const std::string shown = v.name + " = " + studies::Value(x).text();
  switch (signal_of(v)) {
    case PlantSignal::x0:
      if (!std::isfinite(x)) return in.error("nanfsmc: invalid parameter " + shown + ": must be finite");
      in.d.x0(v.index) = x;
      return fmi2OK;
    case PlantSignal::substeps:
      if (!(x >= 1 && x <= 1e6 && std::floor(x) == x)) return in.error("nanfsmc: invalid parameter " + shown + ": must be in 1..1000000");
      in.d.substeps = int(x);
      return fmi2OK;
    default: break;
  }
  auto p = in.d.params;
  const auto& f = plant_table<P>().fields()[std::size_t(v.field)];
  if (const std::string e = plant_table<P>().set(p, f.name, studies::Value(x)); !e.empty()) return in.error("nanfsmc: " + e);
  if (const ConfigError e = P::validate(p); e && e.names(f.name.c_str())) return in.error(e.message());
  in.d.params = p;
  return fmi2OK;
}

template <typename Value>
fmi2Status get_values(fmi2Component c, const fmi2ValueReference vr[], size_t n, Value out[], Type type, const char* fn) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed(fn, kAfterInit)) return fmi2Error;
    if (n > 0 && (!vr || !out)) return in.error(std::string(fn) + ": null array");
    for (size_t k = 0; k < n; ++k) {
      if (vr[k] >= vars().size() || vars()[vr[k]].type != type)
        return in.error(std::string(fn) + ": no variable of this type has value reference " + std::to_string(vr[k]));
      out[k] = Value(value_of(in.d, vars()[vr[k]]));
    }
    return fmi2OK;
  });
}
template <typename Value>
fmi2Status set_values(fmi2Component c, const fmi2ValueReference vr[], size_t n, const Value values[], Type type, const char* fn) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed(fn, kBeforeRun | bit(Mode::step_complete))) return fmi2Error;
    if (n > 0 && (!vr || !values)) return in.error(std::string(fn) + ": null array");
    for (size_t k = 0; k < n; ++k) {
      if (vr[k] >= vars().size() || vars()[vr[k]].type != type)
        return in.error(std::string(fn) + ": no variable of this type has value reference " + std::to_string(vr[k]));
      if (const fmi2Status s = set_value(in, vars()[vr[k]], double(values[k])); s != fmi2OK) return s;
    }
    return fmi2OK;
  });
}
fmi2Status refuse(fmi2Component c, const char* what) {
  return guarded(c, [&](Instance& in) { return in.error(std::string(what) + ": not provided by this FMU"); });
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
  if (!functions || !functions->logger) return nullptr;
  auto fail = [&](const std::string& why) -> fmi2Component {
    functions->logger(functions->componentEnvironment, name ? name : "", fmi2Error, "logStatusError", "%s", why.c_str());
    return nullptr;
  };
  if (!name || !*name) return fail("fmi2Instantiate: the instance name is empty");
  if (type != fmi2CoSimulation) return fail("fmi2Instantiate: this FMU is for co-simulation only");
  if (!guid || std::string(guid) != config::kGuid)
    return fail(std::string("fmi2Instantiate: GUID ") + (guid ? guid : "(null)") + " is not this FMU's " + config::kGuid);
  try {
    auto in = std::make_unique<Instance>();
    in->name = name;
    in->cb = *functions;
    in->logging = logging != fmi2False;
    (void)vars();
    return in.release();
  } catch (const std::exception& e) {
    return fail(std::string("fmi2Instantiate: ") + e.what());
  }
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Instance*>(c); }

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
    in.d.x = in.d.x0;
    return fmi2OK;
  });
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2ExitInitializationMode", bit(Mode::initialization))) return fmi2Error;
    if (const ConfigError e = P::validate(in.d.params)) return in.error(e.message());
    in.d.x = in.d.x0;
    P(in.d.params).project(in.d.x);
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
  return get_values(c, vr, n, v, Type::integer, "fmi2GetInteger");
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
  return get_values(c, vr, n, v, Type::boolean, "fmi2GetBoolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2String[]) {
  return n == 0 ? fmi2OK : refuse(c, "fmi2GetString (no String variable)");
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
  return set_values(c, vr, n, v, Type::real, "fmi2SetReal");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
  return set_values(c, vr, n, v, Type::integer, "fmi2SetInteger");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
  return set_values(c, vr, n, v, Type::boolean, "fmi2SetBoolean");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t n, const fmi2String[]) {
  return n == 0 ? fmi2OK : refuse(c, "fmi2SetString (no String variable)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return guarded(c, [&](Instance& in) {
    if (!in.allowed("fmi2DoStep", bit(Mode::step_complete))) return fmi2Error;
    if (!(std::isfinite(h) && h > 0)) return in.error("fmi2DoStep: the communication step h = " + studies::Value(h).text() + " must be finite and > 0");
    for (int i = 0; i < P::input_dim; ++i)
      if (!std::isfinite(in.d.u(i))) return in.error("fmi2DoStep: the input u = " + studies::Value(double(in.d.u(i))).text() + " is not finite");
    const typename P::State x = integrate_zoh(P(in.d.params), in.d.x, in.d.u, h, in.d.substeps);
    if (!x.allFinite()) return in.error("fmi2DoStep: the state became non-finite; the step is discarded");
    in.d.x = x;
    in.d.time = t + h;
    return fmi2OK;
  });
}
fmi2Status fmi2CancelStep(fmi2Component c) { return refuse(c, "fmi2CancelStep"); }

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
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) { return refuse(c, "fmi2SerializedFMUstateSize"); }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) { return refuse(c, "fmi2SerializeFMUstate"); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) {
  return refuse(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,
                                        const fmi2Real[], fmi2Real[]) {
  return refuse(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]) {
  return refuse(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) {
  return refuse(c, "fmi2GetRealOutputDerivatives");
}
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) { return refuse(c, "fmi2GetStatus"); }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* v) {
  return guarded(c, [&](Instance& in) {
    if (k != fmi2LastSuccessfulTime || !v) return in.error("fmi2GetRealStatus: only fmi2LastSuccessfulTime");
    *v = in.d.time;
    return fmi2OK;
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) { return refuse(c, "fmi2GetIntegerStatus"); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind, fmi2Boolean*) { return refuse(c, "fmi2GetBooleanStatus"); }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) { return refuse(c, "fmi2GetStringStatus"); }

}  // extern "C"
