// SPDX-License-Identifier: BSD-3-Clause
// nanfsmc._core: error indices (Tables III-V), transients (Sec. IV.A-B), total variation.
#include <nanfsmc/metrics/error_indices.hpp>
#include <nanfsmc/metrics/transients.hpp>

#include "bind_records.hpp"

namespace nanfsmc::bindings {

namespace {
/// A 1-D real array with the length of t_s (n entries).
std::vector<double> same_length(py::handle h, std::size_t n, const char* where, const char* arg) {
  auto v = to_vector(h, where, arg);
  if (v.size() != n)
    value_error(where, arg,
                "must have the length of t_s (" + std::to_string(n) + "), got " + std::to_string(v.size()));
  return v;
}
}  // namespace

void bind_metrics(py::module_& m) {
  bind_record(m, "ErrorIndices",
              "Error-based indices, standard definitions in seconds on e = y_d - y (rectangle rule).",
              field("IAE", &ErrorIndices::IAE, "IAE = sum |e| Ts [output unit s]"),
              field("ISE", &ErrorIndices::ISE, "ISE = sum e^2 Ts [output unit^2 s]"),
              field("MAE", &ErrorIndices::MAE, "MAE = mean |e| [output unit]"),
              field("ITAE", &ErrorIndices::ITAE, "ITAE = sum t |e| Ts [output unit s^2]"),
              field("samples", &ErrorIndices::samples, "number of samples"));
  bind_record(
      m, "Transient", "Transient figures of one event (reference step or disturbance).",
      field("t_event_s", &Transient::t_event_s, "event time [s]"),
      field("target", &Transient::target, "reference after the event [cm]"),
      field("peak", &Transient::peak, "highest level after the first crossing [cm] (NaN: no crossing)"),
      field("trough", &Transient::trough, "lowest level after the first crossing [cm] (NaN: no crossing)"),
      field("overshoot", &Transient::overshoot, "max(0, peak - target) [cm]"),
      field("undershoot", &Transient::undershoot, "max(0, target - trough) [cm]"),
      field("settling_s", &Transient::settling_s,
            "time from the event until the level stays within the band [s] (NaN: never)"),
      field("band", &Transient::band, "half-width of the settling band [cm]"),
      field("total_variation_command", &Transient::total_variation_command,
            "sum |u_k - u_(k-1)| over the segment [V] (NaN when no command was given)"));

  m.def(
      "error_indices",
      [](py::handle t, py::handle ref, py::handle y, py::handle begin, py::handle end) {
        const char* w = "error_indices()";
        const auto ts = to_vector(t, w, "t_s");
        const auto r = same_length(ref, ts.size(), w, "reference");
        const auto out = same_length(y, ts.size(), w, "output");
        const auto b = std::max(0LL, to_int(begin, w, "begin"));
        const auto e = end.is_none() ? -1LL : std::max(0LL, to_int(end, w, "end"));
        return error_indices(ts, r, out, std::size_t(b), std::size_t(e));
      },
      py::arg("t_s"), py::arg("reference"), py::arg("output"), py::arg("begin") = 0,
      py::arg("end") = py::none(),
      "IAE, ISE, MAE, ITAE of e = reference - output over samples [begin, end) of equally spaced t_s [s].");
  m.def(
      "transients",
      [](py::handle t, py::handle ref, py::handle y, py::handle events, double band, py::handle u) {
        const char* w = "transients()";
        const auto ts = to_vector(t, w, "t_s");
        const auto r = same_length(ref, ts.size(), w, "reference");
        const auto out = same_length(y, ts.size(), w, "output");
        const auto ev = to_vector(events, w, "event_times_s");
        const auto uv = u.is_none() ? std::vector<double>{} : same_length(u, ts.size(), w, "command");
        return transients(ts, r, out, ev, band, uv);
      },
      py::arg("t_s"), py::arg("reference"), py::arg("output"), py::arg("event_times_s"),
      py::arg("band") = 0.5, py::arg("command") = py::none(),
      "Per event: peak, trough, overshoot, undershoot and settling time within +-band [cm]; with command "
      "also the\n"
      "total variation of the command over the segment [V].");
  m.def(
      "total_variation",
      [](py::handle u) { return total_variation(to_vector(u, "total_variation()", "command")); },
      py::arg("command"), "Total variation sum |u_k - u_(k-1)| of a command [V].");
}

}  // namespace nanfsmc::bindings
