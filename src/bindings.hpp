#pragma once
// Helpers shared by the binding sources of nanfsmc._core. Conversion only: every number the
// module computes comes from the C++ headers.
//  - strict conversions of Python values that name the offending argument in TypeError/ValueError;
//  - KeywordTable<P>: the keyword arguments of one parameter struct P (name, unit doc, accessor),
//    used to parse **kwargs over the paper preset, to list them in docstrings, to expose them as
//    read-only properties and as a `params` dict, and to translate ConfigError names back to
//    Python keyword names.
// One bind_*.cpp per area; each exposes a `void bind_xxx(py::module_&)` declared below, so a new
// area (e.g. the MIMO quadruple tank, src/bind_mimo.cpp) is one new file plus one call in module.cpp.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nanfsmc/core/config_error.hpp>
#include <nanfsmc/sim/rig.hpp>
#include <nanfsmc/sim/trace.hpp>

namespace nanfsmc::bindings {

namespace py = pybind11;

void bind_plants(py::module_& m);
void bind_controllers(py::module_& m);
void bind_sim(py::module_& m);
void bind_metrics(py::module_& m);
void bind_study(py::module_& m);
#ifdef NANFSMC_BIND_MIMO
void bind_mimo(py::module_& m);  // src/bind_mimo.cpp (built when the file exists)
#endif

// ---- errors --------------------------------------------------------------------------------------

[[noreturn]] inline void type_error(const std::string& where, const std::string& arg, const std::string& what,
                                    py::handle got) {
  const std::string tname = py::str(py::type::handle_of(got).attr("__name__"));
  throw py::type_error(where + ": argument '" + arg + "' must be " + what + ", got " + tname);
}
[[noreturn]] inline void value_error(const std::string& where, const std::string& arg, const std::string& what) {
  throw py::value_error(where + ": argument '" + arg + "' " + what);
}

inline std::string repr_str(py::handle h) { return py::repr(h).cast<std::string>(); }

// ---- scalar conversions ----------------------------------------------------------------------------

inline bool is_bool(py::handle h) {
  return PyBool_Check(h.ptr()) || py::isinstance(h, py::module_::import("numpy").attr("bool_"));
}

/// A real number: int, float or a NumPy real scalar (not bool, str, complex).
inline double to_double(py::handle h, const std::string& where, const std::string& arg) {
  if (is_bool(h) || PyUnicode_Check(h.ptr()) || PyBytes_Check(h.ptr()) || PyComplex_Check(h.ptr()) ||
      !(PyFloat_Check(h.ptr()) || PyLong_Check(h.ptr()) || py::hasattr(h, "__float__")))
    type_error(where, arg, "a real number", h);
  if (py::isinstance(h, py::module_::import("numpy").attr("complexfloating"))) type_error(where, arg, "a real number", h);
  const double v = PyFloat_AsDouble(h.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    type_error(where, arg, "a real number", h);
  }
  return v;
}

/// An integer: int or a NumPy integer (not bool, not float).
inline long long to_int(py::handle h, const std::string& where, const std::string& arg) {
  if (is_bool(h) || PyFloat_Check(h.ptr()) || !py::hasattr(h, "__index__")) type_error(where, arg, "an integer", h);
  const long long v = PyLong_AsLongLong(py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr())).ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    value_error(where, arg, "is out of range: " + repr_str(h));
  }
  return v;
}

inline bool to_bool(py::handle h, const std::string& where, const std::string& arg) {
  if (!is_bool(h)) type_error(where, arg, "a bool", h);
  return h.cast<bool>();
}

inline std::string to_str(py::handle h, const std::string& where, const std::string& arg) {
  if (!PyUnicode_Check(h.ptr())) type_error(where, arg, "a str", h);
  return h.cast<std::string>();
}

