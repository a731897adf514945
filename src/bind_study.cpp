// nanfsmc._core: the paper study (calibration of the rig on Table III, reproduction of Tables
// IV/V) and the published values (submodule `paper`). Long calls release the GIL; calibrate's
// progress callback runs on the calling thread, polled while the C++ workers run.
#include <nanfsmc/core/pid.hpp>
#include <nanfsmc/presets/paper.hpp>
#include <nanfsmc/presets/paper_tables.hpp>
#include <nanfsmc/studies/paper_study.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "bindings.hpp"

namespace nanfsmc::bindings {

using study::ControllerKind;

static ControllerKind to_kind(py::handle h, const char* where) {
  const std::string s = to_str(h, where, "controller");
  if (s == "nanfsmc" || s == "NANFSMC") return ControllerKind::nanfsmc;
  if (s == "ansmc" || s == "ANSMC") return ControllerKind::ansmc;
  if (s == "pid" || s == "PID") return ControllerKind::pid;
  value_error(where, "controller", "must be one of 'nanfsmc', 'ansmc', 'pid', got '" + s + "'");
}

static MetricSignal to_signal(py::handle h, const char* where) {
  const std::string s = to_str(h, where, "metric_signal");
  if (s == "measured") return MetricSignal::measured;
  if (s == "truth") return MetricSignal::truth;
  value_error(where, "metric_signal", "must be 'measured' or 'truth', got '" + s + "'");
}

static py::dict published(const paper::PublishedIndices& p) {
  py::dict d;
  d["iae"] = p.IAE; d["mae"] = p.MAE; d["itae"] = p.ITAE;
  return d;
}

template <typename T>
static py::list refs(const std::vector<T>& v, py::handle parent) {
  py::list l;
  for (const auto& x : v) l.append(py::cast(&x, py::return_value_policy::reference_internal, parent));
  return l;
}

static py::array_t<double> arr7(const std::array<double, 7>& a) { return to_numpy(a); }

template <typename C>
static void def_run_controller(py::module_& m) {
  m.def(
      "run_controller",
      [](C& controller, py::handle benchmark, const RigConfig<double>& rig, py::handle metric_signal,
         double settling_band, bool keep_trace) {
        const char* w = "run_controller()";
        const int b = int(to_int(benchmark, w, "benchmark"));
        if (b != 1 && b != 2) value_error(w, "benchmark", "must be 1 or 2, got " + std::to_string(b));
        study::RunOptions o;
        o.metric_signal = to_signal(metric_signal, w);
        o.settling_band = settling_band;
        o.keep_trace = keep_trace;
        py::gil_scoped_release release;
        return study::run_controller(controller, b, rig, o);
      },
      py::arg("controller"), py::arg("benchmark"), py::arg("rig"), py::kw_only(), py::arg("metric_signal") = "measured",
      py::arg("settling_band") = 0.5, py::arg("keep_trace") = false,
      "One run of a configured controller (from its current state) on paper benchmark 1 or 2 of rig.");
}

void bind_study(py::module_& m) {
  py::class_<study::RunResult>(m, "RunResult", "One run of the study: indices, transients and (optionally) the trace.")
      .def_readonly("indices", &study::RunResult::indices, "ErrorIndices on the metric signal (default: measured level)")
      .def_readonly("indices_truth", &study::RunResult::indices_truth, "ErrorIndices on the true level")
      .def_property_readonly("transients", [](py::object self) { return refs(self.cast<const study::RunResult&>().transients, self); },
                             "Transient per event, on the true level")
      .def_readonly("total_variation_command", &study::RunResult::total_variation_command, "total variation of u [V]")
      .def_property_readonly("trace", [](py::object self) -> py::object {
        const auto& r = self.cast<const study::RunResult&>();
        if (r.trace.size() == 0) return py::none();
        return py::cast(&r.trace, py::return_value_policy::reference_internal, self);
      }, "the Trace (None unless keep_trace)");

  py::class_<study::Spread>(m, "Spread", "mean, standard deviation (n-1), min and max over seeds")
      .def_readonly("mean", &study::Spread::mean)
      .def_readonly("std", &study::Spread::std)
      .def_readonly("min", &study::Spread::min)
      .def_readonly("max", &study::Spread::max)
      .def("__repr__", [](const study::Spread& s) {
        return "Spread(mean=" + fmt_number(s.mean) + ", std=" + fmt_number(s.std) + ", min=" + fmt_number(s.min) +
               ", max=" + fmt_number(s.max) + ")";
      });

  py::class_<study::BenchmarkRuns>(m, "BenchmarkRuns", "One controller on one benchmark over seeds.")
      .def_readonly("benchmark", &study::BenchmarkRuns::benchmark, "1 or 2")
      .def_property_readonly("controller", [](const study::BenchmarkRuns& b) { return std::string(study::name(b.controller)); },
                             "'NANFSMC', 'ANSMC' or 'PID'")
      .def_property_readonly("runs", [](py::object self) { return refs(self.cast<const study::BenchmarkRuns&>().runs, self); },
                             "RunResult per seed (trace kept for the first seed only)")
      .def_readonly("iae", &study::BenchmarkRuns::IAE, "IAE spread [cm s]")
      .def_readonly("mae", &study::BenchmarkRuns::MAE, "MAE spread [cm]")
      .def_readonly("itae", &study::BenchmarkRuns::ITAE, "ITAE spread [cm s^2]")
      .def_readonly("ise", &study::BenchmarkRuns::ISE, "ISE spread [cm^2 s]")
      .def_readonly("tv", &study::BenchmarkRuns::TV, "total variation of u, spread [V]")
      .def("__repr__", [](const study::BenchmarkRuns& b) {
        return "<nanfsmc.BenchmarkRuns " + std::string(study::name(b.controller)) + " benchmark " + std::to_string(b.benchmark) +
               ", " + std::to_string(b.runs.size()) + " seeds, IAE " + fmt_number(b.IAE.mean) + ">";
      });

  py::class_<study::CalibrationGrid>(m, "CalibrationGrid", "Grid of rig delays [s], noise levels [cm] and seeds.")
      .def(py::init([](py::handle d, py::handle n, py::handle s) {
             study::CalibrationGrid g;
             g.delay_s = to_vector(d, "CalibrationGrid()", "delay_s");
             g.noise_std = to_vector(n, "CalibrationGrid()", "noise_std");
             g.seeds = to_seeds(s, "CalibrationGrid()");
             if (g.delay_s.empty()) value_error("CalibrationGrid()", "delay_s", "must not be empty");
             if (g.noise_std.empty()) value_error("CalibrationGrid()", "noise_std", "must not be empty");
             return g;
           }),
           py::kw_only(), py::arg("delay_s"), py::arg("noise_std"), py::arg("seeds") = std::vector<int>{1})
      .def_static("standard", &study::CalibrationGrid::standard, "delay 0..3 s step 0.25, noise 0..0.6 cm step 0.05, seeds 1, 2")
      .def_static("quick", &study::CalibrationGrid::quick, "delay 0, 1, 2, 3 s, noise 0, 0.1, 0.2 cm, seed 1 (--quick)")
      .def_property_readonly("delay_s", [](const study::CalibrationGrid& g) { return to_numpy(g.delay_s); }, "[s]")
      .def_property_readonly("noise_std", [](const study::CalibrationGrid& g) { return to_numpy(g.noise_std); }, "[cm]")
      .def_readonly("seeds", &study::CalibrationGrid::seeds)
      .def_property_readonly("jobs", [](const study::CalibrationGrid& g) {
        return g.delay_s.size() * g.noise_std.size() * 7 * g.seeds.size();
      }, "number of PID runs calibrate() makes")
      .def("__repr__", [](const study::CalibrationGrid& g) {
        return "<nanfsmc.CalibrationGrid " + std::to_string(g.delay_s.size()) + " delays x " +
               std::to_string(g.noise_std.size()) + " noise levels x " + std::to_string(g.seeds.size()) + " seeds>";
      });

  py::class_<study::CalibrationPoint>(m, "CalibrationPoint", "One grid point of the calibration.")
      .def_readonly("delay_s", &study::CalibrationPoint::delay_s, "[s]")
      .def_readonly("noise_std", &study::CalibrationPoint::noise_std, "[cm]")
      .def_property_readonly("mae", [](const study::CalibrationPoint& p) { return arr7(p.mae); },
                             "MAE [cm] of PID cases 1..7 on benchmark 1, mean over seeds, shape (7,)")
      .def_property_readonly("iae", [](const study::CalibrationPoint& p) { return arr7(p.iae); },
                             "IAE [cm s] of PID cases 1..7, mean over seeds, shape (7,)")
      .def_readonly("objective", &study::CalibrationPoint::objective, "mean over the cases of ln(MAE_ours / MAE_paper)^2")
      .def("__repr__", [](const study::CalibrationPoint& p) {
        return "CalibrationPoint(delay_s=" + fmt_number(p.delay_s) + ", noise_std=" + fmt_number(p.noise_std) +
               ", objective=" + fmt_number(p.objective) + ")";
      });

  py::class_<study::CalibrationResult>(m, "CalibrationResult", "The best grid point and every point (delay major).")
      .def_readonly("best", &study::CalibrationResult::best)
      .def_property_readonly("points", [](py::object self) { return refs(self.cast<const study::CalibrationResult&>().points, self); });

  m.def(
      "run",
      [](py::handle controller, py::handle benchmark, const RigConfig<double>& rig, py::handle pid_case,
         py::handle metric_signal, double settling_band, bool keep_trace) {
        const char* w = "run()";
        const auto kind = to_kind(controller, w);
        const int b = int(to_int(benchmark, w, "benchmark"));
        if (b != 1 && b != 2) value_error(w, "benchmark", "must be 1 or 2, got " + std::to_string(b));
        const int c = int(to_int(pid_case, w, "pid_case"));
        if (c < 1 || c > 7) value_error(w, "pid_case", "must be a Table II case 1..7, got " + std::to_string(c));
        study::RunOptions o;
        o.metric_signal = to_signal(metric_signal, w);
        o.settling_band = settling_band;
        o.keep_trace = keep_trace;
        py::gil_scoped_release release;
        return study::run(kind, b, rig, c, o);
      },
      py::arg("controller"), py::arg("benchmark"), py::arg("rig"), py::kw_only(), py::arg("pid_case") = 1,
      py::arg("metric_signal") = "measured", py::arg("settling_band") = 0.5, py::arg("keep_trace") = false,
      "One run of the paper preset of controller ('nanfsmc', 'ansmc', 'pid'; PID: Table II case pid_case) on\n"
      "benchmark 1 or 2 of rig. Indices on metric_signal ('measured' or 'truth'); transients on the true level.");

  m.def(
      "calibrate",
      [](const study::CalibrationGrid& grid, py::handle threads_h, py::object progress) {
        const unsigned threads = to_threads(threads_h, "calibrate()");
        if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
          type_error("calibrate()", "progress", "a callable progress(done, total) or None", progress);
        const std::size_t total = grid.delay_s.size() * grid.noise_std.size() * 7 * grid.seeds.size();
        std::atomic<std::size_t> done{0};
        std::mutex mu;
        std::condition_variable cv;
        bool finished = false;
        study::CalibrationResult res;
        std::exception_ptr err;
        // The study runs on its own thread; this thread (GIL re-acquired between waits) reports
        // progress, so the Python callback never runs on a C++ worker thread.
        std::thread worker([&] {
          try {
            res = study::calibrate(grid, threads, [&](std::size_t, std::size_t) { done.fetch_add(1); });
          } catch (...) {
            err = std::current_exception();
          }
          std::lock_guard<std::mutex> lk(mu);
          finished = true;
          cv.notify_all();
        });
        py::object callback_error = py::none();
        std::size_t reported = std::size_t(-1);
        for (;;) {
          bool fin;
          {
            py::gil_scoped_release release;
            std::unique_lock<std::mutex> lk(mu);
            cv.wait_for(lk, std::chrono::milliseconds(100), [&] { return finished; });
            fin = finished;
          }
          if (PyErr_CheckSignals() != 0 && callback_error.is_none()) {  // e.g. Ctrl-C: report after the workers end
            py::error_already_set e;
            callback_error = py::reinterpret_borrow<py::object>(e.value());
          }
          const std::size_t d = fin ? total : done.load();
          if (!progress.is_none() && callback_error.is_none() && d != reported) {
            try {
              progress(d, total);
            } catch (py::error_already_set& e) {
              callback_error = py::reinterpret_borrow<py::object>(e.value());
            }
            reported = d;
          }
          if (fin) break;
        }
        {
          py::gil_scoped_release release;
          worker.join();
        }
        if (err) std::rethrow_exception(err);
        if (!callback_error.is_none()) {
          PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(callback_error.ptr())), callback_error.ptr());
          throw py::error_already_set();
        }
        return res;
      },
      py::arg("grid") = study::CalibrationGrid::standard(), py::kw_only(), py::arg("threads") = 0,
      py::arg("progress") = py::none(),
      "Calibrates the rig's transport delay and sensor noise on Table III (PID cases 1..7, benchmark 1) by a grid\n"
      "search; threads = 0 uses every core. progress(done, total) is called on this thread about every 0.1 s.");

  m.def(
      "reproduce",
      [](const RigConfig<double>& rig, py::handle seeds_h, py::handle metric_signal, double settling_band,
         bool keep_trace, py::handle threads_h) {
        const char* w = "reproduce()";
        const auto seeds = to_seeds(seeds_h, w);
        study::RunOptions o;
        o.metric_signal = to_signal(metric_signal, w);
        o.settling_band = settling_band;
        o.keep_trace = keep_trace;
        const unsigned threads = to_threads(threads_h, w);
        py::gil_scoped_release release;
        return study::reproduce(rig, seeds, o, threads);
      },
      py::arg("rig"), py::kw_only(), py::arg("seeds") = std::vector<int>{1, 2, 3, 4, 5},
      py::arg("metric_signal") = "measured", py::arg("settling_band") = 0.5, py::arg("keep_trace") = true,
      py::arg("threads") = 0,
      "Runs NANFSMC, ANSMC and PID case 1 on benchmarks 1 and 2 of rig for every seed (rig.seed is replaced).\n"
      "Returns 6 BenchmarkRuns: benchmark 1 (NANFSMC, ANSMC, PID), then benchmark 2 (...).");

  m.def(
      "compare_option_variants",
      [](const RigConfig<double>& rig, py::handle seeds_h, py::handle threads_h) {
        const char* w = "compare_option_variants()";
        const auto seeds = to_seeds(seeds_h, w);
        const unsigned threads = to_threads(threads_h, w);
        std::vector<study::VariantResult> res;
        {
          py::gil_scoped_release release;
          res = study::compare_variants(study::nanfsmc_option_variants(), rig, seeds, threads);
        }
        py::list out;
        for (const auto& v : res)
          out.append(py::make_tuple(v.name, py::make_tuple(py::make_tuple(v.IAE[0], v.TV[0]), py::make_tuple(v.IAE[1], v.TV[1]))));
        return out;
      },
      py::arg("rig"), py::kw_only(), py::arg("seeds") = std::vector<int>{1, 2, 3, 4, 5}, py::arg("threads") = 0,
      "NANFSMC options beyond the paper next to the faithful preset (study::nanfsmc_option_variants) on both\n"
      "benchmarks of rig: [(name, ((IAE, TV(u)) of benchmark 1, (IAE, TV(u)) of benchmark 2))], means over seeds.");

  m.def("best_points", [](const study::CalibrationResult& cal, py::handle n) {
          const long long k = to_int(n, "best_points()", "n");
          if (k < 0) value_error("best_points()", "n", "must be >= 0, got " + std::to_string(k));
          return study::best_points(cal, std::size_t(k));
        }, py::arg("calibration"), py::arg("n"), "The n best grid points of a calibration, best first.");
  def_run_controller<paper::NanfsmcController<double>>(m);
  def_run_controller<paper::AnsmcController<double>>(m);
  def_run_controller<Pid<double>>(m);

  m.def("improvement_pct", &study::improvement_pct, py::arg("a"), py::arg("b"),
        "Improvement of a over b in percent, 100 (b - a) / b (the paper's improvement of NANFSMC).");
  m.def("calibration_objective", [](py::handle mae) {
    const auto v = to_vector(mae, "calibration_objective()", "mae", 7);
    std::array<double, 7> a{};
    std::copy(v.begin(), v.end(), a.begin());
    return study::calibration_objective(a);
  }, py::arg("mae"), "mean over the 7 Table II cases of ln(MAE_ours / MAE_paper)^2");

  // ---- the published values ----------------------------------------------------------------------
  py::module_ p = m.def_submodule("paper", "The paper's published values (Tables II-V, transients of Sec. IV).");
  py::list cases;
  for (const auto& g : paper::kPidCases) {
    py::dict d;
    d["kp"] = g[0]; d["ki"] = g[1]; d["kd"] = g[2];
    cases.append(d);
  }
  p.attr("PID_CASES") = cases;  // Table II
  py::list t3, t4, t5;
  for (const auto& x : paper::kTable3) t3.append(published(x));
  for (const auto& x : paper::kTable4) t4.append(published(x));
  for (const auto& x : paper::kTable5) t5.append(published(x));
  p.attr("TABLE3") = t3;
  p.attr("TABLE4") = t4;
  p.attr("TABLE5") = t5;
  p.attr("CONTROLLERS") = py::make_tuple("NANFSMC", "ANSMC", "PID");
  py::list tr;
  for (const auto& x : paper::kTransients) {
    py::dict d;
    d["benchmark"] = x.benchmark; d["t_event_s"] = x.t_event_s; d["target"] = x.target;
    d["controller"] = study::name(static_cast<ControllerKind>(x.controller));
    d["peak"] = x.peak; d["trough"] = x.trough; d["settling_s"] = x.settling_s; d["at_least"] = x.at_least;
    tr.append(d);
  }
  p.attr("TRANSIENTS") = tr;
  p.attr("__doc__") =
      "The paper's published values. PID_CASES: Table II gains (kp [V/cm], ki [V/(cm s)], kd [V s/cm]);\n"
      "TABLE3: PID cases 1..7 on benchmark 1; TABLE4 / TABLE5: benchmark 1 / 2 in the order of CONTROLLERS;\n"
      "each a dict of iae, mae, itae in the paper's units (see the README on their scale). TRANSIENTS: peak,\n"
      "trough [cm] and settling [s] quoted in Sec. IV.A-B (at_least: 'more than').";
}

}  // namespace nanfsmc::bindings
