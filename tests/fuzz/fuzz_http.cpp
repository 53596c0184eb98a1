// The HTTP request path of the web port without a socket: Beast's parser
// with the server's limits on the raw request, then what the server does
// with its target, Range, Origin and token headers — the file a target maps
// to (never out of the web root), the recording and debrief names, the
// byte range of a file, and whether /ws and the downloads are allowed.
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http/parser.hpp>
#include <boost/beast/http/string_body.hpp>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <string>

#include "web/access.h"
#include "web/static_files.h"

namespace http = boost::beast::http;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  http::request_parser<http::string_body> parser;
  parser.header_limit(16 * 1024);
  parser.body_limit(64 * 1024);
  boost::beast::error_code ec;
  parser.put(boost::asio::buffer(data, size), ec);
  if (ec && ec != http::error::need_more) return 0;
  if (!parser.is_header_done()) return 0;
  const auto& req = parser.get();
  const std::string_view target(req.target().data(), req.target().size());
  std::string why;
  if (const auto file = cox::web::FileForTarget(target, &why)) {
    // Whatever the target, the file is inside the web root: no "..", not absolute.
    if (!file->empty() && (*file)[0] == '/') __builtin_trap();
    for (size_t at = 0; at <= file->size();) {
      const size_t end = std::min(file->find('/', at), file->size());
      if (file->compare(at, end - at, "..") == 0) __builtin_trap();
      at = end + 1;
    }
  }
  (void)cox::web::IsRecordingName(target);
  (void)cox::web::StationPage(target);
  cox::web::ByteRange range;
  if (auto it = req.find(http::field::range); it != req.end()) {
    const std::string_view v(it->value().data(), it->value().size());
    for (uint64_t file_size : {uint64_t{0}, uint64_t{1}, uint64_t{1000}, uint64_t{1} << 40}) {
      if (cox::web::ParseRange(v, file_size, &range) == cox::web::RangeKind::kRange &&
          (range.first > range.last || range.last >= file_size)) {
        __builtin_trap();  // a range past the file would read past it
      }
    }
  }
  const auto origin = req.find(http::field::origin);
  const auto host = req.find(http::field::host);
  (void)cox::web::OriginAllowed(origin == req.end() ? std::string_view() : std::string_view(origin->value().data(), origin->value().size()),
                                host == req.end() ? std::string_view() : std::string_view(host->value().data(), host->value().size()),
                                {"https://console.example"});
  (void)cox::web::CarriesToken(req, "fuzz-token");
  return 0;
}