/// A non-empty sequence of integers >= 0 (noise seeds).
inline std::vector<std::uint64_t> to_seeds(py::handle h, const char* where) {
  if (!py::isinstance<py::sequence>(h) || PyUnicode_Check(h.ptr())) type_error(where, "seeds", "a sequence of integers", h);
  std::vector<std::uint64_t> out;
  for (py::handle x : py::reinterpret_borrow<py::sequence>(h)) {
    const long long v = to_int(x, where, "seeds");
    if (v < 0) value_error(where, "seeds", "must hold integers >= 0, got " + std::to_string(v));
    out.push_back(std::uint64_t(v));
  }
  if (out.empty()) value_error(where, "seeds", "must not be empty");
  return out;
}

/// A worker-thread count >= 0 (0: all cores).
inline unsigned to_threads(py::handle h, const char* where) {
  const long long t = to_int(h, where, "threads");
  if (t < 0) value_error(where, "threads", "must be >= 0 (0: all cores), got " + std::to_string(t));
  return unsigned(t);
}

// ---- array conversions ------------------------------------------------------------------------------

inline std::string shape_str(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
  if (a.ndim() > 1) s.pop_back();
  return s + ")";
}

/// Any array-like of real numbers as a float64 C-contiguous array (bool, complex, str, object rejected).
inline py::array_t<double, py::array::c_style> to_real_array(py::handle h, const std::string& where,
                                                           const std::string& arg) {
  if (PyUnicode_Check(h.ptr()) || PyBytes_Check(h.ptr()) || h.is_none() || PyDict_Check(h.ptr()))
    type_error(where, arg, "an array of real numbers", h);
  py::object np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(h);
  } catch (py::error_already_set&) {
    type_error(where, arg, "an array of real numbers", h);
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(where + ": argument '" + arg + "' must be an array of real numbers, got dtype " +
                         py::str(a.dtype()).cast<std::string>());
  return np.attr("ascontiguousarray")(a, py::arg("dtype") = "float64").cast<py::array_t<double, py::array::c_style>>();
}

/// A 1-D real array; `size` < 0: any length.
inline std::vector<double> to_vector(py::handle h, const std::string& where, const std::string& arg, long size = -1) {
  const auto a = to_real_array(h, where, arg);
  if (a.ndim() != 1) value_error(where, arg, "must be 1-D, got shape " + shape_str(a));
  if (size >= 0 && a.shape(0) != size)
    value_error(where, arg, "must have shape (" + std::to_string(size) + ",), got shape " + shape_str(a));
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

/// A rows x cols real matrix.
inline Eigen::MatrixXd to_matrix(py::handle h, const std::string& where, const std::string& arg, long rows, long cols) {
  const auto a = to_real_array(h, where, arg);
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols)
    value_error(where, arg,
                "must have shape (" + std::to_string(rows) + ", " + std::to_string(cols) + "), got shape " + shape_str(a));
  Eigen::MatrixXd m(rows, cols);
  for (long i = 0; i < rows; ++i)
    for (long j = 0; j < cols; ++j) m(i, j) = a.at(i, j);
  return m;
}

/// f applied to a real scalar (-> float) or elementwise to an array-like (-> float64 array, same shape).
template <typename F>
py::object map_real(py::handle h, const std::string& where, const std::string& arg, F f) {
  if (!py::isinstance<py::array>(h) && !py::isinstance<py::sequence>(h)) return py::float_(f(to_double(h, where, arg)));
  const auto a = to_real_array(h, where, arg);
  py::array_t<double> out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
  const double* in = a.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < a.size(); ++i) o[i] = f(in[i]);
  return std::move(out);
}

template <typename Vec>
py::array_t<double> to_numpy(const Vec& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(v.size()); ++i) a.mutable_at(i) = double(v[std::size_t(i)]);
  return a;
}

/// A fixed-size Eigen matrix (real or complex) as a rows x cols NumPy array (a copy).
template <typename M>
py::array_t<typename M::Scalar> to_numpy_matrix(const M& m) {
  py::array_t<typename M::Scalar> a({py::ssize_t(m.rows()), py::ssize_t(m.cols())});
  for (long i = 0; i < long(m.rows()); ++i)
    for (long j = 0; j < long(m.cols()); ++j) a.mutable_at(i, j) = m(i, j);
  return a;
}

