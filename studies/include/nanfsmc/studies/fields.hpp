// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Named parameters: the vocabulary of a run spec. A FieldTable<P> lists the fields of one
// parameter struct P by the name of its C++ member (nested members flattened with '_', e.g.
// `startup_Q_inv` for `startup.Q_inv`), with a one-line doc, and sets or reads them from a
// Value (a number, or a word for a choice). Array fields take an element (`rho[3]`) or a number
// broadcast to every element (`rho`). Every setter checks what it converts: an integer field
// refuses a fraction or a value outside its type, so nothing is truncated or wrapped.
//
// Desktop code (strings, std::function): it configures studies, never the control step.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace nanfsmc::studies {

/// A parameter value in a spec: a number, a bool (number 0/1; only a flag takes it), an exact
/// integer (number holds it rounded; an integer field takes it exactly: seeds up to 2^64 - 1) or a
/// word (a choice, e.g. "clamping").
struct Value {
  double number = 0;
  std::string word;
  bool is_word = false;
  bool is_bool = false;
  bool is_integer = false;      ///< exact: -magnitude when negative, else magnitude
  bool negative = false;
  std::uint64_t magnitude = 0;
  Value() = default;
  Value(double x) : number(x) {}  // NOLINT: implicit on purpose, {"rig.delay_s", 1.75}
  Value(int x) : Value(exact(x < 0 ? 0 - std::uint64_t(x) : std::uint64_t(x), x < 0)) {}  // NOLINT
  Value(bool b) : number(b ? 1.0 : 0.0), is_bool(true) {}  // NOLINT
  Value(const char* w) : word(w), is_word(true) {}         // NOLINT
  Value(std::string w) : word(std::move(w)), is_word(true) {}  // NOLINT
  /// The integer -magnitude (negative) or magnitude, exactly.
  static Value exact(std::uint64_t magnitude, bool negative = false) {
    Value v(negative ? -double(magnitude) : double(magnitude));
    v.is_integer = true;
    v.negative = negative && magnitude != 0;
    v.magnitude = magnitude;
    return v;
  }
  std::string text() const;  ///< the word, true / false, the exact integer, or the number (%.17g)
};

/// What a field holds (front-ends convert and type-check by it: Python keywords, stubs).
enum class FieldKind { real, integer, flag, choice, array, derived };

/// The admissible interval of a real field (each element of an array field), as the owner's
/// configuration check (validate() / configure(), the ConfigError rules of the core) accepts it
/// field by field: lo..hi, each end closed or open; an infinite end that is closed admits that
/// infinity. NaN is never admissible. Rules that tie fields together (u_min < u_max, a product that
/// must not overflow) stay the owner's whole-configuration check. tests/studies/test_field_bounds.cpp
/// holds every declared interval against the owner's check.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;      ///< lo itself is refused
  bool hi_open = true;      ///< hi itself is refused
  bool increasing = false;  ///< array fields: each element must also exceed the one before
  bool declared = false;    ///< false: no interval declared (the field's doc says what holds)

  static constexpr double inf = std::numeric_limits<double>::infinity();
  static Bounds of(double lo, bool lo_open, double hi, bool hi_open) { return {lo, hi, lo_open, hi_open, false, true}; }
  static Bounds positive() { return of(0, true, inf, true); }       ///< (0, inf): finite and > 0
  static Bounds non_negative() { return of(0, false, inf, true); }  ///< [0, inf): finite and >= 0
  static Bounds finite() { return of(-inf, true, inf, true); }      ///< (-inf, inf)
  static Bounds not_nan() { return of(-inf, false, inf, false); }   ///< [-inf, inf]
  /// The same interval whose array elements must also increase strictly.
  Bounds strictly_increasing() const {
    Bounds b = *this;
    b.increasing = true;
    return b;
  }
  /// True when x lies in the interval (the elements' order aside).
  bool contains(double x) const {
    if (std::isnan(x)) return false;
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  /// Interval notation, e.g. "(0, inf)", "[0, 1]", "(0, inf]" (", strictly increasing" for an
  /// ordered array); "" when none is declared.
  std::string text() const;
};

template <typename P>
struct Field {
  std::string name;  ///< spec key within its section (C++ member name)
  std::string doc;   ///< meaning and unit
  int size = 1;      ///< > 1: an array field (element keys name[i])
  /// Sets element `index` (-1: every element) from v; returns "" or what is wrong with v.
  std::function<std::string(P&, int index, const Value& v)> set;
  /// Reads element `index` (0 for scalars).
  std::function<Value(const P&, int index)> get;
  FieldKind kind = FieldKind::derived;  ///< derived: writes other fields (rho2 -> rho), not a member itself
  int rows = 1;                         ///< array fields: a rows x (size / rows) matrix, row-major
  std::vector<std::string> words{};     ///< choice fields: the allowed words
  std::string writes{};                 ///< derived fields: the field it sets (rho2 -> "rho")
  std::string range{};                  ///< integer fields: the values of the member's type, "lo..hi"
  Bounds bounds{};                      ///< real and array fields: the admissible interval
};

