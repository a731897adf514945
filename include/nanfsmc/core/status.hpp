#pragma once
// Status of one control step: bit flags, never an exception.
#include <cstdint>

namespace nanfsmc {

/// Bit flags reported by every `step()`. Fault bits (`measurement_invalid`,
/// `reference_invalid`, `dt_invalid`, `internal_fault`) mean the step left the
/// controller state untouched and returned the last valid command (held).
/// Saturation bits are information: the command was clipped to the limits.
enum class Status : std::uint8_t {
  ok = 0,
  measurement_invalid = 1u << 0,  ///< y was NaN/inf: sample rejected
  reference_invalid = 1u << 1,    ///< y_d was NaN/inf: sample rejected
  dt_invalid = 1u << 2,           ///< dt_s <= 0 or not finite: sample rejected
  saturated_low = 1u << 3,        ///< command clipped to u_min
  saturated_high = 1u << 4,       ///< command clipped to u_max
  internal_fault = 1u << 5,       ///< a non-finite intermediate value: step discarded
};

constexpr Status operator|(Status a, Status b) {
  return static_cast<Status>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
constexpr Status operator&(Status a, Status b) {
  return static_cast<Status>(static_cast<std::uint8_t>(a) & static_cast<std::uint8_t>(b));
}
constexpr Status& operator|=(Status& a, Status b) { return a = a | b; }
constexpr bool has(Status s, Status flag) { return (s & flag) != Status::ok; }

constexpr Status kFaultMask = Status::measurement_invalid | Status::reference_invalid |
                              Status::dt_invalid | Status::internal_fault;

/// True when the sample was rejected (state untouched, command held).
constexpr bool is_fault(Status s) { return (s & kFaultMask) != Status::ok; }

/// Result of one control step of a single-output controller.
template <typename Scalar>
struct StepResult {
  Scalar command;     ///< command [input unit], always finite
  Status status;  ///< see Status
  constexpr bool ok() const { return !is_fault(status); }
};

}  // namespace nanfsmc