inline std::string fmt_number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// ---- keyword tables ---------------------------------------------------------------------------------

template <typename P>
struct Keyword {
  std::string name;                        ///< Python keyword (snake_case)
  std::string doc;                         ///< meaning and unit
  std::vector<std::string> cpp_names;      ///< ConfigError::parameter names it maps to
  std::function<py::object(const P&)> get;
  std::function<void(P&, py::handle, const std::string& where)> set;
  std::string alias_of{};                  ///< another spelling of that keyword (not in `params`)
};

template <typename P>
class KeywordTable {
 public:
  explicit KeywordTable(std::string owner) : owner_(std::move(owner)) {}
  const std::string& owner() const { return owner_; }
  const std::vector<Keyword<P>>& keywords() const { return kw_; }

  /// A real scalar field.
  template <typename Acc>
  KeywordTable& real(const char* name, const char* doc, Acc acc, std::vector<std::string> cpp = {}) {
    kw_.push_back({name, doc, std::move(cpp), [acc](const P& p) { return py::object(py::float_(double(acc(const_cast<P&>(p))))); },
                   [acc, name](P& p, py::handle h, const std::string& w) { acc(p) = to_double(h, w, name); }});
    return *this;
  }
  template <typename Acc>
  KeywordTable& integer(const char* name, const char* doc, Acc acc, std::vector<std::string> cpp = {}) {
    kw_.push_back({name, doc, std::move(cpp), [acc](const P& p) { return py::object(py::int_(acc(const_cast<P&>(p)))); },
                   [acc, name](P& p, py::handle h, const std::string& w) {
                     using T = std::decay_t<decltype(acc(p))>;
                     const long long v = to_int(h, w, name);
                     if (std::is_unsigned_v<T> && v < 0) value_error(w, name, "must be >= 0, got " + std::to_string(v));
                     acc(p) = static_cast<T>(v);
                   }});
    return *this;
  }
  template <typename Acc>
  KeywordTable& flag(const char* name, const char* doc, Acc acc) {
    kw_.push_back({name, doc, {}, [acc](const P& p) { return py::object(py::bool_(acc(const_cast<P&>(p)))); },
                   [acc, name](P& p, py::handle h, const std::string& w) { acc(p) = to_bool(h, w, name); }});
    return *this;
  }
  /// A string choice mapped onto an enum.
  template <typename E, typename Acc>
  KeywordTable& choice(const char* name, const char* doc, Acc acc, std::vector<std::pair<const char*, E>> values) {
    kw_.push_back({name, doc, {},
                   [acc, values](const P& p) {
                     for (const auto& v : values)
                       if (v.second == acc(const_cast<P&>(p))) return py::object(py::str(v.first));
                     return py::object(py::none());
                   },
                   [acc, values, name](P& p, py::handle h, const std::string& w) {
                     const std::string s = to_str(h, w, name);
                     std::string allowed;
                     for (const auto& v : values) {
                       if (s == v.first) { acc(p) = v.second; return; }
                       allowed += (allowed.empty() ? "'" : ", '") + std::string(v.first) + "'";
                     }
                     value_error(w, name, "must be one of " + allowed + ", got '" + s + "'");
                   }});
    return *this;
  }
  /// A fixed-size real vector (Eigen vector or std::array); `broadcast` accepts a scalar too.
  template <typename Acc>
  KeywordTable& vector(const char* name, const char* doc, Acc acc, long size, bool broadcast,
                       std::vector<std::string> cpp = {}) {
    kw_.push_back({name, doc, std::move(cpp),
                   [acc](const P& p) { return py::object(to_numpy(acc(const_cast<P&>(p)))); },
                   [acc, name, size, broadcast](P& p, py::handle h, const std::string& w) {
                     auto& dst = acc(p);
                     using T = std::decay_t<decltype(dst[0])>;
                     if (broadcast && !py::isinstance<py::array>(h) && !py::isinstance<py::sequence>(h)) {
                       const double v = to_double(h, w, name);
                       for (long i = 0; i < size; ++i) dst[i] = T(v);
                       return;
                     }
                     const auto v = to_vector(h, w, name, size);
                     for (long i = 0; i < size; ++i) dst[i] = T(v[std::size_t(i)]);
                   }});
    return *this;
  }
  /// A fixed-size real matrix (Eigen).
  template <typename Acc>
  KeywordTable& matrix(const char* name, const char* doc, Acc acc, std::vector<std::string> cpp = {}) {
    kw_.push_back({name, doc, std::move(cpp),
                   [acc](const P& p) {
                     const auto& m = acc(const_cast<P&>(p));
                     py::array_t<double> a({py::ssize_t(m.rows()), py::ssize_t(m.cols())});
                     for (long i = 0; i < m.rows(); ++i)
                       for (long j = 0; j < m.cols(); ++j) a.mutable_at(i, j) = double(m(i, j));
                     return py::object(a);
                   },
                   [acc, name](P& p, py::handle h, const std::string& w) {
                     auto& m = acc(p);
                     m = to_matrix(h, w, name, m.rows(), m.cols()).template cast<typename std::decay_t<decltype(m)>::Scalar>();
                   }});
    return *this;
  }
  /// Anything else: custom getter and setter.
  KeywordTable& custom(Keyword<P> k) {
    kw_.push_back(std::move(k));
    return *this;
  }