namespace detail {
std::string format_number(double v);
template <typename E>
std::vector<std::string> choice_words(const std::vector<std::pair<const char*, E>>& w) {
  std::vector<std::string> out;
  for (const auto& x : w) out.emplace_back(x.first);
  return out;
}
/// Splits "name[3]" into ("name", 3); "name" into ("name", -1); ("", -2) when malformed.
std::pair<std::string, int> split_index(const std::string& key);
}  // namespace detail

template <typename P>
class FieldTable {
 public:
  explicit FieldTable(std::string owner) : owner_(std::move(owner)) {}
  const std::string& owner() const { return owner_; }
  const std::vector<Field<P>>& fields() const { return fields_; }

  /// A real scalar member, admissible within `bounds` (see Bounds).
  template <typename Acc>
  FieldTable& real(const char* name, const char* doc, Acc acc, Bounds bounds = {}) {
    fields_.push_back({name, doc, 1,
                       [acc](P& p, int, const Value& v) -> std::string {
                         if (v.is_word) return "must be a number, got '" + v.word + "'";
                         using T = std::decay_t<decltype(acc(p))>;
                         if (std::isfinite(v.number) && std::fabs(v.number) > double(std::numeric_limits<T>::max()))
                           return "is out of range of its type: " + detail::format_number(v.number);
                         acc(p) = static_cast<T>(v.number);
                         return {};
                       },
                       [acc](const P& p, int) { return Value(double(acc(const_cast<P&>(p)))); }, FieldKind::real, 1, {}, {}, {},
                       bounds});
    return *this;
  }
  /// An integer member (int, std::uint64_t, ...): whole numbers within the type's range only, an
  /// exact integer Value exactly (a double only up to 2^53 is).
  template <typename Acc>
  FieldTable& integer(const char* name, const char* doc, Acc acc) {
    using T = std::decay_t<decltype(acc(std::declval<P&>()))>;
    using L = std::numeric_limits<T>;
    static_assert(L::is_integer && L::digits <= 64, "an integer field holds an integer of at most 64 bits");
    const std::string range = std::to_string(L::lowest()) + ".." + std::to_string(L::max());
    fields_.push_back({name, doc, 1,
                       [acc, range](P& p, int, const Value& v) -> std::string {
                         if (v.is_word) return "must be an integer, got '" + v.word + "'";
                         if (v.is_bool) return "must be an integer, got a bool (" + v.text() + ")";
                         const std::string out_of_range = "is out of range: " + v.text() + " (" + range + ")";
                         if (v.is_integer) {
                           // T's values: -(max + 1) .. max (signed), 0 .. max (unsigned)
                           const std::uint64_t max = std::uint64_t(L::max());
                           if (v.negative ? !(L::is_signed && v.magnitude - 1 <= max) : v.magnitude > max) return out_of_range;
                           if constexpr (L::is_signed)
                             acc(p) = v.negative ? T(-std::int64_t(v.magnitude - 1) - 1) : T(v.magnitude);
                           else
                             acc(p) = T(v.magnitude);
                           return {};
                         }
                         const double x = v.number;
                         if (!(std::floor(x) == x)) return "must be an integer, got " + detail::format_number(x);
                         // 2^digits is exact in double (max rounds up to it for 64-bit types)
                         if (x < double(L::lowest()) || x >= std::ldexp(1.0, L::digits)) return out_of_range;
                         acc(p) = static_cast<T>(x);
                         return {};
                       },
                       [acc](const P& p, int) {
                         const T x = acc(const_cast<P&>(p));
                         if constexpr (L::is_signed)
                           if (x < 0) return Value::exact(std::uint64_t(-(x + 1)) + 1, true);
                         return Value::exact(std::uint64_t(x));
                       },
                       FieldKind::integer, 1, {}, {}, range});
    return *this;
  }
  /// A bool member (0 or 1).
  template <typename Acc>
  FieldTable& flag(const char* name, const char* doc, Acc acc) {
    fields_.push_back({name, doc, 1,
                       [acc](P& p, int, const Value& v) -> std::string {
                         if (v.is_word || (v.number != 0 && v.number != 1)) return "must be 0 or 1 (false or true), got " + v.text();
                         acc(p) = v.number != 0;
                         return {};
                       },
                       [acc](const P& p, int) { return Value(acc(const_cast<P&>(p)) ? 1.0 : 0.0); }, FieldKind::flag});
    return *this;
  }
  /// An enum member given by a word.
  template <typename E, typename Acc>
  FieldTable& choice(const char* name, const char* doc, Acc acc, std::vector<std::pair<const char*, E>> words) {
    fields_.push_back({name, doc, 1,
                       [acc, words](P& p, int, const Value& v) -> std::string {
                         std::string allowed;
                         for (const auto& w : words) {
                           if (v.is_word && v.word == w.first) { acc(p) = w.second; return {}; }
                           allowed += (allowed.empty() ? "'" : ", '") + std::string(w.first) + "'";
                         }
                         return "must be one of " + allowed + ", got " + (v.is_word ? "'" + v.word + "'" : v.text());
                       },
                       [acc, words](const P& p, int) {
                         for (const auto& w : words)
                           if (w.second == acc(const_cast<P&>(p))) return Value(w.first);
                         return Value("?");
                       }, FieldKind::choice, 1, detail::choice_words(words)});
    return *this;
  }
  /// A fixed-size real array member (Eigen vector or std::array), each element within `bounds`.
  template <typename Acc>
  FieldTable& array(const char* name, const char* doc, int size, Acc acc, Bounds bounds = {}) {
    fields_.push_back({name, doc, size,
                       [acc, size](P& p, int i, const Value& v) -> std::string {
                         if (v.is_word) return "must be a number, got '" + v.word + "'";
                         auto& a = acc(p);
                         using T = std::decay_t<decltype(a[0])>;
                         for (int k = (i < 0 ? 0 : i); k < (i < 0 ? size : i + 1); ++k) a[k] = T(v.number);
                         return {};
                       },
                       [acc](const P& p, int i) { return Value(double(acc(const_cast<P&>(p))[i])); }, FieldKind::array, 1, {}, {},
                       {}, bounds});
    return *this;
  }
  /// A fixed-size real matrix member (Eigen), elements row-major: name[r * cols + c], each within `bounds`.
  template <typename Acc>
  FieldTable& matrix(const char* name, const char* doc, int rows, int cols, Acc acc, Bounds bounds = {}) {
    fields_.push_back({name, doc, rows * cols,
                       [acc, rows, cols](P& p, int i, const Value& v) -> std::string {
                         if (v.is_word) return "must be a number, got '" + v.word + "'";
                         auto& m = acc(p);
                         using T = std::decay_t<decltype(m(0, 0))>;
                         for (int k = (i < 0 ? 0 : i); k < (i < 0 ? rows * cols : i + 1); ++k) m(k / cols, k % cols) = T(v.number);
                         return {};
                       },
                       [acc, cols](const P& p, int i) { return Value(double(acc(const_cast<P&>(p))(i / cols, i % cols))); },
                       FieldKind::array, rows, {}, {}, {}, bounds});
    return *this;
  }
  /// Anything else.
  FieldTable& custom(Field<P> f) {
    fields_.push_back(std::move(f));
    return *this;
  }
  /// Every field of `other` (a table of a member struct M), reached through acc(P&) -> M&.
  template <typename M, typename Acc>
  FieldTable& include(const FieldTable<M>& other, Acc acc) {
    for (const auto& f : other.fields()) {
      auto set = f.set;
      auto get = f.get;
      fields_.push_back({f.name, f.doc, f.size, [set, acc](P& p, int i, const Value& v) { return set(acc(p), i, v); },
                         [get, acc](const P& p, int i) { return get(acc(const_cast<P&>(p)), i); }, f.kind, f.rows, f.words,
                         f.writes, f.range, f.bounds});
    }
    return *this;
  }

