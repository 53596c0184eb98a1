#pragma once
/// A Beast body that sends bytes [offset, offset + length) of a file: the
/// 206 answers to HTTP Range requests, so a browser's <video> can seek in a
/// debrief video without downloading it first (Beast 1.74's file_body always
/// sends a whole file).

#include <boost/asio/buffer.hpp>
#include <boost/beast/core/error.hpp>
#include <boost/beast/core/file.hpp>
#include <boost/beast/http/error.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/optional.hpp>
#include <cstdint>
#include <utility>

namespace cox::web {

struct FileRangeBody {
  struct value_type {
    boost::beast::file file;
    std::uint64_t offset{0};
    std::uint64_t length{0};
  };

  static std::uint64_t size(const value_type& v) { return v.length; }

  class writer {
   public:
    using const_buffers_type = boost::asio::const_buffer;

    template <bool isRequest, class Fields>
    writer(boost::beast::http::header<isRequest, Fields>&, value_type& b) : body_(b) {}

    void init(boost::beast::error_code& ec) {
      body_.file.seek(body_.offset, ec);
      remain_ = body_.length;
    }

    boost::optional<std::pair<const_buffers_type, bool>> get(boost::beast::error_code& ec) {
      const size_t amount = remain_ > sizeof buf_ ? sizeof buf_ : static_cast<size_t>(remain_);
      if (amount == 0) {
        ec = {};
        return boost::none;
      }
      const size_t n = body_.file.read(buf_, amount, ec);
      if (ec) return boost::none;
      if (n == 0) {
        // The file shrank under us.
        ec = boost::beast::http::error::short_read;
        return boost::none;
      }
      remain_ -= n;
      return {{const_buffers_type{buf_, n}, remain_ > 0}};
    }

   private:
    value_type& body_;
    std::uint64_t remain_{0};
    char buf_[32768];
  };
};

}  // namespace cox::web
