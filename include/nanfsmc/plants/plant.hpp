#pragma once
// The plant interface. A plant declares its dimensions and types once, by deriving from
// PlantTypes<Scalar, StateDim, InputDim, OutputDim>, and provides
//   State  derivative(const State& x, const Input& u) const;   // x_dot = f(x, u)
//   Output output(const State& x) const;                       // y = h(x)
//   void   project(State& x) const;                            // keep x physical (levels >= 0)
//   static ConfigError validate(const Params&);
//   static constexpr const char* output_unit;                  // unit of y, e.g. "cm"
//   static constexpr const char* input_unit;                   // unit of u, e.g. "V"
// The simulator and controllers read the sizes from here, so a new plant is one header. The
// controllers, the rig and the metrics are unit-neutral: references, measurements, errors and
// noise are in output_unit, commands and their limits in input_unit (the trace carries both).
#include <Eigen/Core>
#include <string_view>
#include <type_traits>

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
struct is_plant : std::false_type {};
template <typename P>
struct is_plant<P, std::void_t<decltype(std::declval<const P&>().derivative(std::declval<const typename P::State&>(),
                                                                            std::declval<const typename P::Input&>())),
                               decltype(std::declval<const P&>().output(std::declval<const typename P::State&>())),
                               decltype(std::declval<const P&>().project(std::declval<typename P::State&>())),
                               decltype(P::state_dim), decltype(P::input_dim), decltype(P::output_dim),
                               decltype(std::string_view(P::output_unit)), decltype(std::string_view(P::input_unit))>>
    : std::true_type {};
}  // namespace detail

/// True when P satisfies the plant interface above.
template <typename P>
inline constexpr bool is_plant_v = detail::is_plant<P>::value;

}  // namespace nanfsmc
