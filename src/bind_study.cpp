// nanfsmc._core: the study layer (nanfsmc::studies). Runs as data -- run_batch(list of spec dicts)
// -> list of row dicts -- the paper reproduction and the QTS table, each computed and rendered in
// C++; and the published values (submodule `paper`). Long calls run on a C++ thread with the GIL
// released; this thread reports progress and watches for Ctrl-C, which cancels the batch (the
// workers stop at the next run) and raises KeyboardInterrupt.
#include <nanfsmc/presets/paper_tables.hpp>
#include <nanfsmc/studies/engine.hpp>
#include <nanfsmc/studies/paper.hpp>
#include <nanfsmc/studies/params.hpp>
#include <nanfsmc/studies/qts.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "bind_records.hpp"

namespace nanfsmc::bindings {

namespace st = nanfsmc::studies;
namespace q = nanfsmc::studies::qts_study;

namespace {

/// Runs work(options) on a C++ thread, options: `threads`, the progress count and the cancel flag;
/// progress(done, total) and signals are handled on this one.
template <typename R, typename Work>
R run_watched(std::size_t total, unsigned threads, py::object progress, Work work) {
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    type_error("progress", "progress", "a callable progress(done, total) or None",
               progress);  // names the argument
  std::atomic<std::size_t> done{0};
  std::atomic<bool> cancel{false};
  std::mutex mu;
  std::condition_variable cv;
  bool finished = false;
  R result{};
  std::exception_ptr err;
  std::thread worker([&] {
    try {
      st::BatchOptions o;
      o.threads = threads;
      o.on_done = [&](std::size_t d) { done.store(d); };
      o.cancel = &cancel;
      result = work(o);
    } catch (...) {
      err = std::current_exception();
    }
    std::lock_guard<std::mutex> lk(mu);
    finished = true;
    cv.notify_all();
  });
  py::object pending = py::none();  // a Python exception to raise once the workers stopped
  std::size_t reported = std::size_t(-1);
  for (;;) {
    bool fin;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lk(mu);
      cv.wait_for(lk, std::chrono::milliseconds(100), [&] { return finished; });
      fin = finished;
    }
    if (pending.is_none() && PyErr_CheckSignals() != 0) {  // Ctrl-C: stop the batch
      py::error_already_set e;
      pending = py::reinterpret_borrow<py::object>(e.value());
      cancel = true;
    }
    const std::size_t d = fin ? total : done.load();
    if (!progress.is_none() && pending.is_none() && d != reported) {
      try {
        progress(d, total);
      } catch (py::error_already_set& e) {
        pending = py::reinterpret_borrow<py::object>(e.value());
        cancel = true;
      }
      reported = d;
    }
    if (fin) break;
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (!pending.is_none()) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(pending.ptr())), pending.ptr());
    throw py::error_already_set();
  }
  if (err) std::rethrow_exception(err);
  return result;
}

/// A spec dict -> RunSpec; a malformed entry is kept as an error for the row (the batch goes on).
st::RunSpec to_spec(py::handle h, std::size_t index, std::string& error) {
  st::RunSpec s;
  if (!PyDict_Check(h.ptr())) {
    error = "spec " + std::to_string(index) + " must be a dict, got " +
            std::string(py::str(py::type::handle_of(h).attr("__name__")));
    return s;
  }
  for (const auto& item : py::reinterpret_borrow<py::dict>(h)) {
    if (!PyUnicode_Check(item.first.ptr())) {
      error = "spec keys must be str, got " + repr_str(item.first);
      return s;
    }
    const std::string key = py::str(item.first);
    py::handle v = item.second;
    auto word = [&](std::string& dst) {
      if (!PyUnicode_Check(v.ptr()))
        error = "spec key '" + key + "' must be a str, got " + repr_str(v);
      else
        dst = v.cast<std::string>();
    };
    if (key == "plant")
      word(s.plant);
    else if (key == "controller")
      word(s.controller);
    else if (key == "scenario")
      word(s.scenario);
    else if (key == "keep_trace") {
      if (!is_bool(v))
        error = "spec key 'keep_trace' must be a bool, got " + repr_str(v);
      else
        s.keep_trace = v.cast<bool>();
    } else if (PyUnicode_Check(v.ptr())) {
      s.params.emplace_back(key, st::Value(v.cast<std::string>()));
    } else if (is_bool(v)) {
      s.params.emplace_back(key, st::Value(v.cast<bool>() ? 1.0 : 0.0));
    } else if (PyLong_Check(v.ptr()) || py::isinstance(v, py::module_::import("numpy").attr("integer"))) {
      // integers exactly: a seed >= 2^53 or an out-of-range count is refused, not rounded
      int overflow = 0;
      const long long x = PyLong_AsLongLongAndOverflow(
          py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr())).ptr(), &overflow);
      if (overflow || x > (1LL << 53) || x < -(1LL << 53))
        error = "spec key '" + key + "': integer out of range: " + repr_str(v);
      else
        s.params.emplace_back(key, st::Value(double(x)));
    } else if (PyFloat_Check(v.ptr()) || py::isinstance(v, py::module_::import("numpy").attr("floating"))) {
      s.params.emplace_back(key, st::Value(PyFloat_AsDouble(v.ptr())));
    } else {
      error = "spec key '" + key + "' must be a number, a bool or a str, got " + repr_str(v);
    }
    if (!error.empty()) return s;
  }
  return s;
}

