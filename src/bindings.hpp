// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers shared by the binding sources of nanfsmc._core. Conversion only: every number the
// module computes comes from the C++ headers.
//  - strict conversions of Python values that name the offending argument in TypeError/ValueError;
//  - bind_params<P>: a parameter struct bound from its field table (studies/params.hpp), the one
//    declaration of its keywords, docs and checks;
//  - one binding template per concept (controller, MIMO controller, plant, trace) in binding
//    templates (bind_concepts.hpp), so that each class is a few lines.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nanfsmc/core/config_error.hpp>
#include <nanfsmc/presets/quadruple_tank.hpp>
#include <nanfsmc/sim/rig.hpp>
#include <nanfsmc/sim/trace.hpp>
#include <nanfsmc/studies/params.hpp>

namespace nanfsmc::bindings {

namespace py = pybind11;

void bind_plants(py::module_& m);
void bind_controllers(py::module_& m);
void bind_sim(py::module_& m);
void bind_simulate(py::module_& m);
void bind_plant_presets(py::module_& m);
void bind_python_plant(py::module_& m);
void bind_metrics(py::module_& m);
void bind_study(py::module_& m);
void bind_mimo(py::module_& m);
void bind_recording(py::module_& m);
/// Every bound class of m: an object made by __new__ alone raises TypeError on use, and pickling
/// works with every protocol or raises TypeError (bind_guards.cpp). Called once all are bound.
void harden_classes(py::module_& m);

// ---- errors --------------------------------------------------------------------------------------

[[noreturn]] inline void type_error(const std::string& where, const std::string& arg, const std::string& what,
                                    py::handle got) {
  const std::string tname = py::str(py::type::handle_of(got).attr("__name__"));
  throw py::type_error(where + ": argument '" + arg + "' must be " + what + ", got " + tname);
}
[[noreturn]] inline void value_error(const std::string& where, const std::string& arg,
                                     const std::string& what) {
  throw py::value_error(where + ": argument '" + arg + "' " + what);
}

inline std::string repr_str(py::handle h) { return py::repr(h).cast<std::string>(); }
inline py::object numpy(const char* name) { return py::module_::import("numpy").attr(name); }

/// Clears the error a failed conversion left pending. A pending KeyboardInterrupt or SystemExit (not
/// an Exception: Ctrl-C landed while the argument's own __float__/__index__ ran) is raised as it is,
/// never reported as a bad argument.
inline void clear_conversion_error() {
  if (!PyErr_ExceptionMatches(PyExc_Exception)) throw py::error_already_set();
  PyErr_Clear();
}

// ---- scalar conversions ----------------------------------------------------------------------------

inline bool is_bool(py::handle h) { return PyBool_Check(h.ptr()) || py::isinstance(h, numpy("bool_")); }

/// A NumPy array or scalar whose dtype is not one of `kinds` (e.g. "iuf": a 0-d str array has __float__).
inline bool numpy_not_of(py::handle h, const char* kinds) {
  if (!py::isinstance<py::array>(h) && !py::isinstance(h, numpy("generic"))) return false;
  const char kind = py::dtype::from_args(h.attr("dtype")).kind();
  return std::string(kinds).find(kind) == std::string::npos;
}

/// A real number: int, float or a NumPy real scalar or 0-d array (not bool, str, bytes, complex).
inline double to_double(py::handle h, const std::string& where, const std::string& arg) {
  if (PyFloat_CheckExact(h.ptr())) return PyFloat_AS_DOUBLE(h.ptr());  // the common case, at once
  const bool real = !is_bool(h) && !PyComplex_Check(h.ptr()) && !numpy_not_of(h, "iuf") &&
                    !PyUnicode_Check(h.ptr()) && !PyBytes_Check(h.ptr()) &&
                    (PyFloat_Check(h.ptr()) || PyLong_Check(h.ptr()) || py::hasattr(h, "__float__"));
  const double v = real ? PyFloat_AsDouble(h.ptr()) : 0.0;
  if (!real || PyErr_Occurred()) {
    if (PyErr_Occurred()) clear_conversion_error();
    type_error(where, arg, "a real number", h);
  }
  return v;
}

/// h as a Python int: an int or a NumPy integer (not bool, not float, not a non-integer array).
inline py::int_ to_pyint(py::handle h, const std::string& where, const std::string& arg) {
  if (is_bool(h) || PyFloat_Check(h.ptr()) || numpy_not_of(h, "iu") || !py::hasattr(h, "__index__"))
    type_error(where, arg, "an integer", h);
  PyObject* i = PyNumber_Index(h.ptr());
  if (!i) {
    clear_conversion_error();
    type_error(where, arg, "an integer", h);
  }
  return py::reinterpret_steal<py::int_>(i);
}

/// An integer: int or a NumPy integer (not bool, not float).
inline long long to_int(py::handle h, const std::string& where, const std::string& arg) {
  const py::int_ i = to_pyint(h, where, arg);
  const long long v = PyLong_AsLongLong(i.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    value_error(where, arg, "is out of range: " + repr_str(i));
  }
  return v;
}

/// An integer as an exact field Value (-2^64 < v < 2^64); false when it needs more bits.
inline bool to_exact(const py::int_& i, studies::Value& out) {
  int overflow = 0;
  const long long s = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow == 0 && !PyErr_Occurred()) {
    out = studies::Value::exact(s < 0 ? 0 - static_cast<unsigned long long>(s) : static_cast<unsigned long long>(s), s < 0);
    return true;
  }
  PyErr_Clear();
  const bool negative = overflow < 0;
  const py::object m = negative ? py::reinterpret_steal<py::object>(PyNumber_Negative(i.ptr())) : py::object(i);
  const unsigned long long u = PyLong_AsUnsignedLongLong(m.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    return false;
  }
  out = studies::Value::exact(u, negative);
  return true;
}

