// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The variables of a controller FMU, derived from the controller's field table (studies/params.hpp,
// the table that gives Python its keywords): every field element is one FMI parameter with its
// name, description, unit and start value (the preset); a choice is an Enumeration, a flag a
// Boolean; a real one has its field's admissible interval as min / max (its finite ends) and in
// its description (an open end too). Around them, per channel: the inputs `reference`,
// `measurement` and the outputs `command`, `status` and, for the adaptive controllers, the
// diagnostics u_hat (Eq. 6), u_sd (Eq. 28) and delta_bar. The same list serves
// modelDescription.xml (describe.cpp) and the FMI calls (fmu.cpp): the value reference of a
// variable is its index in the list.
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "nanfsmc/core/pid.hpp"
#include "nanfsmc/studies/params.hpp"

namespace nanfsmc::fmu {

/// The FMI type of a variable.
enum class Type { real, integer, boolean, enumeration };
/// The FMI causality of a variable.
enum class Causality { parameter, input, output, independent };
/// What an input or output carries.
enum class Signal { none, reference, measurement, command, status, u_hat, u_sd, delta_bar, pairing };

/// One model variable.
struct Variable {
  std::string name;
  std::string description;
  std::string unit;  ///< "" when the field names none
  Type type = Type::real;
  Causality causality = Causality::parameter;
  double start = 0;  ///< parameters (the preset) and inputs; an Enumeration's item number (1-based)
  int field = -1;    ///< parameters: the entry of the channel's field table (-1: the pairing)
  int index = -1;    ///< parameters: the element of an array field (-1: a scalar)
  Signal signal = Signal::none;
  int channel = 0;   ///< the channel (a command: the plant input)
  double min = std::numeric_limits<double>::quiet_NaN();  ///< declared range (NaN: none declared)
  double max = std::numeric_limits<double>::quiet_NaN();
};

/// The field table and the channel count of a controller type C: a SISO controller (its own
/// channel) or a MimoController (channels of one SISO type, Params::channel[c], the pairing).
template <typename C, typename = void>
struct Traits {
  using Controller = C;
  using Channel = C;
  using Params = typename C::Params;
  static constexpr bool mimo = false;
  static constexpr int channels = 1;
  static typename Channel::Params& channel_params(Params& p, int) { return p; }
  static const typename Channel::Params& channel_params(const Params& p, int) { return p; }
  static typename Channel::State& channel_state(typename C::State& s, int) { return s; }
  static const auto& diagnostics(const C& c, int) { return c.diagnostics(); }
};
template <typename C>
struct Traits<C, std::void_t<typename C::Channel, decltype(C::channels)>> {
  using Controller = C;
  using Channel = typename C::Channel;
  using Params = typename C::Params;
  static constexpr bool mimo = true;
  static constexpr int channels = C::channels;
  static typename Channel::Params& channel_params(Params& p, int c) { return p.channel[std::size_t(c)]; }
  static const typename Channel::Params& channel_params(const Params& p, int c) { return p.channel[std::size_t(c)]; }
  static typename Channel::State& channel_state(typename C::State& s, int c) { return s.channel[std::size_t(c)]; }
  static const auto& diagnostics(const C& ctrl, int c) { return ctrl.diagnostics(c); }
};
/// True for NANFSMC / ANSMC channels (diagnostics u_hat, u_sd, delta_bar), false for PID.
template <typename Channel>
constexpr bool is_adaptive = !std::is_same_v<Channel, Pid<typename Channel::Scalar>>;
/// The field table of a channel type (studies/params.hpp).
template <typename Channel>
const studies::FieldTable<typename Channel::Params>& table() {
  if constexpr (is_adaptive<Channel>)
    return studies::adaptive_fields<Channel>();
  else
    return studies::pid_fields();
}

namespace detail {
inline void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}
/// The unit of a field: the first "[...]" of its doc, the plant's units put in for "output unit"
/// and "command unit" (input unit); "" when it names none or a normalized quantity.
inline std::string unit_of(const std::string& doc, const std::string& output_unit, const std::string& command_unit) {
  const auto open = doc.find('['), close = doc.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return {};
  std::string u = doc.substr(open + 1, close - open - 1);
  if (u.find("normalized") != std::string::npos || u.find(',') != std::string::npos) return {};  // no unit: a range, [-1, 1]
  replace_all(u, "output unit", output_unit);
  replace_all(u, "command unit", command_unit);
  return u;
}
/// A parameter's description: the field's doc and its admissible interval, which FMI's closed
/// min / max cannot say whole (an open end, "(0, inf)": 0 itself is refused).
inline std::string described(const std::string& doc, const studies::Bounds& b) {
  if (!b.declared) return doc;
  return doc + "; range " + b.text();
}
/// min / max of a parameter from its field's interval (a finite end only).
inline void set_range(Variable& v, const studies::Bounds& b) {
  if (!b.declared) return;
  if (std::isfinite(b.lo)) v.min = b.lo;
  if (std::isfinite(b.hi)) v.max = b.hi;
}
}  // namespace detail

