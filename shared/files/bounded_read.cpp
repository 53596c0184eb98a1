#include "files/bounded_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace cox::files {
namespace {

std::string SizeText(uint64_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

/// Opens without blocking and checks; returns the fd (>= 0) or -1 with *why.
int OpenChecked(const std::string& path, uint64_t max_bytes, uint64_t* size, std::string* why) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *why = std::string("cannot open: ") + std::strerror(errno);
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    *why = "not a regular file";
    return -1;
  }
  *size = static_cast<uint64_t>(st.st_size);
  if (*size > max_bytes) {
    ::close(fd);
    *why = std::to_string(*size) + " bytes; at most " + SizeText(max_bytes);
    return -1;
  }
  return fd;
}

}  // namespace

std::string ReadBounded(const std::string& path, uint64_t max_bytes, std::string* text) {
  text->clear();
  std::string why;
  uint64_t size = 0;
  const int fd = OpenChecked(path, max_bytes, &size, &why);
  if (fd < 0) return why;
  text->assign(static_cast<size_t>(size), '\0');
  size_t got = 0;
  while (got < text->size()) {
    const ssize_t n = ::read(fd, &(*text)[got], text->size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      why = std::string("read error: ") + std::strerror(errno);
      break;
    }
    if (n == 0) break;  // shrank while read: take what is there
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  if (!why.empty()) {
    text->clear();
    return why;
  }
  text->resize(got);
  return "";
}

std::string CheckBounded(const std::string& path, uint64_t max_bytes) {
  std::string why;
  uint64_t size = 0;
  const int fd = OpenChecked(path, max_bytes, &size, &why);
  if (fd >= 0) ::close(fd);
  return why;
}

}  // namespace cox::files