constexpr const char* kUint64Range = "0..18446744073709551615";

/// An unsigned 64-bit integer (a noise seed): 0 .. 2^64 - 1, exactly.
inline std::uint64_t to_uint64(py::handle h, const std::string& where, const std::string& arg) {
  const py::int_ i = to_pyint(h, where, arg);
  const unsigned long long v = PyLong_AsUnsignedLongLong(i.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    value_error(where, arg, "is out of range: " + repr_str(i) + " (" + kUint64Range + ")");
  }
  return std::uint64_t(v);
}

inline std::string to_str(py::handle h, const std::string& where, const std::string& arg) {
  if (!PyUnicode_Check(h.ptr())) type_error(where, arg, "a str", h);
  return h.cast<std::string>();
}

/// The value of `choices` whose word h is (a str), e.g. 'P-' of {{"P-", minimum_phase}, ...}.
template <typename E>
E to_word(py::handle h, const std::string& where, const char* arg,
          const std::vector<std::pair<const char*, E>>& choices) {
  const std::string s = to_str(h, where, arg);
  std::string allowed;
  for (const auto& c : choices) {
    if (s == c.first) return c.second;
    allowed += (allowed.empty() ? "'" : ", '") + std::string(c.first) + "'";
  }
  value_error(where, arg, "must be one of " + allowed + ", got '" + s + "'");
}
inline QtsSetting to_setting(py::handle h, const std::string& where) {
  return to_word<QtsSetting>(h, where, "setting",
                             {{"P-", QtsSetting::minimum_phase}, {"P+", QtsSetting::nonminimum_phase}});
}

/// A non-empty sequence of integers >= 0 (noise seeds).
inline std::vector<std::uint64_t> to_seeds(py::handle h, const char* where) {
  if (!py::isinstance<py::sequence>(h) || PyUnicode_Check(h.ptr()))
    type_error(where, "seeds", "a sequence of integers", h);
  std::vector<std::uint64_t> out;
  for (py::handle x : py::reinterpret_borrow<py::sequence>(h)) out.push_back(to_uint64(x, where, "seeds"));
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

inline std::string shape_str(const py::array& a) { return repr_str(a.attr("shape")); }
/// A number rather than an array-like (where a number may stand for every element).
inline bool is_scalar(py::handle h) {
  return !py::isinstance<py::array>(h) && !py::isinstance<py::sequence>(h);
}

/// Any array-like of numbers as a C-contiguous array of T: float64 (real numbers only) or complex128
/// (complex numbers too). bool, str and object arrays are rejected.
template <typename T>
py::array_t<T, py::array::c_style> to_array(py::handle h, const std::string& where, const std::string& arg) {
  constexpr bool complex = !std::is_floating_point_v<T>;
  const char* what = complex ? "an array of complex numbers" : "an array of real numbers";
  if (PyUnicode_Check(h.ptr()) || PyBytes_Check(h.ptr()) || h.is_none() || PyDict_Check(h.ptr()))
    type_error(where, arg, what, h);
  py::array a;
  try {
    a = numpy("asarray")(h);
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_Exception)) throw;  // KeyboardInterrupt inside asarray stays one
    type_error(where, arg, what, h);
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && !(complex && kind == 'c'))
    throw py::type_error(where + ": argument '" + arg + "' must be " + what + ", got dtype " +
                         py::str(a.dtype()).cast<std::string>());
  return numpy("ascontiguousarray")(a, py::arg("dtype") = complex ? "complex128" : "float64")
      .template cast<py::array_t<T, py::array::c_style>>();
}
inline py::array_t<double, py::array::c_style> to_real_array(py::handle h, const std::string& where,
                                                             const std::string& arg) {
  return to_array<double>(h, where, arg);
}

