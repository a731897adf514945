// nanfsmc._core: error indices (Tables III-V), transients (Sec. IV.A-B), total variation.
#include <nanfsmc/metrics/error_indices.hpp>
#include <nanfsmc/metrics/transients.hpp>

#include "bindings.hpp"

namespace nanfsmc::bindings {

namespace {
struct Series {
  std::vector<double> t, ref, y;
};
/// A 1-D real array with the length of t_s.
std::vector<double> same_length(py::handle h, std::size_t n, const char* where, const char* arg) {
  auto v = to_vector(h, where, arg);
  if (v.size() != n)
    value_error(where, arg,
                "must have the length of t_s (" + std::to_string(n) + "), got " + std::to_string(v.size()));
  return v;
}
Series series(py::handle t, py::handle ref, py::handle y, const char* where) {
  Series s{to_vector(t, where, "t_s"), {}, {}};
  s.ref = same_length(ref, s.t.size(), where, "reference");
  s.y = same_length(y, s.t.size(), where, "output");
  return s;
}
}  // namespace

void bind_metrics(py::module_& m) {
  py::class_<ErrorIndices>(
      m, "ErrorIndices",
      "Error-based indices, standard definitions in seconds on e = y_d - y (rectangle rule).")
      .def_readonly("IAE", &ErrorIndices::IAE, "IAE = sum |e| Ts [output unit s]")
      .def_readonly("ISE", &ErrorIndices::ISE, "ISE = sum e^2 Ts [output unit^2 s]")
      .def_readonly("MAE", &ErrorIndices::MAE, "MAE = mean |e| [output unit]")
      .def_readonly("ITAE", &ErrorIndices::ITAE, "ITAE = sum t |e| Ts [output unit s^2]")
      .def_readonly("samples", &ErrorIndices::samples, "number of samples")
      .def("as_dict",
           [](const ErrorIndices& e) {
             py::dict d;
             d["IAE"] = e.IAE;
             d["ISE"] = e.ISE;
             d["MAE"] = e.MAE;
             d["ITAE"] = e.ITAE;
             d["samples"] = e.samples;
             return d;
           })
      .def("__repr__", [](const ErrorIndices& e) {
        return "ErrorIndices(IAE=" + fmt_number(e.IAE) + ", ISE=" + fmt_number(e.ISE) +
               ", MAE=" + fmt_number(e.MAE) + ", ITAE=" + fmt_number(e.ITAE) +
               ", samples=" + std::to_string(e.samples) + ")";
      });

  py::class_<Transient>(m, "Transient", "Transient figures of one event (reference step or disturbance).")
      .def_readonly("t_event_s", &Transient::t_event_s, "event time [s]")
      .def_readonly("target", &Transient::target, "reference after the event [cm]")
      .def_readonly("peak", &Transient::peak,
                    "highest level after the first crossing [cm] (NaN: no crossing)")
      .def_readonly("trough", &Transient::trough,
                    "lowest level after the first crossing [cm] (NaN: no crossing)")
      .def_readonly("overshoot", &Transient::overshoot, "max(0, peak - target) [cm]")
      .def_readonly("undershoot", &Transient::undershoot, "max(0, target - trough) [cm]")
      .def_readonly("settling_s", &Transient::settling_s,
                    "time from the event until the level stays within the band [s] (NaN: never)")
      .def_readonly("band", &Transient::band, "half-width of the settling band [cm]")
      .def_readonly("total_variation_command", &Transient::total_variation_command,
                    "sum |u_k - u_(k-1)| over the segment [V] (NaN when no command was given)")
      .def("__repr__", [](const Transient& t) {
        return "Transient(t_event_s=" + fmt_number(t.t_event_s) + ", target=" + fmt_number(t.target) +
               ", peak=" + fmt_number(t.peak) + ", trough=" + fmt_number(t.trough) +
               ", settling_s=" + fmt_number(t.settling_s) + ")";
      });

  m.def(
      "error_indices",
      [](py::handle t, py::handle ref, py::handle y, py::handle begin, py::handle end) {
        const auto s = series(t, ref, y, "error_indices()");
        const std::size_t b = std::size_t(std::max(0LL, to_int(begin, "error_indices()", "begin")));
        const std::size_t e = end.is_none()
                                  ? std::size_t(-1)
                                  : std::size_t(std::max(0LL, to_int(end, "error_indices()", "end")));
        return error_indices(s.t, s.ref, s.y, b, e);
      },
      py::arg("t_s"), py::arg("reference"), py::arg("output"), py::arg("begin") = 0,
      py::arg("end") = py::none(),
      "IAE, ISE, MAE, ITAE of e = reference - output over samples [begin, end) of equally spaced t_s [s].");
  m.def(
      "transients",
      [](py::handle t, py::handle ref, py::handle y, py::handle events, double band, py::handle u) {
        const auto s = series(t, ref, y, "transients()");
        const auto ev = to_vector(events, "transients()", "event_times_s");
        const auto uv =
            u.is_none() ? std::vector<double>{} : same_length(u, s.t.size(), "transients()", "command");
        return transients(s.t, s.ref, s.y, ev, band, uv);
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
