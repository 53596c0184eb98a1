#include "web/access.h"

#include <boost/beast/http/field.hpp>

#include "net/same_secret.h"

namespace cox::web {

namespace http = boost::beast::http;

namespace {

/// %XX decoding of a cookie value (the console stores encodeURIComponent(token)).
std::string Unescape(std::string_view v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] == '%' && i + 2 < v.size()) {
      auto hex = [](char c) -> int {
        return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
               : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
      };
      const int hi = hex(v[i + 1]), lo = hex(v[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out.push_back(static_cast<char>(hi * 16 + lo));
        i += 2;
        continue;
      }
    }
    out.push_back(v[i]);
  }
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

bool OriginAllowed(std::string_view origin, std::string_view host,
                   const std::vector<std::string>& allowed) {
  if (origin.empty()) return true;  // not a browser: nothing to forge
  if (!host.empty() && (origin == "http://" + std::string(host) ||
                        origin == "https://" + std::string(host))) {
    return true;
  }
  for (const auto& a : allowed) {
    if (a == "*" || a == origin) return true;
  }
  return false;
}

bool CarriesToken(const http::request<http::string_body>& req, const std::string& token) {
  if (token.empty()) return false;
  bool ok = false;
  if (auto it = req.find(http::field::authorization); it != req.end()) {
    const std::string_view v(it->value().data(), it->value().size());
    constexpr std::string_view kBearer = "Bearer ";
    if (v.substr(0, kBearer.size()) == kBearer) ok |= net::SameSecret(Trim(v.substr(kBearer.size())), token);
  }
  for (auto it = req.find(http::field::cookie); it != req.end() && it->name() == http::field::cookie; ++it) {
    std::string_view v(it->value().data(), it->value().size());
    while (!v.empty()) {
      const size_t semi = v.find(';');
      const std::string_view pair = Trim(v.substr(0, semi));
      v = semi == std::string_view::npos ? std::string_view() : v.substr(semi + 1);
      constexpr std::string_view kName = "cox_token=";
      if (pair.substr(0, kName.size()) == kName) ok |= net::SameSecret(Unescape(pair.substr(kName.size())), token);
    }
  }
  return ok;
}

}  // namespace cox::web