/// A real array of the given shape (ValueError naming both shapes otherwise).
inline py::array_t<double, py::array::c_style> to_shaped(py::handle h, const std::string& where,
                                                         const std::string& arg,
                                                         const std::vector<py::ssize_t>& shape) {
  const auto a = to_real_array(h, where, arg);
  if (std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()) != shape)
    value_error(where, arg,
                "must have shape " + repr_str(py::tuple(py::cast(shape))) + ", got shape " + shape_str(a));
  return a;
}

/// A 1-D real array; `size` < 0: any length.
inline std::vector<double> to_vector(py::handle h, const std::string& where, const std::string& arg,
                                     long size = -1) {
  auto a = to_real_array(h, where, arg);
  if (a.ndim() != 1) value_error(where, arg, "must be 1-D, got shape " + shape_str(a));
  if (size >= 0) a = to_shaped(a, where, arg, {size});
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

/// A real vector of N entries; broadcast: a number gives every entry.
template <int N>
Eigen::Matrix<double, N, 1> to_fixed_vec(py::handle h, const std::string& where, const char* arg,
                                         bool broadcast = false) {
  if (broadcast && is_scalar(h)) return Eigen::Matrix<double, N, 1>::Constant(to_double(h, where, arg));
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(to_vector(h, where, arg, N).data());
}

/// A rows x cols real matrix.
inline Eigen::MatrixXd to_matrix(py::handle h, const std::string& where, const std::string& arg, long rows,
                                 long cols) {
  const auto a = to_shaped(h, where, arg, {rows, cols});
  return Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(a.data(), rows, cols);
}

/// f applied to a real scalar (-> float) or elementwise to an array-like (-> float64 array, same shape).
template <typename F>
py::object map_real(py::handle h, const std::string& where, const std::string& arg, F f) {
  if (is_scalar(h)) return py::float_(f(to_double(h, where, arg)));
  const auto a = to_real_array(h, where, arg);
  py::array_t<double> out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
  for (py::ssize_t i = 0; i < a.size(); ++i) out.mutable_data()[i] = f(a.data()[i]);
  return std::move(out);
}

/// A vector of numbers as a 1-D float64 array (a copy).
template <typename Vec>
py::array_t<double> to_numpy(const Vec& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  for (py::ssize_t i = 0; i < a.size(); ++i) a.mutable_at(i) = double(v[std::size_t(i)]);
  return a;
}

inline std::string fmt_number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

/// A real number that is finite and > 0 (a duration, a time scale).
inline double to_positive_double(py::handle h, const std::string& where, const std::string& arg) {
  const double v = to_double(h, where, arg);
  if (!(std::isfinite(v) && v > 0)) value_error(where, arg, "must be finite and > 0, got " + fmt_number(v));
  return v;
}

// ---- parameters: one declaration, the field tables of nanfsmc::studies ------------------------------
// A parameter struct P is bound from its FieldTable<P> (studies/params.hpp): the keyword arguments
// of the constructor, their type checks, the docstring, the read-only properties, `params`,
// `replace`, `repr` and `inspect.signature` all follow from that one table.

namespace st = nanfsmc::studies;
using st::FieldKind;

/// Python enums made from the words of choice fields ("form" -> AdaptationForm), by field name.
inline py::dict& choice_enums() {
  static py::dict* d = new py::dict();  // lives as long as the interpreter (never destroyed)
  return *d;
}
/// Registers `cls_name` as a str-valued Python Enum of the words of choice field `field`.
template <typename P>
void bind_choice(py::module_& m, const char* cls_name, const st::FieldTable<P>& t, const char* field,
                 const char* doc) {
  py::list members;
  for (const auto& w : t.find(field)->words) members.append(py::make_tuple(w, w));
  py::object e =
      py::module_::import("enum").attr("Enum")(cls_name, members, py::arg("module") = "nanfsmc._core",
                                               py::arg("type") = py::type::handle_of(py::str()));
  e.attr("__doc__") = doc;
  m.attr(cls_name) = e;
  choice_enums()[field] = e;
}

/// A C++ parameter name as the keyword (a flattened field name) the user wrote: itself, or the one
/// keyword ending in "_" + name (a member of a nested struct validated on its own: the guard's
/// measurement_max is the keyword guard_measurement_max). Names without '_' or '.' stay.
using Keywords = std::vector<std::string>;
inline std::string keyword_of(std::string name, const Keywords& keywords) {
  for (auto& ch : name)
    if (ch == '.') ch = '_';  // startup.Q_inv -> startup_Q_inv: the field tables' flattening
  if (keywords.empty() || name.find('_') == std::string::npos) return name;
  const std::string* hit = nullptr;
  for (const auto& k : keywords) {
    if (k == name) return name;
    if (k.size() > name.size() && k.compare(k.size() - name.size() - 1, std::string::npos, "_" + name) == 0) {
      if (hit) return name;  // ambiguous
      hit = &k;
    }
  }
  return hit ? *hit : name;
}
/// text with every parameter name in it written as its keyword ("must be > measurement_min").
inline std::string keywords_in(const std::string& text, const Keywords& keywords) {
  std::string out, word;
  const auto flush = [&] {
    out += word.find('_') != std::string::npos ? keyword_of(word, keywords) : word;
    word.clear();
  };
  for (const char ch : text) {
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') {
      word += ch;
    } else {
      flush();
      out += ch;
    }
  }
  flush();
  return out;
}
template <typename P>
Keywords keywords_of(const st::FieldTable<P>& t) {
  Keywords k;
  for (const auto& f : t.fields()) k.push_back(f.name);
  return k;
}

