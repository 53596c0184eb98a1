#pragma once
/// Text that goes on the wire in a protobuf `string` must be UTF-8: a peer's
/// parser rejects the whole message otherwise (coxswain-instructor waited
/// forever for a CommandResult whose reason quoted a raw byte of a file).
/// Reasons and event texts pass through here.

#include <string>
#include <string_view>

namespace cox::wire {

/// `s` with every byte that is not part of a well-formed UTF-8 sequence
/// replaced by U+FFFD; well-formed text is returned unchanged.
std::string Utf8Safe(std::string_view s);

}  // namespace cox::wire
