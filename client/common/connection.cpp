#include "common/connection.h"

#include <sys/socket.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <chrono>

#include "wire/framing.h"

namespace cox::client {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

uint64_t NowNs() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

std::chrono::steady_clock::time_point Deadline(double s) {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::chrono::duration<double>(s));
}

}  // namespace

Connection::Connection(const ConnectOptions& o, StateCallback on_state)
    : socket_(ioc_), on_state_(std::move(on_state)), on_video_(o.on_video) {
  // Connect (blocking; loopback and LAN connects are fast).
  try {
    tcp::resolver resolver(ioc_);
    asio::connect(socket_, resolver.resolve(o.host, std::to_string(o.port)));
    socket_.set_option(tcp::no_delay(true));
  } catch (const boost::system::system_error& e) {
    throw ConnectError("cannot connect to " + o.host + ":" + std::to_string(o.port) + ": " +
                       e.code().message());
  }
  last_received_ns_ = NowNs();
  // Hello, then wait for Welcome or Refused from the reader thread.
  wire::ClientMessage hello;
  auto* h = hello.mutable_hello();
  h->set_protocol_version(wire::kProtocolVersion);
  h->set_role(o.role);
  h->set_token(o.token);
  h->set_identity(o.identity);
  h->set_software(o.software);
  h->set_claim_key(o.claim_key);
  if (o.boat_id) h->mutable_claim()->set_boat_id(*o.boat_id);
  if (o.boat_name) h->mutable_claim()->set_boat_name(*o.boat_name);
  reader_ = std::thread([this] { ReadLoop(); });
  if (!Send(hello)) {
    Close();
    throw ConnectError("connection lost while sending Hello");
  }
  std::unique_lock lock(mu_);
  const bool done = cv_.wait_until(lock, Deadline(o.timeout_s),
                                   [&] { return handshake_done_ || closed_; });
  if (!handshake_done_ || refused_) {
    const std::string reason =
        refused_ ? "refused by the server: " + refused_->reason()
                 : (!done ? "no answer to Hello within " + std::to_string(o.timeout_s) + " s"
                          : (errors_.empty() ? "connection closed during the handshake"
                                             : "server error: " + errors_.front().reason()));
    const auto code = refused_ ? refused_->code() : wire::REFUSAL_UNSPECIFIED;
    lock.unlock();
    Close();
    throw ConnectError(reason, code);
  }
}

Connection::~Connection() { Close(); }

void Connection::Close() {
  // shutdown(2) on the descriptor, not under write_mu_: a Send blocked in
  // write() behind a peer that stopped reading holds that lock, and the
  // shutdown is what ends its write (EPIPE) — Close never waits for it.
  if (socket_.is_open()) ::shutdown(socket_.native_handle(), SHUT_RDWR);
  if (reader_.joinable() && reader_.get_id() != std::this_thread::get_id()) reader_.join();
  std::lock_guard lock(write_mu_);
  boost::system::error_code ec;
  socket_.close(ec);
}

bool Connection::Send(const wire::ClientMessage& m) { return SendRaw(wire::EncodeMessage(m)); }

bool Connection::SendRaw(const std::string& bytes) {
  std::lock_guard lock(write_mu_);
  boost::system::error_code ec;
  asio::write(socket_, asio::buffer(bytes), ec);
  return !ec;
}

bool Connection::SendControls(double throttle, wire::Gear gear, double helm_deg) {
  wire::ClientMessage m;
  auto* c = m.mutable_controls();
  c->set_boat_id(welcome_.boat_id());
  c->set_throttle(throttle);
  c->set_gear(gear);
  c->set_helm_deg(helm_deg);
  c->set_client_stamp_ns(NowNs());
  return Send(m);
}

wire::CommandResult Connection::Execute(wire::Command command, double timeout_s) {
  uint64_t id;
  {
    std::lock_guard lock(mu_);
    id = next_request_++;
  }
  command.set_request_id(id);
  wire::ClientMessage m;
  *m.mutable_command() = std::move(command);
  wire::CommandResult r;
  r.set_request_id(id);
  if (!Send(m)) {
    r.set_code(wire::ERROR_INTERNAL);
    r.set_reason("connection lost");
    return r;
  }
  std::unique_lock lock(mu_);
  cv_.wait_until(lock, Deadline(timeout_s), [&] { return results_.count(id) || closed_; });
  if (auto it = results_.find(id); it != results_.end()) {
    r = std::move(it->second);
    results_.erase(it);
    return r;
  }
  r.set_code(wire::ERROR_INTERNAL);
  r.set_reason(closed_ ? "connection closed before the result" : "timeout");
  return r;
}

