#pragma once
/// Internal to the boat module: reading validated fields out of a JSON object,
/// every error a ConfigError naming the file, the JSON path of the field
/// (`engine.torque_curve[2]`) and the reason.

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "boat/boat_config.h"
#include "math/piecewise_linear.h"

namespace cox::boat {

/// What a number must be, besides finite.
enum class Rule {
  kFinite,       ///< any finite number
  kPositive,     ///< > 0
  kNonNegative,  ///< >= 0
  kUnit,         ///< in [0, 1]
  kBelowOne,     ///< in [0, 1)
  kCubeSize,     ///< in [0.02, 1] m
};

/// Fails with "must be ..." unless v is finite and meets the rule.
void CheckNumber(double v, Rule rule, const std::string& file, const std::string& field);

/// A view of one JSON object at `path` inside `file`. Absent keys leave the
/// output untouched (the default stays); present ones are type-checked and
/// validated.
class JsonObject {
 public:
  /// Throws ConfigError unless j is an object.
  JsonObject(const nlohmann::json& j, std::string path, const std::string& file);

  /// Throws ConfigError for the first key not in `known` (catches typos).
  void AllowOnly(std::initializer_list<std::string_view> known) const;

  bool Has(const char* key) const { return j_.contains(key); }
  /// "path.key" (or "key" at the top level).
  std::string Field(const char* key) const;
  const nlohmann::json& Raw(const char* key) const { return j_.at(key); }
  /// The nested object at key (which must be present).
  JsonObject Child(const char* key) const { return JsonObject(j_.at(key), Field(key), file_); }

  void Number(const char* key, double& out, Rule rule = Rule::kFinite) const;
  void String(const char* key, std::string& out, bool non_empty = false) const;
  /// true or false (not 0/1 or a string).
  void Bool(const char* key, bool& out) const;
  /// [x, y, z]; each component checked against the rule.
  void Vector3(const char* key, Eigen::Vector3d& out, Rule rule = Rule::kFinite) const;
  /// [[x, y], ...] with strictly increasing x; y values checked against y_rule.
  void Curve(const char* key, PiecewiseLinear& out, Rule y_rule = Rule::kFinite) const;

  [[noreturn]] void Fail(const std::string& field, const std::string& reason) const;
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& j_;
  std::string path_;
  const std::string& file_;
};

/// Reads a number out of a JSON value (not a string, bool or null) at `field`.
double NumberAt(const nlohmann::json& v, Rule rule, const std::string& file,
                const std::string& field);

}  // namespace cox::boat