inline std::string config_name(const ConfigError& e, const Keywords& keywords = {}) {
  std::string name = keyword_of(e.parameter ? e.parameter : "", keywords);
  if (e.index >= 0) name += "[" + std::to_string(e.index) + "]";
  if (e.channel >= 0) name = "channel[" + std::to_string(e.channel) + "]." + name;
  return name;
}
/// Raises ValueError naming the keyword when e holds an error ("invalid <what> 'k1' = -1: ...");
/// keywords: the field names, for the C++ names of nested members.
inline void check(const ConfigError& e, const std::string& owner, const std::string& what = "()",
                  const std::string& word = ": invalid argument '", const Keywords& keywords = {}) {
  if (e.ok()) return;
  throw py::value_error(owner + what + word + config_name(e, keywords) + "' = " + fmt_number(e.value) + ": " +
                        keywords_in(e.requirement, keywords));
}

/// The NumPy shape of an array field: (size,) or (rows, size / rows).
template <typename P>
std::vector<py::ssize_t> field_shape(const st::Field<P>& f) {
  if (f.rows > 1) return {f.rows, f.size / f.rows};
  return {f.size};
}

/// Sets field f of p from the Python value h (type-checked; the table checks the value).
template <typename P>
void set_field(const st::Field<P>& f, P& p, py::handle h, const std::string& where) {
  const std::string& n = f.name;
  const auto apply = [&](int i, const st::Value& v) {
    const std::string e = f.set(p, i, v);
    if (!e.empty()) value_error(where, n, e);
  };
  if (f.kind == FieldKind::integer) {
    const py::int_ i = to_pyint(h, where, n);
    st::Value v;
    if (!to_exact(i, v)) value_error(where, n, "is out of range: " + repr_str(i) + " (" + f.range + ")");
    apply(-1, v);  // exactly: the table checks the range of the member's type
  } else if (f.kind == FieldKind::flag) {
    if (!is_bool(h)) type_error(where, n, "a bool", h);
    apply(-1, h.cast<bool>() ? 1.0 : 0.0);
  } else if (f.kind == FieldKind::choice) {
    if (!PyUnicode_Check(h.ptr())) type_error(where, n, "a str (or nanfsmc enum member)", h);
    apply(-1, st::Value(h.cast<std::string>()));  // a str-valued enum member is a str
  } else if (f.kind == FieldKind::array && !is_scalar(h)) {
    const auto a = to_shaped(h, where, n, field_shape(f));
    for (int i = 0; i < f.size; ++i) apply(i, a.data()[i]);
  } else {
    apply(-1, to_double(h, where, n));  // a real (or derived) field, or a number for every element
  }
}