std::shared_ptr<const wire::State> Connection::LatestState() const {
  std::lock_guard lock(mu_);
  return latest_;
}

std::shared_ptr<const wire::State> Connection::WaitState(uint64_t after_tick, double timeout_s) {
  std::unique_lock lock(mu_);
  cv_.wait_until(lock, Deadline(timeout_s),
                 [&] { return (latest_ && latest_->tick() > after_tick) || closed_; });
  return latest_ && latest_->tick() > after_tick ? latest_ : nullptr;
}

std::shared_ptr<const wire::State> Connection::WaitFor(
    const std::function<bool(const wire::State&)>& pred, double timeout_s) {
  const auto deadline = Deadline(timeout_s);
  uint64_t tick = 0;
  std::unique_lock lock(mu_);
  for (;;) {
    if (latest_ && latest_->tick() != tick) {
      tick = latest_->tick();
      if (pred(*latest_)) return latest_;
    }
    if (closed_) return nullptr;
    if (cv_.wait_until(lock, deadline) == std::cv_status::timeout) {
      return latest_ && pred(*latest_) ? latest_ : nullptr;
    }
  }
}

std::vector<wire::Event> Connection::TakeEvents() {
  std::lock_guard lock(mu_);
  std::vector<wire::Event> out(events_.begin(), events_.end());
  events_.clear();
  return out;
}

std::vector<wire::Error> Connection::TakeErrors() {
  std::lock_guard lock(mu_);
  std::vector<wire::Error> out(errors_.begin(), errors_.end());
  errors_.clear();
  return out;
}

std::vector<wire::TextMessage> Connection::TakeTextMessages() {
  std::lock_guard lock(mu_);
  std::vector<wire::TextMessage> out(texts_.begin(), texts_.end());
  texts_.clear();
  return out;
}

std::optional<wire::Error> Connection::WaitError(double timeout_s) {
  std::unique_lock lock(mu_);
  cv_.wait_until(lock, Deadline(timeout_s), [&] { return !errors_.empty() || closed_; });
  if (errors_.empty()) return std::nullopt;
  wire::Error e = errors_.front();
  errors_.pop_front();
  return e;
}

bool Connection::SubscribeVideo(const std::string& channel, bool unsubscribe) {
  wire::ClientMessage m;
  m.mutable_subscribe_video()->set_channel(channel);
  m.mutable_subscribe_video()->set_unsubscribe(unsubscribe);
  return Send(m);
}

template <typename T>
std::optional<T> Connection::Ask(const wire::ClientMessage& m, const uint64_t* answers,
                                 const std::optional<T>* slot, double timeout_s) {
  uint64_t before = 0;
  {
    std::lock_guard lock(mu_);
    before = *answers;
  }
  if (!Send(m)) return std::nullopt;
  std::unique_lock lock(mu_);
  cv_.wait_until(lock, Deadline(timeout_s), [&] { return *answers > before || closed_; });
  if (*answers == before) return std::nullopt;
  return *slot;
}

std::optional<wire::ChannelList> Connection::ListChannels(double timeout_s) {
  wire::ClientMessage m;
  m.mutable_list_channels();
  return Ask(m, &lists_received_, &channel_list_, timeout_s);
}

std::optional<wire::RecordingList> Connection::ListRecordings(double timeout_s) {
  wire::ClientMessage m;
  m.mutable_list_recordings();
  return Ask(m, &recording_lists_received_, &recording_list_, timeout_s);
}

std::optional<wire::DebriefJobs> Connection::ListDebriefs(double timeout_s) {
  wire::ClientMessage m;
  m.mutable_list_debriefs();
  return Ask(m, &debrief_lists_received_, &debrief_jobs_, timeout_s);
}

std::optional<wire::DebriefJobs> Connection::WaitDebriefJobs(
    const std::function<bool(const wire::DebriefJobs&)>& pred, double timeout_s) {
  std::unique_lock lock(mu_);
  std::optional<wire::DebriefJobs> got;
  cv_.wait_until(lock, Deadline(timeout_s), [&] {
    if (debrief_jobs_ && pred(*debrief_jobs_)) got = debrief_jobs_;
    return got.has_value() || closed_;
  });
  return got;
}

std::optional<wire::ResultList> Connection::ListResults(const wire::ListResults& q, double timeout_s) {
  wire::ClientMessage m;
  *m.mutable_list_results() = q;
  return Ask(m, &result_lists_received_, &result_list_, timeout_s);
}

