// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The control task's hardware abstraction: where a tick's sample comes from and where its command
// goes. On a board: an ADC driver (level sensor) and the reference from a set-point store, a DAC or
// PWM driver (pump). In processor-in-the-loop: the serial link (firmware/app/pil_link.hpp).
#include <nanfsmc/core/status.hpp>

namespace nanfsmc::app {

/// One sample: reference y_d and measurement y [cm].
struct Sample {
  float reference = 0;
  float measurement = 0;
};

/// The measurement source of a control tick.
class MeasurementSource {
 public:
  /// This tick's sample; false when there is none (the task then holds: a rejected sample).
  virtual bool read(Sample& s) = 0;

 protected:
  ~MeasurementSource() = default;
};

/// The command sink of a control tick.
class CommandSink {
 public:
  /// Applies the command [V]; status: the controller's Status of the step that produced it.
  virtual void write(float command, Status status) = 0;

 protected:
  ~CommandSink() = default;
};

}  // namespace nanfsmc::app