py::dict metrics_dict(const st::RunRow& r, py::dict d = py::dict()) {
  for (const auto& [k, v] : r.metrics()) d[py::str(k)] = v;
  return d;
}

py::dict row_dict(st::RunRow&& r) {
  py::dict d;
  d["error"] = r.error;
  if (r.ok())
    metrics_dict(r, d);
  else
    d["wall_s"] = r.wall_s;
  if (r.trace.size() > 0) d["trace"] = py::cast(std::move(r.trace));
  return d;
}

template <typename T>
py::list refs(const std::vector<T>& v, py::handle parent) {
  py::list l;
  for (const auto& x : v) l.append(py::cast(&x, py::return_value_policy::reference_internal, parent));
  return l;
}

/// A published table: one dict of IAE, MAE, ITAE per row.
template <typename Table>
py::list published(const Table& rows) {
  py::list l;
  for (const auto& r : rows)
    l.append(py::dict(py::arg("IAE") = r.IAE, py::arg("MAE") = r.MAE, py::arg("ITAE") = r.ITAE));
  return l;
}

}  // namespace

void bind_study(py::module_& m) {
  // ---- the engine -----------------------------------------------------------------------------------
  m.def(
      "run_batch",
      [](py::handle specs_h, py::handle threads_h, py::object progress) {
        const char* w = "run_batch()";
        if (!py::isinstance<py::sequence>(specs_h) || PyUnicode_Check(specs_h.ptr()) ||
            PyDict_Check(specs_h.ptr()))
          type_error(w, "specs", "a sequence of spec dicts", specs_h);
        const unsigned threads = to_threads(threads_h, w);
        // malformed specs are not run: their rows carry the conversion error, the others run
        std::vector<st::RunSpec> specs;
        std::vector<std::string> errors;
        std::size_t i = 0;
        for (py::handle h : py::reinterpret_borrow<py::sequence>(specs_h)) {
          std::string e;
          st::RunSpec spec = to_spec(h, i++, e);
          errors.push_back(e);
          if (e.empty()) specs.push_back(std::move(spec));
        }
        auto rows = run_watched<std::vector<st::RunRow>>(
            specs.size(), threads, progress,
            [&](const st::BatchOptions& o) { return st::run_batch(specs, o); });
        py::list out;
        std::size_t next = 0;
        for (const auto& e : errors) {
          if (e.empty()) {
            out.append(row_dict(std::move(rows[next++])));
          } else {
            st::RunRow bad;
            bad.error = e;
            out.append(row_dict(std::move(bad)));
          }
        }
        return out;
      },
      py::arg("specs"), py::kw_only(), py::arg("threads") = 0, py::arg("progress") = py::none(),
      "Runs every spec (a dict: 'plant', 'controller', 'scenario', 'keep_trace' and parameter keys such as\n"
      "'rig.delay_s', 'controller.Q_inv', 'plant.C1') on `threads` C++ threads (0: every core) and returns\n"
      "one dict per spec, in order: 'error' ('' when the run completed) and the metrics (iae, mae, ...,\n"
      "iae_measured, ..., ev<j>_peak, ..., tv, max_abs_w, faults, wall_s; see spec_metrics_doc()), plus\n"
      "'trace' when keep_trace. A bad spec gives a row with its error; the others complete. Each row\n"
      "depends on its spec alone (the same whatever the threads). progress(done, total) is called on\n"
      "this thread; Ctrl-C stops the batch within one run and raises KeyboardInterrupt.");
  m.def("plant_kinds", &st::plant_kinds, "The plants a spec can name.");
  m.def("controller_kinds", &st::controller_kinds, py::arg("plant"),
        "The controllers a spec can name with `plant`.");
  m.def("scenario_kinds", &st::scenario_kinds, py::arg("plant"),
        "The scenarios a spec can name with `plant`.");
  m.def(
      "spec_parameters",
      [](const std::string& plant, const std::string& controller) {
        py::dict d;
        for (const auto& [key, meaning] : st::spec_parameters(plant, controller)) d[py::str(key)] = meaning;
        return d;
      },
      py::arg("plant") = "coupled_tank", py::arg("controller") = "nanfsmc",
      "Every parameter key a spec with this plant and controller accepts, and its meaning.");

  py::class_<st::ChannelResult>(m, "ChannelResult", "The results of one run on one output channel.")
      .def_readonly("truth", &st::ChannelResult::truth, "ErrorIndices on the true output")
      .def_readonly("measured", &st::ChannelResult::measured, "ErrorIndices on the sensor signal")
      .def_property_readonly(
          "transients",
          [](py::object self) { return refs(self.cast<const st::ChannelResult&>().transients, self); },
          "Transient per event, on the true output");
  py::class_<st::RunRow>(m, "RunRow", "One run of a study.")
      .def_readonly("error", &st::RunRow::error)
      .def_property_readonly(
          "channels", [](py::object self) { return refs(self.cast<const st::RunRow&>().channels, self); })
      .def_property_readonly(
          "tv", [](const st::RunRow& r) { return to_numpy(r.tv); }, "total variation per plant input")
      .def_readonly("max_abs_w", &st::RunRow::max_abs_w)
      .def_readonly("faults", &st::RunRow::faults)
      .def_readonly("wall_s", &st::RunRow::wall_s)
      .def_property_readonly(
          "metrics", [](const st::RunRow& r) { return metrics_dict(r); }, "the row as named metrics")
      .def_property_readonly(
          "trace",
          [](py::object self) -> py::object {
            const auto& r = self.cast<const st::RunRow&>();
            if (r.trace.size() == 0) return py::none();
            return py::cast(&r.trace, py::return_value_policy::reference_internal, self);
          },
          "the Trace (None unless kept)");

  // ---- the paper reproduction ---------------------------------------------------------------------------
  bind_record(m, "Spread", "mean, standard deviation (n - 1), min and max over seeds",
              field("mean", &st::Spread::mean), field("std", &st::Spread::std),
              field("min", &st::Spread::min), field("max", &st::Spread::max));
  py::class_<st::BenchmarkRuns>(m, "BenchmarkRuns",
                                "One controller on one benchmark over seeds (indices on the measured level).")
      .def_readonly("benchmark", &st::BenchmarkRuns::benchmark)
      .def_readonly("controller", &st::BenchmarkRuns::controller, "'NANFSMC', 'ANSMC' or 'PID'")
      .def_property_readonly(
          "runs", [](py::object self) { return refs(self.cast<const st::BenchmarkRuns&>().runs, self); },
          "RunRow per seed")
      .def_readonly("IAE", &st::BenchmarkRuns::IAE)
      .def_readonly("MAE", &st::BenchmarkRuns::MAE)
      .def_readonly("ITAE", &st::BenchmarkRuns::ITAE)
      .def_readonly("ISE", &st::BenchmarkRuns::ISE)
      .def_readonly("TV", &st::BenchmarkRuns::TV);
  py::class_<st::CalibrationGrid>(m, "CalibrationGrid",
                                  "Grid of rig delays [s], noise levels [cm] and seeds.")
      .def(py::init([](py::handle d, py::handle n, py::handle s) {
             st::CalibrationGrid g;
             g.delay_s = to_vector(d, "CalibrationGrid()", "delay_s");
             g.noise_std = to_vector(n, "CalibrationGrid()", "noise_std");
             g.seeds = to_seeds(s, "CalibrationGrid()");
             if (g.delay_s.empty()) value_error("CalibrationGrid()", "delay_s", "must not be empty");
             if (g.noise_std.empty()) value_error("CalibrationGrid()", "noise_std", "must not be empty");
             return g;
           }),
           py::kw_only(), py::arg("delay_s"), py::arg("noise_std"), py::arg("seeds") = std::vector<int>{1})
      .def_static("standard", &st::CalibrationGrid::standard,
                  "delay 0..3 s step 0.25, noise 0..0.6 cm step 0.05, seeds 1, 2")
      .def_static("quick", &st::CalibrationGrid::quick, "delay 0, 1, 2, 3 s, noise 0, 0.1, 0.2 cm, seed 1")
      .def_property_readonly("delay_s", [](const st::CalibrationGrid& g) { return to_numpy(g.delay_s); })
      .def_property_readonly("noise_std", [](const st::CalibrationGrid& g) { return to_numpy(g.noise_std); })
      .def_readonly("seeds", &st::CalibrationGrid::seeds)
      .def_property_readonly("runs", &st::CalibrationGrid::runs, "number of PID runs calibrate() makes");
  py::class_<st::CalibrationPoint>(m, "CalibrationPoint", "One grid point of the calibration.")
      .def_readonly("delay_s", &st::CalibrationPoint::delay_s)
      .def_readonly("noise_std", &st::CalibrationPoint::noise_std)
      .def_property_readonly(
          "mae", [](const st::CalibrationPoint& p) { return to_numpy(p.mae); }, "MAE of PID cases 1..7 [cm]")
      .def_property_readonly(
          "iae", [](const st::CalibrationPoint& p) { return to_numpy(p.iae); },
          "IAE of PID cases 1..7 [cm s]")
      .def_readonly("objective", &st::CalibrationPoint::objective)
      .def("__repr__", [](const st::CalibrationPoint& p) {
        return "CalibrationPoint(delay_s=" + fmt_number(p.delay_s) +
               ", noise_std=" + fmt_number(p.noise_std) + ", objective=" + fmt_number(p.objective) + ")";
      });
  py::class_<st::CalibrationResult>(m, "CalibrationResult",
                                    "The best grid point and every point (delay major).")
      .def_readonly("grid", &st::CalibrationResult::grid)
      .def_readonly("best", &st::CalibrationResult::best)
      .def_property_readonly(
          "points",
          [](py::object self) { return refs(self.cast<const st::CalibrationResult&>().points, self); })
      .def("best_points", &st::CalibrationResult::best_points, py::arg("n"), "the n best points, best first");
  m.def(
      "calibrate",
      [](const st::CalibrationGrid& grid, py::handle threads_h, py::object progress) {
        const unsigned threads = to_threads(threads_h, "calibrate()");
        return run_watched<st::CalibrationResult>(
            grid.runs(), threads, progress,
            [&](const st::BatchOptions& o) { return st::calibrate(grid, o); });
      },
      py::arg_v("grid", st::CalibrationGrid::standard(), "CalibrationGrid.standard()"), py::kw_only(),
      py::arg("threads") = 0, py::arg("progress") = py::none(),
      "Calibrates the rig's delay and sensor noise on Table III (PID cases 1..7, benchmark 1) by a grid "
      "search.");

  py::class_<st::VariantResult>(m, "VariantResult",
                                "One NANFSMC option on both benchmarks (means over seeds).")
      .def_readonly("name", &st::VariantResult::name)
      .def_property_readonly(
          "IAE", [](const st::VariantResult& v) { return to_numpy(v.IAE); }, "[benchmark 1, benchmark 2]")
      .def_property_readonly(
          "TV", [](const st::VariantResult& v) { return to_numpy(v.TV); }, "[benchmark 1, benchmark 2]");
  py::class_<st::PaperStudy>(
      m, "PaperStudy",
      "The paper reproduction (run_paper_study): calibration, Tables IV/V, PID cases, sensitivity, options.")
      .def_readonly("calibration", &st::PaperStudy::calibration)
      .def_property_readonly(
          "best", [](const st::PaperStudy& s) { return s.calibration.best; }, "the calibrated grid point")
      .def_readonly("seeds", &st::PaperStudy::seeds)
      .def_readonly("settling_band", &st::PaperStudy::settling_band)
      .def_property_readonly(
          "runs", [](py::object self) { return refs(self.cast<const st::PaperStudy&>().runs, self); },
          "6 BenchmarkRuns: benchmark 1 (NANFSMC, ANSMC, PID), then benchmark 2")
      .def_property_readonly(
          "pid_cases",
          [](py::object self) {
            py::list l;
            for (const auto& r : self.cast<const st::PaperStudy&>().pid_cases)
              l.append(py::cast(&r.trace, py::return_value_policy::reference_internal, self));
            return l;
          },
          "Trace of PID cases 1..7 on benchmark 1 of the calibrated rig, seed 1")
      .def_property_readonly(
          "variants", [](py::object self) { return refs(self.cast<const st::PaperStudy&>().variants, self); })
      .def("tables_markdown", &st::tables_markdown, "tables.md: what the C++ example prints")
      .def("tables_csv", &st::tables_csv)
      .def("calibration_csv", &st::calibration_csv)
      .def(
          "write",
          [](const st::PaperStudy& s, const std::string& out) {
            py::gil_scoped_release release;
            return st::write_paper_study(s, out);
          },
          py::arg("out_dir"),
          "Writes tables.md, tables.csv, calibration.csv and traces/*.csv (each complete or not at all); "
          "returns the paths.");
  m.def(
      "paper_study_runs",
      [](bool quick, int seeds) {
        st::PaperStudyOptions o;
        o.quick = quick;
        o.seeds = seeds;
        return st::paper_study_runs(o);
      },
      py::kw_only(), py::arg("quick") = false, py::arg("seeds") = 5,
      "The number of runs paper_study() makes.");
  m.def(
      "paper_study",
      [](bool quick, py::handle seeds_h, py::handle threads_h, py::object progress) {
        const char* w = "paper_study()";
        const long long seeds = to_int(seeds_h, w, "seeds");
        if (seeds < 1 || seeds > 1000)
          value_error(w, "seeds", "must be in 1..1000, got " + std::to_string(seeds));
        st::PaperStudyOptions o;
        o.quick = quick;
        o.seeds = int(seeds);
        const unsigned threads = to_threads(threads_h, w);
        return run_watched<st::PaperStudy>(
            st::paper_study_runs(o), threads, progress, [&](const st::BatchOptions& b) {
              o.batch = b;  // the threads and the cancel flag; progress is counted by o.progress
              o.batch.on_done = nullptr;
              o.progress = [&b](std::size_t d, std::size_t) { b.on_done(d); };
              return st::run_paper_study(o);
            });
      },
      py::kw_only(), py::arg("quick") = false, py::arg("seeds") = 5, py::arg("threads") = 0,
      py::arg("progress") = py::none(),
      "The paper reproduction, computed in C++ (the function examples/02_paper_reproduction calls): "
      "calibration on\n"
      "Table III, Tables IV and V over seeds 1..seeds, PID cases, sensitivity, options. Returns a "
      "PaperStudy.");
  m.def("improvement_pct", &st::improvement_pct, py::arg("a"), py::arg("b"), "100 (b - a) / b");

  // ---- the QTS table ---------------------------------------------------------------------------------
  py::class_<q::TableRow>(m, "QtsTableRow",
                          "One row of the QTS table: one setting, pairing, controller and channel.")
      .def_property_readonly(
          "setting", [](const q::TableRow& r) { return std::string(to_string(r.setting)); }, "'P-' or 'P+'")
      .def_property_readonly("pairing",
                             [](const q::TableRow& r) { return std::string(to_string(r.pairing_choice)); })
      .def_property_readonly("pumps",
                             [](const q::TableRow& r) { return py::make_tuple(r.pairing[0], r.pairing[1]); })
      .def_property_readonly("pairing_label",
                             [](const q::TableRow& r) { return q::pairing_label(r.pairing); })
      .def_property_readonly("controller",
                             [](const q::TableRow& r) { return std::string(to_string(r.controller)); })
      .def_readonly("channel", &q::TableRow::channel, "0-based (0: y1)")
      .def_readonly("IAE", &q::TableRow::IAE)
      .def_readonly("MAE", &q::TableRow::MAE)
      .def_readonly("ITAE", &q::TableRow::ITAE)
      .def_readonly("ISE", &q::TableRow::ISE)
      .def_readonly("TV", &q::TableRow::TV, "total variation of the channel's pump command");
  py::class_<q::Table>(m, "QtsTable", "The QTS table (examples/mimo/03_quadruple_tank).")
      .def_readonly("seeds", &q::Table::seeds)
      .def_readonly("rows", &q::Table::rows)
      .def("report", &q::report, "what the C++ example prints: linearizations, benchmark, Markdown table")
      .def("markdown", &q::table_markdown)
      .def("csv", &q::table_csv);
  m.def(
      "qts_table",
      [](py::handle seeds_h, py::handle threads_h, py::object progress) {
        const char* w = "qts_table()";
        const auto seeds = to_seeds(seeds_h, w);
        const unsigned threads = to_threads(threads_h, w);
        const std::size_t total = q::table_cases().size() * q::table_controllers().size() * seeds.size();
        return run_watched<q::Table>(total, threads, progress,
                                     [&](const st::BatchOptions& o) { return q::table(seeds, o); });
      },
      py::arg("seeds") = std::vector<int>{1, 2, 3, 4, 5}, py::kw_only(), py::arg("threads") = 0,
      py::arg("progress") = py::none(),
      "The QTS table: P- and P+ with the RGA pairing and P+ with the diagonal one, for NANFSMC, ANSMC, PID "
      "and\n"
      "NANFSMC+x over the noise seeds; per channel mean +- std.");
  m.def(
      "qts_linearization_summary",
      [](py::handle s) { return q::linearization_summary(to_setting(s, "qts_linearization_summary()")); },
      py::arg("setting"), "The two lines of the example on the linearization of a setting at its v0.");

  // ---- the published values ----------------------------------------------------------------------------
  py::module_ p =
      m.def_submodule("paper", "The paper's published values (Tables II-V, transients of Sec. IV).");
  py::list cases;
  for (const auto& g : paper::kPidCases) {
    py::dict d;
    d["kp"] = g[0];
    d["ki"] = g[1];
    d["kd"] = g[2];
    cases.append(d);
  }
  p.attr("PID_CASES") = cases;
  p.attr("TABLE3") = published(paper::kTable3);
  p.attr("TABLE4") = published(paper::kTable4);
  p.attr("TABLE5") = published(paper::kTable5);
  p.attr("CONTROLLERS") = py::make_tuple("NANFSMC", "ANSMC", "PID");
  py::list tr;
  const char* names[3] = {"NANFSMC", "ANSMC", "PID"};
  for (const auto& x : paper::kTransients) {
    py::dict d;
    d["benchmark"] = x.benchmark;
    d["t_event_s"] = x.t_event_s;
    d["target"] = x.target;
    d["controller"] = names[x.controller];
    d["peak"] = x.peak;
    d["trough"] = x.trough;
    d["settling_s"] = x.settling_s;
    d["at_least"] = x.at_least;
    tr.append(d);
  }
  p.attr("TRANSIENTS") = tr;
  p.attr("__doc__") =
      "The paper's published values. PID_CASES: Table II gains (kp [V/cm], ki [V/(cm s)], kd [V s/cm]);\n"
      "TABLE3: PID cases 1..7 on benchmark 1; TABLE4 / TABLE5: benchmark 1 / 2 in the order of CONTROLLERS;\n"
      "each a dict of IAE, MAE, ITAE in the paper's units (see the README on their scale). TRANSIENTS: "
      "peak,\n"
      "trough [cm] and settling [s] quoted in Sec. IV.A-B (at_least: 'more than').";
}

}  // namespace nanfsmc::bindings
