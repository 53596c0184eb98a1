#pragma once
/// Reading a small input file (a scenario, a boat, a mesh) that a client may
/// have named: only a regular file, at most a given size, opened without
/// blocking — so a FIFO, a device (/dev/zero) or a huge file is refused at
/// once with a reason, and never stalls or fills the reader. The reasons
/// never quote the file's bytes.

#include <cstdint>
#include <string>

namespace cox::files {

/// Reads the whole file into *text. Returns "" or why not ("cannot open: No
/// such file or directory", "not a regular file", "12345678 bytes; at most
/// 1 MiB"). *text is left empty on failure.
std::string ReadBounded(const std::string& path, uint64_t max_bytes, std::string* text);

/// Only the checks of ReadBounded (regular file, size), for a reader that
/// opens the file itself (assimp for meshes). Returns "" or why not.
std::string CheckBounded(const std::string& path, uint64_t max_bytes);

}  // namespace cox::files
