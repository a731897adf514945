// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What every FMU of fmu/ shares: the FMI 2.0 co-simulation states (Sec. 4.2.4), the logger of an
// instance, the check of the state a call is allowed in, and the catch-all at the C boundary.
#include <exception>
#include <string>

#include "fmi2Functions.h"

namespace nanfsmc::fmu {

/// instantiated -> (EnterInitializationMode) initialization -> (ExitInitializationMode)
/// step_complete -> (Terminate) terminated; Reset returns to instantiated.
enum class Mode { instantiated, initialization, step_complete, terminated };
inline const char* mode_name(Mode m) {
  switch (m) {
    case Mode::instantiated: return "instantiated";
    case Mode::initialization: return "initialization mode";
    case Mode::step_complete: return "step complete";
    default: return "terminated";
  }
}
constexpr unsigned bit(Mode m) { return 1u << unsigned(m); }
/// The states where fmi2Get* is allowed, and those before the run (fixed parameters).
constexpr unsigned kAfterInit = bit(Mode::initialization) | bit(Mode::step_complete) | bit(Mode::terminated);
constexpr unsigned kBeforeRun = bit(Mode::instantiated) | bit(Mode::initialization);

/// An instance's name, callbacks and logging switch.
struct Logger {
  std::string name;
  fmi2CallbackFunctions cb{};
  bool logging = false;

  void log(fmi2Status s, const char* category, const std::string& message) const {
    if (!cb.logger) return;
    if (s == fmi2OK && !logging) return;
    cb.logger(cb.componentEnvironment, name.c_str(), s, category, "%s", message.c_str());  // a printf format
  }
  fmi2Status error(const std::string& message) const {
    log(fmi2Error, "logStatusError", message);
    return fmi2Error;
  }
  /// False (and logged) unless `mode` is one of `modes` (bits of bit(Mode)).
  bool allowed(const char* fn, unsigned modes, Mode mode) const {
    if (modes & bit(mode)) return true;
    (void)error(std::string(fn) + " is not allowed in state '" + mode_name(mode) + "'");
    return false;
  }
};

/// Runs f(instance); an exception becomes fmi2Error with its text logged, never crosses into C.
template <typename Instance, typename F>
fmi2Status guarded(fmi2Component c, F&& f) {
  if (!c) return fmi2Error;
  auto& in = *static_cast<Instance*>(c);
  try {
    return f(in);
  } catch (const std::exception& e) {
    return in.error(std::string("nanfsmc: ") + e.what());
  } catch (...) {
    return in.error("nanfsmc: unknown exception");
  }
}

}  // namespace nanfsmc::fmu
