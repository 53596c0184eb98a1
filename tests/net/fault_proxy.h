#pragma once
// A TCP proxy for fault tests (tc netem is not available on these machines):
// it listens on a free loopback port and forwards each connection to an
// upstream port, and the test can, at any moment,
//   * delay: forward every chunk D after it arrived (both directions);
//   * drop:  stop forwarding (a link outage: what arrives is held, as TCP's
//            retransmissions would hold it, and delivered when it ends; past
//            8 MiB held per direction the proxy stops reading);
//   * stall: stop reading both sockets, so the senders' buffers fill and
//            their writes block (a peer that stopped reading);
//   * cut:   close both sides of every connection now.
// One io thread; the controls are posted to it. Header-only, Boost.Asio.

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <array>
#include <atomic>
#include <chrono>
#include <deque>
#include <future>
#include <memory>
#include <set>
#include <string>
#include <thread>

namespace cox::testing {

class FaultProxy {
 public:
  using Clock = std::chrono::steady_clock;

  /// Listens on 127.0.0.1 (a free port) and forwards to 127.0.0.1:upstream.
  explicit FaultProxy(uint16_t upstream_port) : upstream_(upstream_port), acceptor_(ioc_) {
    namespace asio = boost::asio;
    const asio::ip::tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), 0);
    acceptor_.open(ep.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(ep);
    acceptor_.listen();
    port_ = acceptor_.local_endpoint().port();
    Accept();
    thread_ = std::thread([this] { ioc_.run(); });
  }
  ~FaultProxy() {
    OnIo([this] {
      boost::system::error_code ec;
      acceptor_.close(ec);
      CutAll();
    });
    ioc_.stop();
    thread_.join();
  }
  FaultProxy(const FaultProxy&) = delete;
  FaultProxy& operator=(const FaultProxy&) = delete;

  uint16_t port() const { return port_; }
  /// Connections accepted so far / open now.
  int accepted() const { return accepted_.load(); }
  int open() const { return open_.load(); }

  void SetDelay(std::chrono::milliseconds d) {
    OnIo([this, d] { delay_ = d; });
  }
  void SetDrop(bool on) {
    OnIo([this, on] {
      drop_ = on;
      Resume();
    });
  }
  void SetStall(bool on) {
    OnIo([this, on] {
      stall_ = on;
      Resume();
    });
  }
  /// Closes both sides of every open connection (new ones are forwarded).
  void Cut() {
    OnIo([this] { CutAll(); });
  }

 private:
  struct Link;
  /// One direction of a link: reads `from`, writes `to`.
  struct Pipe {
    boost::asio::ip::tcp::socket* from{nullptr};
    boost::asio::ip::tcp::socket* to{nullptr};
    std::array<char, 16384> buf{};
    struct Chunk {
      Clock::time_point due;
      std::string bytes;
    };
    std::deque<Chunk> held;
    size_t held_bytes{0};
    bool reading{false};
    bool writing{false};
    bool eof{false};
    std::unique_ptr<boost::asio::steady_timer> timer;
  };
  struct Link : std::enable_shared_from_this<Link> {
    explicit Link(boost::asio::io_context& ioc) : client(ioc), server(ioc) {}
    boost::asio::ip::tcp::socket client;
    boost::asio::ip::tcp::socket server;
    Pipe up, down;  ///< client -> server, server -> client
    bool closed{false};
  };
  static constexpr size_t kMaxHeldBytes = 8u << 20;

  /// Runs fn on the io thread and waits for it (so a control is in force on return).
  template <typename F>
  void OnIo(F fn) {
    if (std::this_thread::get_id() == thread_.get_id()) {
      fn();
      return;
    }
    std::promise<void> done;
    boost::asio::post(ioc_, [&] {
      fn();
      done.set_value();
    });
    done.get_future().wait();
  }