template <typename P>
py::object get_field(const st::Field<P>& f, const P& p) {
  const st::Value v = f.get(p, 0);
  const double x = v.number;
  switch (f.kind) {
    case FieldKind::integer: {  // exactly (a seed may be any uint64)
      if (!v.is_integer) return py::int_((long long)x);
      py::int_ m = py::reinterpret_steal<py::int_>(PyLong_FromUnsignedLongLong(v.magnitude));
      return v.negative ? py::reinterpret_steal<py::object>(PyNumber_Negative(m.ptr())) : py::object(m);
    }
    case FieldKind::flag: return py::bool_(x != 0);
    case FieldKind::choice: {
      py::str w(f.get(p, 0).word);
      return choice_enums().contains(f.name) ? choice_enums()[py::str(f.name)](w) : py::object(w);
    }
    case FieldKind::array: {
      py::array_t<double> a(field_shape(f));
      for (int i = 0; i < f.size; ++i) a.mutable_data()[i] = f.get(p, i).number;
      return std::move(a);
    }
    default: return py::float_(x);
  }
}

/// base with every keyword of kw applied (None for a derived keyword: not given).
template <typename P>
P parse_kwargs(const st::FieldTable<P>& t, P base, const py::dict& kw, const std::string& owner) {
  const std::string where = owner + "()";
  for (const auto& f : t.fields())
    if (!f.writes.empty() && kw.contains(f.name) && !kw[py::str(f.name)].is_none() && kw.contains(f.writes))
      throw py::type_error(where + " got both '" + f.writes + "' and '" + f.name + "'; give one of them");
  for (const auto& [k, v] : kw) {
    const std::string key = py::str(k);
    const st::Field<P>* f = t.find(key);
    if (!f)
      throw py::type_error(where + " got an unexpected keyword argument '" + key + "' (valid: " + t.names() +
                           ")");
    if (f->kind != FieldKind::derived || !v.is_none()) set_field(*f, base, v, where);
  }
  return base;
}

/// base with kw applied, then validated (a Python constructor's, replace()'s and unpickling's).
template <typename P, typename Validate>
P make_params(const st::FieldTable<P>& t, P base, const py::dict& kw, const std::string& owner,
              Validate validate) {
  P p = parse_kwargs(t, std::move(base), kw, owner);
  check(validate(p), owner, "()", ": invalid argument '", keywords_of(t));
  return p;
}

template <typename P>
py::dict to_dict(const st::FieldTable<P>& t, const P& p) {
  py::dict d;
  for (const auto& f : t.fields())
    if (f.kind != FieldKind::derived) d[py::str(f.name)] = get_field(f, p);
  return d;
}

template <typename P>
std::string kwargs_doc(const st::FieldTable<P>& t, const P& defaults) {
  std::string s;
  for (const auto& f : t.fields()) {
    std::string def = f.kind == FieldKind::derived ? "None" : repr_str(get_field(f, defaults));
    const std::string range = f.bounds.declared ? ". Range: " + f.bounds.text() : "";
    s += "    " + f.name + ": " + f.doc + range + ". Default: " + (def.size() > 60 ? "the preset" : def) + ".\n";
  }
  return s;
}

/// "Owner(k1=0.1, ...)": every scalar field (arrays are shown by their size).
template <typename P>
std::string params_repr(const st::FieldTable<P>& t, const P& p, const std::string& owner) {
  std::string s;
  for (const auto& f : t.fields()) {
    if (f.kind == FieldKind::derived) continue;
    const std::string v = f.kind == FieldKind::array    ? "<" + std::to_string(f.size) + " values>"
                          : f.kind == FieldKind::choice ? "'" + f.get(p, 0).word + "'"
                                                        : repr_str(get_field(f, p));
    s += (s.empty() ? "" : ", ") + f.name + "=" + v;
  }
  return owner + "(" + s + ")";
}