  /// base with every keyword of kw applied; unknown keywords raise TypeError.
  P parse(P base, const py::dict& kw) const {
    const std::string where = owner_ + "()";
    for (const auto& k : kw_)
      if (!k.alias_of.empty() && kw.contains(k.name) && kw.contains(k.alias_of))
        throw py::type_error(where + " got both '" + k.alias_of + "' and '" + k.name + "'; give one of them");
    for (const auto& item : kw) {
      const std::string key = py::str(item.first);
      const Keyword<P>* k = find(key);
      if (!k) {
        throw py::type_error(where + " got an unexpected keyword argument '" + key + "' (valid: " + names() + ")");
      }
      k->set(base, item.second, where);
    }
    return base;
  }

  py::dict to_dict(const P& p) const {
    py::dict d;
    for (const auto& k : kw_)
      if (k.alias_of.empty()) d[py::str(k.name)] = k.get(p);
    return d;
  }

  /// "name: doc (default ...)" lines for the docstring, defaults taken from `defaults`.
  std::string doc(const P& defaults) const {
    std::string s;
    for (const auto& k : kw_) {
      std::string def = repr_str(k.get(defaults));
      if (def.size() > 60) def = "the paper preset";
      s += "    " + k.name + ": " + k.doc + " Default: " + def + ".\n";
    }
    return s;
  }

  std::string names() const {
    std::string s;
    for (const auto& k : kw_) s += (s.empty() ? "" : ", ") + k.name;
    return s;
  }

  /// Python keyword for a ConfigError parameter name (the C++ name when there is none).
  std::string python_name(const char* cpp) const {
    if (!cpp) return "";
    for (const auto& k : kw_) {
      if (k.name == cpp) return k.name;
      for (const auto& c : k.cpp_names)
        if (c == cpp) return k.name;
    }
    return cpp;
  }

  /// Raises ValueError naming the Python keyword when e holds an error.
  void check(const ConfigError& e) const {
    if (e.ok()) return;
    std::string name = python_name(e.parameter);
    if (e.index >= 0) name += "[" + std::to_string(e.index) + "]";
    throw py::value_error(owner_ + "(): invalid argument '" + name + "' = " + fmt_number(e.value) + ": " + e.requirement);
  }