  const Field<P>* find(const std::string& name) const {
    for (const auto& f : fields_)
      if (f.name == name) return &f;
    return nullptr;
  }

  /// Sets `key` ("name" or "name[i]") on p; returns "" or an error that names the key and value.
  std::string set(P& p, const std::string& key, const Value& v) const {
    const auto [name, index] = detail::split_index(key);
    const Field<P>* f = index == -2 ? nullptr : find(name);
    if (!f) return "unknown parameter '" + key + "' of " + owner_ + " (valid: " + names() + ")";
    if (index >= 0 && index >= f->size)
      return "parameter '" + key + "' of " + owner_ + ": index out of range 0.." + std::to_string(f->size - 1);
    if (index >= 0 && f->size == 1) return "parameter '" + name + "' of " + owner_ + " is not an array";
    if (v.is_bool && f->kind != FieldKind::flag)  // a bool is no number: rig.delay_s = true is refused
      return "invalid parameter " + key + " = " + v.text() + ": must be a number, got a bool";
    const std::string e = f->set(p, index, v);
    return e.empty() ? e : "invalid parameter " + key + " = " + v.text() + ": " + e;
  }

  std::string names() const {
    std::string s;
    for (const auto& f : fields_) s += (s.empty() ? "" : ", ") + f.name;
    return s;
  }

 private:
  std::string owner_;
  std::vector<Field<P>> fields_;
};

}  // namespace nanfsmc::studies
