#pragma once
/// Live helm inputs: the terminal keyboard (raw mode) and a joystick through
/// the Linux joystick API (/dev/input/js*). Each keeps the current controls
/// and is polled by the helm's send loop; neither blocks.

#include <string>

#include "coxswain.pb.h"

namespace cox::helm {

struct HelmControls {
  double throttle{0};                 ///< 0..1
  wire::Gear gear{wire::GEAR_FORWARD};
  double helm_deg{0};                 ///< -60..60
  bool quit{false};                   ///< the user asked to stop
};

/// Keyboard in terminal raw mode: w/s or up/down throttle ±5 %, a/d or
/// left/right helm ±5°, f/n/r gear, space throttle 0 and helm amidships,
/// q quits. The terminal is restored on destruction.
class KeyboardInput {
 public:
  /// Throws std::runtime_error if stdin is not a terminal.
  KeyboardInput();
  ~KeyboardInput();
  KeyboardInput(const KeyboardInput&) = delete;
  KeyboardInput& operator=(const KeyboardInput&) = delete;
  /// Reads every pending key and updates the controls.
  const HelmControls& Poll();

 private:
  HelmControls c_;
  struct Saved;
  Saved* saved_;
};

/// Joystick via the Linux joystick API: one axis steers, one is the throttle
/// lever (full back = 0, full forward = 1), buttons select F / N / R.
struct JoystickMap {
  int helm_axis{0};
  int throttle_axis{1};
  bool invert_throttle{true};   ///< most sticks give -32767 when pushed forward
  int forward_button{0}, neutral_button{1}, reverse_button{2};
};

class JoystickInput {
 public:
  /// Opens the device (e.g. /dev/input/js0) non-blocking. Throws std::runtime_error.
  JoystickInput(const std::string& device, JoystickMap map = {});
  ~JoystickInput();
  JoystickInput(const JoystickInput&) = delete;
  JoystickInput& operator=(const JoystickInput&) = delete;
  /// Reads every pending event and updates the controls.
  const HelmControls& Poll();
  std::string name() const { return name_; }

 private:
  int fd_{-1};
  JoystickMap map_;
  HelmControls c_;
  std::string name_;
};

}  // namespace cox::helm
