// A recording file as found on disk after anything — a crash, a full disk,
// a hostile upload: the reader refuses the header with a RecordingError or
// reads whole records up to the damage, never past the file; every record
// seeks back.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "recording/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const int fd = memfd_create("fuzz.coxrec", 0);
  if (fd < 0) return 0;
  for (size_t at = 0; at < size;) {
    const ssize_t n = write(fd, data + at, size - at);
    if (n <= 0) break;
    at += static_cast<size_t>(n);
  }
  try {
    cox::recording::RecordingReader reader("/proc/self/fd/" + std::to_string(fd));
    cox::recording::Record r;
    std::vector<uint64_t> offsets;
    for (int i = 0; i < 10000 && reader.Next(&r); ++i) offsets.push_back(r.offset);
    std::string why;
    for (uint64_t o : offsets) (void)reader.ReadAt(o, &r, &why);
    (void)reader.ReadAt(size / 2, &r, &why);  // not a record boundary, most likely
  } catch (const cox::recording::RecordingError&) {
  }
  close(fd);
  return 0;
}