  void Accept() {
    auto link = std::make_shared<Link>(ioc_);
    acceptor_.async_accept(link->client, [this, link](boost::system::error_code ec) {
      if (ec) return;  // closed
      ++accepted_;
      ++open_;
      links_.insert(link);
      const boost::asio::ip::tcp::endpoint up(boost::asio::ip::make_address("127.0.0.1"), upstream_);
      link->server.async_connect(up, [this, link](boost::system::error_code cec) {
        if (link->closed) return;
        if (cec) {
          Close(link);
          return;
        }
        boost::system::error_code nd;
        link->client.set_option(boost::asio::ip::tcp::no_delay(true), nd);
        link->server.set_option(boost::asio::ip::tcp::no_delay(true), nd);
        link->up.from = &link->client;
        link->up.to = &link->server;
        link->down.from = &link->server;
        link->down.to = &link->client;
        link->up.timer = std::make_unique<boost::asio::steady_timer>(ioc_);
        link->down.timer = std::make_unique<boost::asio::steady_timer>(ioc_);
        Read(link, &link->up);
        Read(link, &link->down);
      });
      Accept();
    });
  }

  void Read(const std::shared_ptr<Link>& link, Pipe* p) {
    if (link->closed || p->reading || p->eof) return;
    if (stall_ || p->held_bytes >= kMaxHeldBytes) return;  // Resume() or a write reads again
    p->reading = true;
    p->from->async_read_some(boost::asio::buffer(p->buf),
                             [this, link, p](boost::system::error_code ec, size_t n) {
                               p->reading = false;
                               if (link->closed) return;
                               if (ec) {
                                 p->eof = true;  // EOF or reset: end this direction after what is held
                               } else {
                                 p->held.push_back({Clock::now() + delay_, std::string(p->buf.data(), n)});
                                 p->held_bytes += n;
                               }
                               Pump(link, p);
                               Read(link, p);
                             });
  }

  void Pump(const std::shared_ptr<Link>& link, Pipe* p) {
    if (link->closed || p->writing || drop_) return;
    if (p->held.empty()) {
      if (p->eof) {
        // Pass the end on: half-close, and close the link once both ended.
        boost::system::error_code ec;
        p->to->shutdown(boost::asio::ip::tcp::socket::shutdown_send, ec);
        if (link->up.eof && link->down.eof) Close(link);
      }
      return;
    }
    const auto due = p->held.front().due;
    if (due > Clock::now()) {
      p->writing = true;  // waiting on the timer counts as writing
      p->timer->expires_at(due);
      p->timer->async_wait([this, link, p](boost::system::error_code) {
        p->writing = false;
        Pump(link, p);
      });
      return;
    }
    p->writing = true;
    boost::asio::async_write(*p->to, boost::asio::buffer(p->held.front().bytes),
                             [this, link, p](boost::system::error_code ec, size_t) {
                               p->writing = false;
                               if (link->closed) return;
                               if (ec) {
                                 Close(link);
                                 return;
                               }
                               p->held_bytes -= p->held.front().bytes.size();
                               p->held.pop_front();
                               Pump(link, p);
                               Read(link, p);
                             });
  }

  void Resume() {
    for (const auto& link : links_) {
      for (Pipe* p : {&link->up, &link->down}) {
        if (!p->timer) continue;  // still connecting upstream
        Read(link, p);
        Pump(link, p);
      }
    }
  }

  void Close(const std::shared_ptr<Link>& link) {
    if (link->closed) return;
    link->closed = true;
    boost::system::error_code ec;
    link->client.shutdown(boost::asio::ip::tcp::socket::shutdown_both, ec);
    link->server.shutdown(boost::asio::ip::tcp::socket::shutdown_both, ec);
    link->client.close(ec);
    link->server.close(ec);
    if (link->up.timer) link->up.timer->cancel();
    if (link->down.timer) link->down.timer->cancel();
    links_.erase(link);
    --open_;
  }

  void CutAll() {
    const auto all = links_;
    for (const auto& link : all) Close(link);
  }

  const uint16_t upstream_;
  uint16_t port_{0};
  boost::asio::io_context ioc_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::thread thread_;
  std::set<std::shared_ptr<Link>> links_;  ///< io thread only
  std::chrono::milliseconds delay_{0};      ///< io thread only
  bool drop_{false};                        ///< io thread only
  bool stall_{false};                       ///< io thread only
  std::atomic<int> accepted_{0};
  std::atomic<int> open_{0};
};

}  // namespace cox::testing
