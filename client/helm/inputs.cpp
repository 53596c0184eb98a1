#include "helm/inputs.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace cox::helm {

// ---------------------------------------------------------------- keyboard

struct KeyboardInput::Saved {
  termios tio{};
};

KeyboardInput::KeyboardInput() : saved_(new Saved) {
  if (!isatty(STDIN_FILENO)) {
    delete saved_;
    throw std::runtime_error("keyboard input needs a terminal on stdin (use --script or --autopilot)");
  }
  // Raw mode, non-blocking reads: one key at a time, no echo.
  tcgetattr(STDIN_FILENO, &saved_->tio);
  termios raw = saved_->tio;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  tcsetattr(STDIN_FILENO, TCSANOW, &raw);
}

KeyboardInput::~KeyboardInput() {
  tcsetattr(STDIN_FILENO, TCSANOW, &saved_->tio);
  delete saved_;
}

const HelmControls& KeyboardInput::Poll() {
  char buf[64];
  const ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
  for (ssize_t i = 0; i < n; ++i) {
    char k = buf[i];
    // Arrow keys arrive as ESC [ A/B/C/D.
    if (k == 27 && i + 2 < n && buf[i + 1] == '[') {
      const char a = buf[i + 2];
      k = a == 'A' ? 'w' : a == 'B' ? 's' : a == 'C' ? 'd' : a == 'D' ? 'a' : 0;
      i += 2;
    }
    switch (k) {
      case 'w': c_.throttle = std::min(1.0, c_.throttle + 0.05); break;
      case 's': c_.throttle = std::max(0.0, c_.throttle - 0.05); break;
      case 'd': c_.helm_deg = std::min(60.0, c_.helm_deg + 5.0); break;
      case 'a': c_.helm_deg = std::max(-60.0, c_.helm_deg - 5.0); break;
      case 'f': c_.gear = wire::GEAR_FORWARD; break;
      case 'n': c_.gear = wire::GEAR_NEUTRAL; break;
      case 'r': c_.gear = wire::GEAR_REVERSE; break;
      case ' ': c_.throttle = 0; c_.helm_deg = 0; break;
      case 'q': c_.quit = true; break;
      default: break;
    }
  }
  return c_;
}

// ---------------------------------------------------------------- joystick

JoystickInput::JoystickInput(const std::string& device, JoystickMap map) : map_(map) {
  fd_ = open(device.c_str(), O_RDONLY | O_NONBLOCK);
  if (fd_ < 0) throw std::runtime_error("cannot open joystick " + device + ": " + std::strerror(errno));
  char name[128] = "joystick";
  ioctl(fd_, JSIOCGNAME(sizeof name), name);
  name_ = name;
  c_.throttle = 0;
}

JoystickInput::~JoystickInput() {
  if (fd_ >= 0) close(fd_);
}

const HelmControls& JoystickInput::Poll() {
  js_event e{};
  while (read(fd_, &e, sizeof e) == static_cast<ssize_t>(sizeof e)) {
    const int type = e.type & ~JS_EVENT_INIT;
    if (type == JS_EVENT_AXIS) {
      const double v = std::clamp(e.value / 32767.0, -1.0, 1.0);
      if (e.number == map_.helm_axis) c_.helm_deg = 60.0 * v;
      if (e.number == map_.throttle_axis) {
        // Lever: -1..1 -> 0..1.
        c_.throttle = std::clamp(0.5 * ((map_.invert_throttle ? -v : v) + 1.0), 0.0, 1.0);
      }
    } else if (type == JS_EVENT_BUTTON && e.value) {
      if (e.number == map_.forward_button) c_.gear = wire::GEAR_FORWARD;
      if (e.number == map_.neutral_button) c_.gear = wire::GEAR_NEUTRAL;
      if (e.number == map_.reverse_button) c_.gear = wire::GEAR_REVERSE;
    }
  }
  return c_;
}

}  // namespace cox::helm