std::shared_ptr<const wire::ChannelFrame> Connection::LatestVideo(const std::string& channel) const {
  std::lock_guard lock(mu_);
  auto it = video_.find(channel);
  return it == video_.end() ? nullptr : it->second;
}

std::shared_ptr<const wire::ChannelFrame> Connection::WaitVideo(const std::string& channel,
                                                                uint64_t after_sequence,
                                                                double timeout_s) {
  std::unique_lock lock(mu_);
  std::shared_ptr<const wire::ChannelFrame> got;
  cv_.wait_until(lock, Deadline(timeout_s), [&] {
    auto it = video_.find(channel);
    if (it != video_.end() && it->second->sequence() > after_sequence) got = it->second;
    return got != nullptr || closed_;
  });
  return got;
}

uint64_t Connection::video_frames_received() const {
  std::lock_guard lock(mu_);
  return video_received_;
}

double Connection::SilentSeconds() const {
  std::lock_guard lock(mu_);
  return static_cast<double>(NowNs() - last_received_ns_) * 1e-9;
}

bool Connection::closed() const {
  std::lock_guard lock(mu_);
  return closed_;
}

bool Connection::WaitClosed(double timeout_s) {
  std::unique_lock lock(mu_);
  return cv_.wait_until(lock, Deadline(timeout_s), [&] { return closed_; });
}

void Connection::ReadLoop() {
  // Frame by frame: header, then body; the server never sends oversized frames.
  std::string body;
  unsigned char header[wire::kFrameHeaderBytes];
  for (;;) {
    boost::system::error_code ec;
    asio::read(socket_, asio::buffer(header), ec);
    if (ec) break;
    const uint32_t n = wire::ReadFrameLength(header);
    if (n > (64u << 20)) break;
    body.resize(n);
    asio::read(socket_, asio::buffer(body), ec);
    if (ec) break;
    const uint64_t received = NowNs();
    wire::ServerMessage m;
    std::string why;
    if (!wire::ParseServerMessage(body, &m, &why)) continue;
    Dispatch(m, received);
  }
  std::lock_guard lock(mu_);
  closed_ = true;
  cv_.notify_all();
}

void Connection::Dispatch(wire::ServerMessage& m, uint64_t received_ns) {
  if (m.has_state() && on_state_) on_state_(m.state(), received_ns);
  if (m.has_channel_frame() && on_video_) on_video_(m.channel_frame());
  std::lock_guard lock(mu_);
  last_received_ns_ = received_ns;
  switch (m.body_case()) {
    case wire::ServerMessage::kWelcome:
      welcome_ = m.welcome();
      handshake_done_ = true;
      break;
    case wire::ServerMessage::kRefused:
      refused_ = m.refused();
      handshake_done_ = true;
      break;
    case wire::ServerMessage::kState:
      latest_ = std::make_shared<const wire::State>(std::move(*m.mutable_state()));
      break;
    case wire::ServerMessage::kChannelFrame: {
      // Only the newest per channel is kept.
      auto f = std::make_shared<const wire::ChannelFrame>(std::move(*m.mutable_channel_frame()));
      video_[f->channel()] = f;
      ++video_received_;
      break;
    }
    case wire::ServerMessage::kChannelList:
      channel_list_ = m.channel_list();
      ++lists_received_;
      break;
    case wire::ServerMessage::kRecordingList:
      recording_list_ = m.recording_list();
      ++recording_lists_received_;
      break;
    case wire::ServerMessage::kDebriefJobs:
      debrief_jobs_ = m.debrief_jobs();
      ++debrief_lists_received_;
      break;
    case wire::ServerMessage::kTextMessage:
      texts_.push_back(m.text_message());
      if (texts_.size() > 100) texts_.pop_front();
      break;
    case wire::ServerMessage::kResultList:
      result_list_ = m.result_list();
      ++result_lists_received_;
      break;
    case wire::ServerMessage::kEvent:
      // Bounded: a client that never takes events keeps the newest 1000.
      events_.push_back(m.event());
      if (events_.size() > 1000) events_.pop_front();
      break;
    case wire::ServerMessage::kResult:
      results_[m.result().request_id()] = m.result();
      break;
    case wire::ServerMessage::kError:
      // An error answering a command is that command's (failed) result.
      if (m.error().request_id() != 0) {
        wire::CommandResult r;
        r.set_request_id(m.error().request_id());
        r.set_ok(false);
        r.set_code(m.error().code());
        r.set_reason(m.error().reason());
        results_[r.request_id()] = r;
      }
      errors_.push_back(m.error());
      if (errors_.size() > 1000) errors_.pop_front();
      break;
    default:
      break;
  }
  cv_.notify_all();
}

}  // namespace cox::client
