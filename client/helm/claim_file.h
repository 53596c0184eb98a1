#pragma once
/// Where coxswain-helm keeps the claim key of the boat it holds (the server
/// gives it in the Welcome; docs/protocol.md "Claims"), so that a helm
/// restarted on the same station gets its boat back while someone who only
/// knows the trainee's identity does not. One file per server and identity,
/// readable by its user only.

#include <cstdint>
#include <string>

namespace cox::helm {

/// The default file: $XDG_STATE_HOME (or ~/.local/state)/coxswain/claims/
/// HOST_PORT_IDENTITY.key, with anything but letters, digits, '.', '-' and
/// '_' in the name replaced by '_'. "" if there is no home directory.
std::string DefaultClaimFile(const std::string& host, uint16_t port, const std::string& identity);

/// The key in `path` ("" if there is none or it cannot be read).
std::string ReadClaimKey(const std::string& path);

/// Writes `key` to `path` (mode 0600, directories made); returns "" or why not.
std::string WriteClaimKey(const std::string& path, const std::string& key);

}  // namespace cox::helm
