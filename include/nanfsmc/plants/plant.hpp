// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The plant interface. A plant declares its dimensions and types once, by deriving from
// PlantTypes<Scalar, StateDim, InputDim, OutputDim>, and provides
//   State  derivative(const State& x, const Input& u) const;   // x_dot = f(x, u)
//   Output output(const State& x) const;                       // y = h(x)
//   void   project(State& x) const;                            // keep x physical (levels >= 0)
//   struct Params; static ConfigError validate(const Params&);  // required: checks a parameter set
//   static constexpr const char* output_unit;                  // unit of y, e.g. "cm"
//   static constexpr const char* input_unit;                   // unit of u, e.g. "V"
// The simulator and controllers read the sizes from here, so a new plant is one header. The
// controllers, the rig and the metrics are unit-neutral: references, measurements, errors and
// noise are in output_unit, commands and their limits in input_unit (the trace carries both).
#include <Eigen/Core>
#include <string_view>
#include <type_traits>

#include "nanfsmc/core/config_error.hpp"

namespace nanfsmc {

/// The sizes and vector types of a plant; a plant derives from it (see the interface above).
/// \tparam Scalar_ float or double. \tparam StateDim, InputDim, OutputDim the dimensions of x, u and y.
template <typename Scalar_, int StateDim, int InputDim, int OutputDim>
struct PlantTypes {
  /// The scalar type.
  using Scalar = Scalar_;
  /// Dimension of the state x.
  static constexpr int state_dim = StateDim;
  /// Dimension of the input u.
  static constexpr int input_dim = InputDim;
  /// Dimension of the output y.
  static constexpr int output_dim = OutputDim;
  /// The state x.
  using State = Eigen::Matrix<Scalar, StateDim, 1>;
  /// The input u [input unit].
  using Input = Eigen::Matrix<Scalar, InputDim, 1>;
  /// The output y [output unit].
  using Output = Eigen::Matrix<Scalar, OutputDim, 1>;
};

namespace detail {
template <typename P, typename = void>
struct plant_has_types : std::false_type {};
template <typename P>
struct plant_has_types<P, std::void_t<typename P::Scalar, typename P::State, typename P::Input, typename P::Output,
                                      decltype(P::state_dim), decltype(P::input_dim), decltype(P::output_dim)>>
    : std::true_type {};
template <typename P, typename = void>
struct plant_has_derivative : std::false_type {};
template <typename P>
struct plant_has_derivative<P, std::void_t<decltype(std::declval<const P&>().derivative(
                                   std::declval<const typename P::State&>(), std::declval<const typename P::Input&>()))>>
    : std::true_type {};
template <typename P, typename = void>
struct plant_has_output : std::false_type {};
template <typename P>
struct plant_has_output<P, std::void_t<decltype(std::declval<const P&>().output(std::declval<const typename P::State&>()))>>
    : std::true_type {};
template <typename P, typename = void>
struct plant_has_project : std::false_type {};
template <typename P>
struct plant_has_project<P, std::void_t<decltype(std::declval<const P&>().project(std::declval<typename P::State&>()))>>
    : std::true_type {};
template <typename P, typename = void>
struct plant_has_validate : std::false_type {};
template <typename P>
struct plant_has_validate<P, std::enable_if_t<std::is_same_v<decltype(P::validate(std::declval<const typename P::Params&>())), ConfigError>>>
    : std::true_type {};
template <typename P, typename = void>
struct plant_has_output_unit : std::false_type {};
template <typename P>
struct plant_has_output_unit<P, std::void_t<decltype(std::string_view(P::output_unit))>> : std::true_type {};
template <typename P, typename = void>
struct plant_has_input_unit : std::false_type {};
template <typename P>
struct plant_has_input_unit<P, std::void_t<decltype(std::string_view(P::input_unit))>> : std::true_type {};
}  // namespace detail

/// True when P satisfies the plant interface above.
template <typename P>
inline constexpr bool is_plant_v = detail::plant_has_types<P>::value && detail::plant_has_derivative<P>::value &&
                                   detail::plant_has_output<P>::value && detail::plant_has_project<P>::value &&
                                   detail::plant_has_validate<P>::value && detail::plant_has_output_unit<P>::value &&
                                   detail::plant_has_input_unit<P>::value;

/// is_plant_v<P>, with one static_assert per missing member that names it (for a readable error).
template <typename P>
constexpr bool check_plant() {
  constexpr bool types = detail::plant_has_types<P>::value;
  static_assert(types, "plant: missing Scalar, State, Input, Output, state_dim, input_dim or output_dim "
                       "(derive from PlantTypes<Scalar, StateDim, InputDim, OutputDim>)");
  static_assert(!types || detail::plant_has_derivative<P>::value,
                "plant: missing member `State derivative(const State& x, const Input& u) const`");
  static_assert(!types || detail::plant_has_output<P>::value, "plant: missing member `Output output(const State& x) const`");
  static_assert(!types || detail::plant_has_project<P>::value, "plant: missing member `void project(State& x) const`");
  static_assert(detail::plant_has_validate<P>::value,
                "plant: missing `struct Params` or `static ConfigError validate(const Params&)`");
  static_assert(detail::plant_has_output_unit<P>::value, "plant: missing `static constexpr const char* output_unit`");
  static_assert(detail::plant_has_input_unit<P>::value, "plant: missing `static constexpr const char* input_unit`");
  return is_plant_v<P>;
}

}  // namespace nanfsmc
