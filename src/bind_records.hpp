// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One binding template for read-only structs (results, diagnostics, operating points, published
// values): bind_record<T>(m, "Name", "doc", field("x", &T::x, "doc"), ...) makes a class with one
// read-only property per member and a repr of its scalar members. Members are shown as
//   number, bool, str          as such
//   std::vector<real>          a NumPy array (a copy); std::array<real, N> too
//   Eigen                      a read-only NumPy view (a vector also in the repr, as a tuple)
//   std::vector<record>        a list of the records (views kept alive by the owner)
//   Status                     nanfsmc.Status
//   enum with to_string(e)     its word (str)
//   anything else              the bound class of its type (a view kept alive by the owner)
#include <pybind11/typing.h>

#include <nanfsmc/core/status.hpp>

#include <array>
#include <string>
#include <type_traits>
#include <vector>

#include "bindings.hpp"

namespace nanfsmc::bindings {

py::object status_of(Status s);  // nanfsmc.Status (bind_controllers.cpp)

/// One member of a record: its Python name, its pointer and its docstring.
template <typename T, typename M>
struct Member {
  const char* name;
  M T::*ptr;
  const char* doc;
};
template <typename T, typename M>
Member<T, M> field(const char* name, M T::*ptr, const char* doc = "") {
  return {name, ptr, doc};
}

/// The element type of a std::vector or std::array member (void for any other member).
template <typename>
struct element {
  using type = void;
};
template <typename X, typename A>
struct element<std::vector<X, A>> {
  using type = X;
};
template <typename X, std::size_t N>
struct element<std::array<X, N>> {
  using type = X;
};

template <typename M>
constexpr bool is_scalar_member =
    std::is_arithmetic_v<M> || std::is_same_v<M, std::string> || std::is_enum_v<M>;

/// A fixed-size Eigen vector (shown in the repr).
template <typename M, typename = void>
struct is_eigen_vector : std::false_type {};
template <typename M>
struct is_eigen_vector<M, std::enable_if_t<std::is_base_of_v<Eigen::MatrixBase<M>, M>>>
    : std::bool_constant<M::ColsAtCompileTime == 1 && M::RowsAtCompileTime != Eigen::Dynamic &&
                         std::is_floating_point_v<typename M::Scalar>> {};

/// Defines the read-only property of one member (see the table at the top).
template <typename T, typename M>
void def_member(py::class_<T>& cls, const Member<T, M>& f) {
  using E = typename element<M>::type;
  const auto p = f.ptr;
  if constexpr (std::is_same_v<M, Status>) {
    cls.def_property_readonly(
        f.name, [p](const T& t) { return status_of(t.*p); }, f.doc);
  } else if constexpr (std::is_enum_v<M>) {
    cls.def_property_readonly(
        f.name, [p](const T& t) { return std::string(to_string(t.*p)); }, f.doc);
  } else if constexpr (std::is_floating_point_v<E>) {
    cls.def_property_readonly(
        f.name, [p](const T& t) { return to_numpy(t.*p); }, f.doc);
  } else if constexpr (std::is_class_v<E>) {
    cls.def_property_readonly(
        f.name,
        [p](py::object self) {
          py::typing::List<E> l;  // typed: the stubs say list[E]
          for (const auto& x : self.cast<const T&>().*p)
            l.append(py::cast(&x, py::return_value_policy::reference_internal, self));
          return l;
        },
        f.doc);
  } else {
    cls.def_readonly(f.name, p, f.doc);
  }
}

template <typename M>
std::string member_repr(const M& v) {
  if constexpr (std::is_same_v<M, Status>)
    return repr_str(status_of(v));
  else if constexpr (std::is_enum_v<M>)
    return "'" + std::string(to_string(v)) + "'";
  else if constexpr (std::is_same_v<M, bool>)
    return v ? "True" : "False";
  else if constexpr (std::is_floating_point_v<M>)
    return fmt_number(double(v));
  else if constexpr (std::is_arithmetic_v<M>)
    return std::to_string(v);
  else if constexpr (is_eigen_vector<M>::value) {
    std::string s;
    for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt_number(double(v(i)));
    return "(" + s + ")";
  } else
    return "'" + v + "'";
}

/// Binds T as a read-only Python class with one property per member.
template <typename T, typename... M>
py::class_<T> bind_record(py::handle scope, const char* name, const char* doc, Member<T, M>... members) {
  py::class_<T> cls(scope, name, doc);
  (def_member(cls, members), ...);
  cls.def("__repr__", [name, members...](const T& t) {
    std::string s;
    const auto add = [&s](const char* n, const auto& v) {
      using V = std::decay_t<decltype(v)>;
      if constexpr (is_scalar_member<V> || is_eigen_vector<V>::value)  // Status is an enum
        s += (s.empty() ? "" : ", ") + std::string(n) + "=" + member_repr(v);
    };
    (add(members.name, t.*(members.ptr)), ...);
    return std::string(name) + "(" + s + ")";
  });
  return cls;
}

}  // namespace nanfsmc::bindings
