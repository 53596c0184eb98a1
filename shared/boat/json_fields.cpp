/// Validated reading of JSON fields with file + JSON-path error messages.

#include "boat/json_fields.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cox::boat {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string Indexed(const std::string& field, size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

}  // namespace

void CheckNumber(double v, Rule rule, const std::string& file, const std::string& field) {
  if (!std::isfinite(v)) throw ConfigError(file, field, "must be a finite number (got " + Num(v) + ")");
  switch (rule) {
    case Rule::kFinite:
      return;
    case Rule::kPositive:
      if (!(v > 0.0)) throw ConfigError(file, field, "must be > 0 (got " + Num(v) + ")");
      return;
    case Rule::kNonNegative:
      if (!(v >= 0.0)) throw ConfigError(file, field, "must be >= 0 (got " + Num(v) + ")");
      return;
    case Rule::kUnit:
      if (!(v >= 0.0 && v <= 1.0)) {
        throw ConfigError(file, field, "must be between 0 and 1 (got " + Num(v) + ")");
      }
      return;
    case Rule::kBelowOne:
      if (!(v >= 0.0 && v < 1.0)) {
        throw ConfigError(file, field, "must be >= 0 and < 1 (got " + Num(v) + ")");
      }
      return;
    case Rule::kCubeSize:
      // Below 2 cm a boat is tens of millions of cubes; above 1 m a few blocks.
      if (!(v >= 0.02 && v <= 1.0)) {
        throw ConfigError(file, field, "must be between 0.02 and 1 m (got " + Num(v) + ")");
      }
      return;
  }
}

double NumberAt(const nlohmann::json& v, Rule rule, const std::string& file,
                const std::string& field) {
  if (!v.is_number()) {
    throw ConfigError(file, field, std::string("must be a number, not ") + v.type_name());
  }
  const double d = v.get<double>();
  CheckNumber(d, rule, file, field);
  return d;
}

JsonObject::JsonObject(const nlohmann::json& j, std::string path, const std::string& file)
    : j_(j), path_(std::move(path)), file_(file) {
  if (!j_.is_object()) {
    Fail(path_.empty() ? "<top>" : path_, std::string("must be an object, not ") + j_.type_name());
  }
}

void JsonObject::AllowOnly(std::initializer_list<std::string_view> known) const {
  for (const auto& [key, value] : j_.items()) {
    bool found = false;
    for (std::string_view k : known) found = found || k == key;
    if (found) continue;
    std::string list;
    for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    Fail(Field(key.c_str()), "unknown key (a typo?); known here: " + list);
  }
}

std::string JsonObject::Field(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

void JsonObject::Fail(const std::string& field, const std::string& reason) const {
  throw ConfigError(file_, field, reason);
}

void JsonObject::Number(const char* key, double& out, Rule rule) const {
  if (Has(key)) out = NumberAt(j_.at(key), rule, file_, Field(key));
}

void JsonObject::String(const char* key, std::string& out, bool non_empty) const {
  if (!Has(key)) return;
  const nlohmann::json& v = j_.at(key);
  if (!v.is_string()) Fail(Field(key), std::string("must be a string, not ") + v.type_name());
  std::string s = v.get<std::string>();
  if (non_empty && s.empty()) Fail(Field(key), "must not be empty");
  out = std::move(s);
}

void JsonObject::Bool(const char* key, bool& out) const {
  if (!Has(key)) return;
  const nlohmann::json& v = j_.at(key);
  if (!v.is_boolean()) Fail(Field(key), std::string("must be true or false, not ") + v.type_name());
  out = v.get<bool>();
}

void JsonObject::Vector3(const char* key, Eigen::Vector3d& out, Rule rule) const {
  if (!Has(key)) return;
  const nlohmann::json& v = j_.at(key);
  if (!v.is_array() || v.size() != 3) {
    Fail(Field(key), std::string("must be an array of 3 numbers [x, y, z], not ") +
                         (v.is_array() ? std::to_string(v.size()) + " elements" : v.type_name()));
  }
  Eigen::Vector3d r;
  for (size_t i = 0; i < 3; ++i) r[long(i)] = NumberAt(v[i], rule, file_, Indexed(Field(key), i));
  out = r;
}

void JsonObject::Curve(const char* key, PiecewiseLinear& out, Rule y_rule) const {
  if (!Has(key)) return;
  const nlohmann::json& v = j_.at(key);
  const std::string field = Field(key);
  if (!v.is_array()) Fail(field, std::string("must be an array of [x, y] points, not ") + v.type_name());
  if (v.empty()) Fail(field, "curve has no points");
  std::vector<std::pair<double, double>> pts;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string fi = Indexed(field, i);
    if (!v[i].is_array() || v[i].size() != 2) Fail(fi, "must be a point [x, y]");
    const double x = NumberAt(v[i][0], Rule::kFinite, file_, fi + "[0]");
    const double y = NumberAt(v[i][1], y_rule, file_, fi + "[1]");
    if (!pts.empty() && !(x > pts.back().first)) {
      Fail(fi, "x values must be strictly increasing (" + Num(x) + " after " +
                   Num(pts.back().first) + ")");
    }
    pts.emplace_back(x, y);
  }
  // PiecewiseLinear checks the same again; report its reason under the field too.
  try {
    out = PiecewiseLinear(std::move(pts));
  } catch (const std::invalid_argument& e) {
    Fail(field, e.what());
  }
}

}  // namespace cox::boat
