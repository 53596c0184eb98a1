#pragma once
/// Motion-platform configuration: which boat a platform follows, every
/// washout parameter, the Stewart geometry, the limits and the UDP output.
/// JSON; every key is optional and defaults to the value in the structs
/// (SPEC §1's reference washout, seed 000 Table 1 limits). Keys, units and an
/// example: docs/motion.md and deploy/motion/*.json. Angles in files are in
/// degrees (`_deg`, `_degps`, `_degps2`); in the structs radians.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "motion/platform_limits.h"
#include "motion/stewart.h"
#include "motion/washout.h"

namespace cox::motion {

/// Thrown for a bad motion config: message is "FILE: FIELD: REASON".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& field, const std::string& reason)
      : std::runtime_error(file + ": " + field + ": " + reason), file_(file), field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }  ///< dotted key, e.g. "washout.tilt.zeta"

 private:
  std::string file_, field_;
};

/// Where platform datagrams go (motion_udp/platform_udp_sender.h).
struct UdpOutputConfig {
  bool enabled{false};
  std::string host{"127.0.0.1"};  ///< controller host name or address
  uint16_t port{7600};            ///< controller UDP port, 1..65535
  double rate_hz{100.0};          ///< datagrams per second of sim time, (0, 1000]
  uint32_t platform_id{0};  ///< sent in every datagram so one controller can tell platforms apart
};

/// One platform.
struct MotionConfig {
  std::string name{"platform"};  ///< for logs
  /// Name of the boat this platform follows (BoatDef::name); empty = not assigned.
  std::string boat{};
  WashoutParams washout{};
  StewartGeometry geometry{};
  PlatformLimits limits{};
  UdpOutputConfig udp{};
};

/// Parses one platform object, or a file {"platforms": [ ... ]} of several.
/// `file` is only used in error messages. Throws ConfigError naming the file,
/// the dotted field (e.g. "platforms[1].washout.tilt.rate_limit_degps") and the
/// reason, for malformed JSON, unknown keys, wrong types and invalid values.
std::vector<MotionConfig> ParseMotionConfigs(const std::string& text, const std::string& file);

/// Reads and parses a file (ParseMotionConfigs); an unreadable file is a ConfigError too.
std::vector<MotionConfig> LoadMotionConfigs(const std::string& path);

/// LoadMotionConfigs for a file describing exactly one platform.
MotionConfig LoadMotionConfig(const std::string& path);

/// Every key of one platform with its value (ParseMotionConfigs reads it back
/// unchanged); the documented defaults are ToJson(MotionConfig{}).
nlohmann::json ToJson(const MotionConfig& c);

}  // namespace cox::motion
