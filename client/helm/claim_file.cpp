#include "helm/claim_file.h"

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace cox::helm {

namespace fs = std::filesystem;

std::string DefaultClaimFile(const std::string& host, uint16_t port, const std::string& identity) {
  fs::path dir;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) {
    dir = x;
  } else if (const char* h = std::getenv("HOME"); h && *h) {
    dir = fs::path(h) / ".local" / "state";
  } else {
    return "";
  }
  std::string name = host + "_" + std::to_string(port) + "_" + identity;
  for (char& c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-' || c == '_';
    if (!ok) c = '_';
  }
  return (dir / "coxswain" / "claims" / (name + ".key")).string();
}

std::string ReadClaimKey(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path);
  std::string key;
  if (!(in >> key) || key.size() > 128) return "";
  return key;
}

std::string WriteClaimKey(const std::string& path, const std::string& key) {
  if (path.empty()) return "no claim file (no HOME)";
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) return "cannot make " + fs::path(path).parent_path().string() + ": " + ec.message();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return "cannot write " + tmp;
    out << key << "\n";
    if (!out) return "cannot write " + tmp;
  }
  ::chmod(tmp.c_str(), 0600);
  fs::rename(tmp, path, ec);
  if (ec) return "cannot write " + path + ": " + ec.message();
  return "";
}

}  // namespace cox::helm
