#pragma once
/// Who may use what on the web port: the WebSocket's Origin allow-list
/// (a page on another site must not drive the protocol with the visitor's
/// browser), and the instructor token that recordings and debrief outputs
/// need (they hold trainee identities and whole exercises).

#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace cox::web {

/// True if a browser page of `origin` may open /ws on the server reached as
/// `host` (the request's Host header): no Origin (not a browser), the
/// console's own origin (http or https with that host), or one of `allowed`
/// ("*" allows any).
bool OriginAllowed(std::string_view origin, std::string_view host,
                   const std::vector<std::string>& allowed);

/// True if the request carries `token` (non-empty): the cookie `cox_token`
/// the console sets at log-in, or "Authorization: Bearer TOKEN". Compared
/// in time independent of where it differs.
bool CarriesToken(const boost::beast::http::request<boost::beast::http::string_body>& req,
                  const std::string& token);

}  // namespace cox::web
