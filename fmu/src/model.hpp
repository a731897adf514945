// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The variables of a controller FMU, derived from the controller's field table (studies/params.hpp,
// the table that gives Python its keywords): every field element is one FMI parameter with its
// name, description, unit and start value (the preset); a choice is an Enumeration, a flag a
// Boolean. Around them, per channel: the inputs `reference`, `measurement` and the outputs
// `command`, `status` and, for the adaptive controllers, the diagnostics u_hat (Eq. 6), u_sd
// (Eq. 28) and delta_bar. The same list serves modelDescription.xml (describe.cpp) and the FMI
// calls (fmu.cpp): the value reference of a variable is its index in the list.
#include <string>
#include <type_traits>
#include <vector>

#include "nanfsmc/core/pid.hpp"
#include "nanfsmc/studies/params.hpp"

namespace nanfsmc::fmu {

/// The FMI type of a variable.
enum class Type { real, integer, boolean, enumeration };
/// The FMI causality of a variable.
enum class Causality { parameter, input, output };
/// What an input or output carries.
enum class Signal { none, reference, measurement, command, status, u_hat, u_sd, delta_bar };

/// One model variable.
struct Variable {
  std::string name;
  std::string description;
  std::string unit;  ///< "" when the field names none
  Type type = Type::real;
  Causality causality = Causality::parameter;
  double start = 0;  ///< parameters (the preset) and inputs; an Enumeration's item number (1-based)
  int field = -1;    ///< parameters: the entry of the field table
  int index = -1;    ///< parameters: the element of an array field (-1: a scalar)
  Signal signal = Signal::none;
  int channel = 0;   ///< inputs and outputs
};

/// The field table and the channel count of a SISO controller type C.
template <typename C>
struct Traits {
  using Controller = C;
  using Params = typename C::Params;
  static constexpr bool adaptive = !std::is_same_v<C, Pid<typename C::Scalar>>;
  static constexpr int channels = 1;
  static const studies::FieldTable<Params>& table() {
    if constexpr (adaptive)
      return studies::adaptive_fields<C>();
    else
      return studies::pid_fields();
  }
};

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
}  // namespace detail

/// The model's variables: inputs, outputs, then one parameter per field element of `preset`.
template <typename C>
std::vector<Variable> variables(const typename C::Params& preset, const std::string& output_unit, const std::string& command_unit) {
  using T = Traits<C>;
  std::vector<Variable> v;
  const char* ch = "";  // SISO: plain names (MIMO would index them)
  for (int c = 0; c < T::channels; ++c) {
    v.push_back({std::string("reference") + ch, "reference y_d [" + output_unit + "]", output_unit, Type::real, Causality::input, 0, -1, -1,
                 Signal::reference, c});
    v.push_back({std::string("measurement") + ch, "measurement y [" + output_unit + "]", output_unit, Type::real, Causality::input, 0, -1,
                 -1, Signal::measurement, c});
  }
  for (int c = 0; c < T::channels; ++c) {
    v.push_back({std::string("command") + ch, "command u after the limits, Eq. (13) [" + command_unit + "]", command_unit, Type::real,
                 Causality::output, 0, -1, -1, Signal::command, c});
    if constexpr (T::adaptive) {
      v.push_back({std::string("diagnostics.u_hat") + ch, "RBF output u_hat, Eq. (6) [" + command_unit + "]", command_unit, Type::real,
                   Causality::output, 0, -1, -1, Signal::u_hat, c});
      v.push_back({std::string("diagnostics.u_sd") + ch, "sliding-mode term u_sd, Eq. (28) [" + command_unit + "]", command_unit, Type::real,
                   Causality::output, 0, -1, -1, Signal::u_sd, c});
      v.push_back({std::string("diagnostics.delta_bar") + ch, "robustness gain delta_bar in use [" + command_unit + "]", command_unit, Type::real,
                   Causality::output, 0, -1, -1, Signal::delta_bar, c});
    }
  }
  v.push_back({"status", "Status bits of the step (nanfsmc::Status; a fault bit: the sample was rejected, the command held)", "",
               Type::integer, Causality::output, 0, -1, -1, Signal::status, 0});
  const auto& fields = T::table().fields();
  for (int f = 0; f < int(fields.size()); ++f) {
    const auto& fd = fields[std::size_t(f)];
    if (fd.kind == studies::FieldKind::derived) continue;  // writes another field: not a member of its own
    const bool real = fd.kind == studies::FieldKind::real || fd.kind == studies::FieldKind::array;
    const std::string unit = real ? detail::unit_of(fd.doc, output_unit, command_unit) : std::string();
    for (int i = 0; i < fd.size; ++i) {
      const int index = fd.size > 1 ? i : -1;
      Variable p{fd.size > 1 ? fd.name + "[" + std::to_string(i) + "]" : fd.name, fd.doc, unit, Type::real, Causality::parameter, 0, f,
                 index};
      const studies::Value x = fd.get(preset, i);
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
  return v;
}

}  // namespace nanfsmc::fmu