/// The values of every field of p as a tuple of numbers and words (arrays element by element).
template <typename P>
py::tuple params_key(const st::FieldTable<P>& t, const P& p) {
  py::list out;
  for (const auto& f : t.fields()) {
    if (f.kind == FieldKind::derived) continue;
    if (f.kind == FieldKind::integer || f.kind == FieldKind::choice) {
      out.append(get_field(f, p));
      continue;
    }
    for (int i = 0; i < f.size; ++i) out.append(py::float_(f.get(p, i).number));
  }
  return py::tuple(out);
}
/// a == b when their params are equal (type(x)(**x.params) == x); a hash consistent with it (the
/// objects are immutable: replace() makes a new one).
template <typename P, typename Cls>
void def_equality(Cls& cls, const st::FieldTable<P>& t) {
  cls.def(
      "__eq__",
      [&t](const P& a, py::object b) -> py::object {
        if (!py::isinstance<P>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(params_key(t, a).equal(params_key(t, b.cast<const P&>())));
      },
      py::arg("other"), py::is_operator());
  cls.def("__hash__", [&t](const P& a) { return py::hash(params_key(t, a)); });
}

/// cls.__signature__: keyword-only parameters with the preset's defaults (inspect.signature(cls)).
template <typename P, typename Cls>
void set_signature(Cls& cls, const st::FieldTable<P>& t, const P& defaults, py::list extra = py::list()) {
  py::object inspect = py::module_::import("inspect");
  py::object Param = inspect.attr("Parameter");
  for (const auto& f : t.fields()) {
    const py::object def = f.kind == FieldKind::derived ? py::none() : get_field(f, defaults);
    extra.append(Param(f.name, Param.attr("KEYWORD_ONLY"), py::arg("default") = def));
  }
  cls.attr("__signature__") = inspect.attr("Signature")(extra);
}

/// Binds a parameter struct P as a Python class: P(**kwargs) over preset(), read-only properties
/// named after the fields, `params`, `replace(**kwargs)`, repr, pickle and inspect.signature.
template <typename P, typename Validate>
py::class_<P> bind_params(py::module_& m, const char* name, const char* what, const st::FieldTable<P>& t,
                          P (*preset)(), Validate validate) {
  const std::string doc =
      std::string(what) + "\n\nKeyword arguments (defaults: the preset):\n" + kwargs_doc(t, preset());
  py::class_<P> cls(m, name, doc.c_str());
  const std::string owner = name;
  const auto make = [&t, preset, validate, owner](const py::dict& k) {
    return make_params(t, preset(), k, owner, validate);
  };
  cls.def(py::init([make](py::kwargs k) { return make(k); }));
  for (const auto& f : t.fields())
    if (f.kind != FieldKind::derived)
      cls.def_property_readonly(
          f.name.c_str(), [&f](const P& p) { return get_field(f, p); }, f.doc.c_str());
  cls.def_property_readonly(
      "params", [&t](const P& p) { return to_dict(t, p); },
      "Every keyword argument and its value, as a dict (type(x)(**x.params) makes an equal object).");
  cls.def(
      "replace",
      [&t, validate, owner](const P& p, py::kwargs kw) { return make_params(t, p, kw, owner, validate); },
      "A copy with the given keyword arguments changed (validated).");
  cls.def("__repr__", [&t, owner](const P& p) { return params_repr(t, p, owner); });
  cls.def(py::pickle([&t](const P& p) { return to_dict(t, p); }, make));
  def_equality(cls, t);
  set_signature(cls, t, preset());
  return cls;
}

// ---- traces -----------------------------------------------------------------------------------------

/// Read-only NumPy view on a column of a Trace owned by `owner` (kept alive by the array).
template <typename T>
py::array column_view(const std::vector<T>& col, std::size_t rows, int width, py::handle owner,
                      int width2 = -1) {
  std::vector<py::ssize_t> shape{py::ssize_t(rows)};
  if (width > 1) shape.push_back(width);                         // [rows, width(, width2)]
  if (width2 >= 0) shape.push_back(width2);                      // per-channel weights
  if (col.empty()) return py::array(py::dtype::of<T>(), shape);  // e.g. PID weights (N, 0)
  py::array a(py::dtype::of<T>(), shape, col.data(), owner);     // C-contiguous strides
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace nanfsmc::bindings