 private:
  const Keyword<P>* find(const std::string& key) const {
    for (const auto& k : kw_)
      if (k.name == key) return &k;
    return nullptr;
  }
  std::string owner_;
  std::vector<Keyword<P>> kw_;
};

/// Exposes every keyword of t as a read-only property of cls, plus `params` (a dict) and
/// `replace(**kwargs)` (a copy with some keywords changed, validated).
template <typename P, typename Cls, typename Validate>
void add_keyword_properties(Cls& cls, const KeywordTable<P>& t, Validate validate) {
  for (const auto& k : t.keywords()) {
    auto get = k.get;
    cls.def_property_readonly(k.name.c_str(), [get](const P& p) { return get(p); }, k.doc.c_str());
  }
  cls.def_property_readonly("params", [&t](const P& p) { return t.to_dict(p); },
                            "Every keyword argument and its value, as a dict (P(**x.params) makes an equal object).");
  cls.def("replace", [&t, validate](const P& p, py::kwargs kw) {
        P q = t.parse(p, kw);
        t.check(validate(q));
        return q;
      }, "A copy with the given keyword arguments changed (validated).");
  cls.def("__repr__", [&t](const P& p) {
    std::string s = t.owner() + "(";
    bool first = true;
    for (const auto& k : t.keywords()) {
      const std::string v = repr_str(k.get(p));
      if (v.size() > 40) continue;
      s += (first ? "" : ", ") + k.name + "=" + v;
      first = false;
    }
    return s + ")";
  });
}

// ---- the rig ---------------------------------------------------------------------------------------

/// Keyword arguments of nanfsmc.Rig (RigConfig<double>); shared by every binding that makes a rig.
inline const KeywordTable<RigConfig<double>>& rig_keywords() {
  using RigP = RigConfig<double>;
  static const KeywordTable<RigP> t = [] {
    KeywordTable<RigP> k("Rig");
    k.real("Ts_s", "sample time Ts [s] (the paper gives none: 100 Hz).", [](RigP& r) -> double& { return r.Ts_s; })
        .integer("substeps", "RK4 steps per sample (>= 1), input held (zero-order hold).", [](RigP& r) -> int& { return r.substeps; })
        .real("delay_s", "transport delay of the measurement [s], rounded to samples.", [](RigP& r) -> double& { return r.delay_s; })
        .real("noise_std", "standard deviation of the Gaussian sensor noise [cm].",
              [](RigP& r) -> double& { return r.noise_std; })
        .integer("seed", "seed of the sensor noise (same seed, same trace, C++ or Python).",
                 [](RigP& r) -> std::uint64_t& { return r.seed; })
        .real("u_min", "lower pump limit [V].", [](RigP& r) -> double& { return r.u_min; })
        .real("u_max", "upper pump limit [V].", [](RigP& r) -> double& { return r.u_max; })
        .integer("record_every", "keep every n-th sample in the trace (>= 1).", [](RigP& r) -> int& { return r.record_every; });
    return k;
  }();
  return t;
}

// ---- traces -----------------------------------------------------------------------------------------

/// Read-only NumPy view on a column of a Trace owned by `owner` (kept alive by the array).
template <typename T>
py::array column_view(const std::vector<T>& col, std::size_t rows, int width, py::handle owner, int width2 = -1) {
  std::vector<py::ssize_t> shape{py::ssize_t(rows)};
  if (width2 >= 0) {  // [rows, width, width2] (per-channel weights)
    if (width > 1) shape.push_back(width);
    shape.push_back(width2);
  } else if (width > 1) {
    shape.push_back(width);
  }
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t s = sizeof(T);
  for (std::size_t i = shape.size(); i-- > 0;) {
    strides[i] = s;
    s *= shape[i];
  }
  if (col.empty()) return py::array(py::dtype::of<T>(), shape, strides);  // e.g. PID weights (N, 0)
  py::array a(py::dtype::of<T>(), shape, strides, col.data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace nanfsmc::bindings