/// The model's variables: inputs, outputs, then one parameter per field element of `preset` (a
/// MIMO controller: per channel, "channel[c].name", then the pairing).
template <typename C>
std::vector<Variable> variables(const typename C::Params& preset, const std::string& output_unit, const std::string& command_unit) {
  using T = Traits<C>;
  constexpr bool adaptive = is_adaptive<typename T::Channel>;
  std::vector<Variable> v;
  auto at = [](const char* name, int c) { return T::mimo ? std::string(name) + "[" + std::to_string(c) + "]" : std::string(name); };
  for (int c = 0; c < T::channels; ++c) {
    v.push_back({at("reference", c), "reference y_d [" + output_unit + "]", output_unit, Type::real, Causality::input, 0, -1, -1,
                 Signal::reference, c});
    v.push_back({at("measurement", c), "measurement y [" + output_unit + "]", output_unit, Type::real, Causality::input, 0, -1, -1,
                 Signal::measurement, c});
  }
  for (int c = 0; c < T::channels; ++c)
    v.push_back({at("command", c),
                 std::string("command u after the limits, Eq. (13)") + (T::mimo ? ", per plant input (after the pairing)" : "") + " [" +
                     command_unit + "]",
                 command_unit, Type::real, Causality::output, 0, -1, -1, Signal::command, c});
  if constexpr (adaptive)
    for (int c = 0; c < T::channels; ++c) {
      const std::string d = at("diagnostics", c) + ".";
      v.push_back({d + "u_hat", "RBF output u_hat, Eq. (6) [" + command_unit + "]", command_unit, Type::real, Causality::output, 0, -1, -1,
                   Signal::u_hat, c});
      v.push_back({d + "u_sd", "sliding-mode term u_sd, Eq. (28) [" + command_unit + "]", command_unit, Type::real, Causality::output, 0, -1,
                   -1, Signal::u_sd, c});
      v.push_back({d + "delta_bar", "robustness gain delta_bar in use [" + command_unit + "]", command_unit, Type::real, Causality::output,
                   0, -1, -1, Signal::delta_bar, c});
    }
  v.push_back({"status",
               std::string("Status bits of the step (nanfsmc::Status") + (T::mimo ? ", OR of the channels" : "") +
                   "; a fault bit: the sample was rejected, the command held)",
               "", Type::integer, Causality::output, 0, -1, -1, Signal::status, 0});
  const auto& fields = table<typename T::Channel>().fields();
  for (int c = 0; c < T::channels; ++c) {
    const auto& cp = T::channel_params(preset, c);
    const std::string prefix = T::mimo ? "channel[" + std::to_string(c) + "]." : "";
    for (int f = 0; f < int(fields.size()); ++f) {
      const auto& fd = fields[std::size_t(f)];
      if (fd.kind == studies::FieldKind::derived) continue;  // writes another field: not a member of its own
      const bool real = fd.kind == studies::FieldKind::real || fd.kind == studies::FieldKind::array;
      const std::string unit = real ? detail::unit_of(fd.doc, output_unit, command_unit) : std::string();
      for (int i = 0; i < fd.size; ++i) {
        const int index = fd.size > 1 ? i : -1;
        Variable p{prefix + (fd.size > 1 ? fd.name + "[" + std::to_string(i) + "]" : fd.name), detail::described(fd.doc, fd.bounds),
                   unit, Type::real, Causality::parameter, 0, f, index, Signal::none, c};
        if (real) detail::set_range(p, fd.bounds);
        const studies::Value x = fd.get(cp, i);
        if (fd.kind == studies::FieldKind::flag) {
          p.type = Type::boolean;
          p.start = x.number;
        } else if (fd.kind == studies::FieldKind::choice) {
          p.type = Type::enumeration;
          for (std::size_t w = 0; w < fd.words.size(); ++w)
            if (fd.words[w] == x.word) p.start = double(w + 1);
        } else if (fd.kind == studies::FieldKind::integer) {
          p.type = Type::integer;
          p.start = x.number;
        } else {
          p.start = x.number;
        }
        v.push_back(std::move(p));
      }
    }
  }
  if constexpr (T::mimo)
    for (int c = 0; c < T::channels; ++c)
      v.push_back({"pairing[" + std::to_string(c) + "]", "the plant input (0-based) channel " + std::to_string(c) + " drives", "",
                   Type::integer, Causality::parameter, double(preset.pairing[std::size_t(c)]), -1, -1, Signal::pairing, c, 0,
                   double(T::channels - 1)});
  return v;
}

}  // namespace nanfsmc::fmu
