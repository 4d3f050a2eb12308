#include "ws_server.hpp"

#define ASIO_STANDALONE
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ddsbot_core/latency_histogram.hpp"
#include "ddsbot_node/log.hpp"

namespace ddsbot::bridge {

using foxglove::Frame;
using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

namespace {

// A client's socket may hold this much unsent before the rest waits in its
// queue (where the oldest is dropped): the socket's own buffer is unbounded.
constexpr std::size_t kMaxBufferedBytes = 1u << 20;
// While a socket is full, look again this often.
constexpr auto kRetryPeriod = std::chrono::milliseconds(2);
// A frame from a client larger than this closes its connection (1009,
// "message too big"): the bridge takes small requests only.
constexpr std::size_t kMaxClientFrameBytes = 1u << 20;

}  // namespace

struct Client {
  Client(Handle h, const std::vector<foxglove::ServerChannel>& channels,
         foxglove::SessionPolicy policy, foxglove::Host& host, std::size_t capacity)
      : handle(std::move(h)), session(channels, std::move(policy), host), queue(capacity) {}
  Handle handle;
  std::mutex mutex;  // session and queue
  foxglove::Session session;
  foxglove::ClientQueue queue;
  std::atomic<bool> flush_posted{false};
  bool retry_pending = false;  // the server thread's own
};

struct WsServer::Impl {
  ServerOptions options;
  std::vector<foxglove::ServerChannel> channels;
  foxglove::SessionPolicy policy;
  foxglove::Host& host;
  Server server;
  std::thread thread;
  mutable std::mutex clients_mutex;
  std::map<Handle, std::shared_ptr<Client>, std::owner_less<Handle>> clients;
  std::atomic<std::uint64_t> connections{0}, sent{0}, dropped_closed{0}, refused_closed{0};
  std::atomic<bool> running{false};
  std::atomic<std::size_t> open_clients{0};
  mutable std::mutex latency_mutex;
  core::LatencyHistogram latency;  // the server's thread records, stats() reads
  std::uint64_t session_counter = 0;

  Impl(ServerOptions o, std::vector<foxglove::ServerChannel> c, foxglove::SessionPolicy p,
       foxglove::Host& h)
      : options(std::move(o)), channels(std::move(c)), policy(std::move(p)), host(h) {}

  std::vector<std::shared_ptr<Client>> snapshot() const {
    std::lock_guard<std::mutex> lock(clients_mutex);
    std::vector<std::shared_ptr<Client>> out;
    out.reserve(clients.size());
    for (const auto& [h, c] : clients) out.push_back(c);
    return out;
  }

  void send_now(const Handle& h, const Frame& f) {
    websocketpp::lib::error_code ec;
    server.send(h, f.bytes,
                f.binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text, ec);
  }

  // Wake the server's thread for a client, once per batch of frames.
  void post_flush(const std::shared_ptr<Client>& c) {
    if (c->flush_posted.exchange(true)) return;
    std::weak_ptr<Client> weak = c;
    asio::post(server.get_io_service(), [this, weak] {
      if (auto client = weak.lock()) flush(client);
    });
  }

  // The server's thread: frames from the queue to the socket while it takes them.
  void flush(const std::shared_ptr<Client>& c) {
    c->flush_posted = false;
    websocketpp::lib::error_code ec;
    Server::connection_ptr con = server.get_con_from_hdl(c->handle, ec);
    if (ec || con->get_state() != websocketpp::session::state::open) return;
    while (con->get_buffered_amount() < kMaxBufferedBytes) {
      Frame f;
      {
        std::lock_guard<std::mutex> lock(c->mutex);
        if (c->queue.empty()) return;
        f = c->queue.pop();
      }
      send_now(c->handle, f);
      ++sent;
      if (f.source_ns > 0) {
        const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count();
        std::lock_guard<std::mutex> lock(latency_mutex);
        latency.record(now_ns - f.source_ns);
      }
    }
    if (c->retry_pending) return;
    c->retry_pending = true;
    auto timer = std::make_shared<asio::steady_timer>(server.get_io_service(), kRetryPeriod);
    std::weak_ptr<Client> weak = c;
    timer->async_wait([this, weak, timer](const asio::error_code&) {
      if (auto client = weak.lock()) {
        client->retry_pending = false;
        flush(client);
      }
    });
  }

  void on_open(Handle h) {
    auto client = std::make_shared<Client>(h, channels, policy, host, options.client_queue_messages);
    {
      std::lock_guard<std::mutex> lock(clients_mutex);
      clients[h] = client;
      open_clients = clients.size();
    }
    ++connections;
    send_now(h, Frame{false, foxglove::server_info(options.name, options.capabilities,
                                                   {"json", "cdr"},
                                                   std::to_string(++session_counter))});
    send_now(h, Frame{false, foxglove::advertise(channels)});
  }

  void on_close(Handle h) {
    std::lock_guard<std::mutex> lock(clients_mutex);
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    {
      std::lock_guard<std::mutex> client_lock(it->second->mutex);
      dropped_closed += it->second->queue.dropped();
      refused_closed += it->second->session.refused();
    }
    clients.erase(it);
    open_clients = clients.size();
  }

  void on_message(Handle h, const Server::message_ptr& message) {
    std::shared_ptr<Client> client;
    {
      std::lock_guard<std::mutex> lock(clients_mutex);
      const auto it = clients.find(h);
      if (it == clients.end()) return;
      client = it->second;
    }
    std::vector<Frame> replies;
    {
      std::lock_guard<std::mutex> lock(client->mutex);
      replies = message->get_opcode() == websocketpp::frame::opcode::text
                    ? client->session.on_text(message->get_payload())
                    : client->session.on_binary(message->get_payload());
    }
    for (const Frame& f : replies) send_now(h, f);
  }

  void on_http(Handle h) {
    Server::connection_ptr con = server.get_con_from_hdl(h);
    const std::string resource = con->get_resource();
    if (resource == "/" || resource == "/index.html") {
      con->set_status(websocketpp::http::status_code::ok);
      con->append_header("Content-Type", "text/html; charset=utf-8");
      con->append_header("Cache-Control", "no-store");
      con->set_body(options.page_html);
    } else {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain");
      con->set_body("not found: the live page is at /\n");
    }
  }

  // A WebSocket client must ask for Foxglove's subprotocol.
  bool on_validate(Handle h) {
    Server::connection_ptr con = server.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == foxglove::kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    con->set_body(std::string("ask for the WebSocket subprotocol ") + foxglove::kSubprotocol + "\n");
    return false;
  }
};

WsServer::WsServer(ServerOptions options, std::vector<foxglove::ServerChannel> channels,
                   foxglove::SessionPolicy policy, foxglove::Host& host)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(channels), std::move(policy), host)) {
  Server& s = impl_->server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
  s.set_max_message_size(kMaxClientFrameBytes);
  Impl* impl = impl_.get();
  s.set_open_handler([impl](Handle h) { impl->on_open(h); });
  s.set_close_handler([impl](Handle h) { impl->on_close(h); });
  s.set_fail_handler([impl](Handle h) { impl->on_close(h); });
  s.set_message_handler([impl](Handle h, Server::message_ptr m) { impl->on_message(h, m); });
  s.set_http_handler([impl](Handle h) { impl->on_http(h); });
  s.set_validate_handler([impl](Handle h) { return impl->on_validate(h); });
}

WsServer::~WsServer() { stop(); }

void WsServer::start() {
  Server& s = impl_->server;
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(impl_->options.address, ec);
  if (ec) throw std::runtime_error("bridge.address " + impl_->options.address + ": " + ec.message());
  const asio::ip::tcp::endpoint endpoint(address, static_cast<unsigned short>(impl_->options.port));
  websocketpp::lib::error_code wec;
  s.listen(endpoint, wec);
  if (wec) {
    throw std::runtime_error("cannot listen on " + impl_->options.address + ":" +
                             std::to_string(impl_->options.port) + ": " + wec.message());
  }
  s.start_accept(wec);
  if (wec) throw std::runtime_error("cannot accept connections: " + wec.message());
  impl_->running = true;
  impl_->thread = std::thread([this] {
    try {
      impl_->server.run();
    } catch (const std::exception& e) {
      log::warn("bridge: the WebSocket server stopped: %s", e.what());
    }
  });
}

void WsServer::stop() {
  if (!impl_->running.exchange(false)) return;
  asio::post(impl_->server.get_io_service(), [impl = impl_.get()] {
    websocketpp::lib::error_code ec;
    impl->server.stop_listening(ec);
    for (const auto& c : impl->snapshot()) {
      impl->server.close(c->handle, websocketpp::close::status::going_away, "the run ended", ec);
    }
  });
  // Closing handshakes get a moment; then the loop stops regardless.
  auto timer = std::make_shared<asio::steady_timer>(impl_->server.get_io_service(),
                                                    std::chrono::milliseconds(200));
  timer->async_wait([impl = impl_.get(), timer](const asio::error_code&) { impl->server.stop(); });
  if (impl_->thread.joinable()) impl_->thread.join();
}

bool WsServer::wanted(std::uint32_t channel_id) const {
  if (impl_->open_clients == 0) return false;
  for (const auto& c : impl_->snapshot()) {
    std::lock_guard<std::mutex> lock(c->mutex);
    if (c->session.subscription_of(channel_id)) return true;
  }
  return false;
}

void WsServer::publish(std::uint32_t channel_id, std::uint64_t log_time_ns,
                       const std::uint8_t* data, std::size_t size, std::int64_t source_ns) {
  if (impl_->open_clients == 0) return;
  for (const auto& c : impl_->snapshot()) {
    {
      std::lock_guard<std::mutex> lock(c->mutex);
      const std::optional<std::uint32_t> sub = c->session.subscription_of(channel_id);
      if (!sub) continue;
      c->queue.push(Frame{true, foxglove::message_data(*sub, log_time_ns, data, size), source_ns});
    }
    impl_->post_flush(c);
  }
}

void WsServer::publish_time(std::uint64_t time_ns) {
  if (impl_->open_clients == 0) return;
  for (const auto& c : impl_->snapshot()) {
    {
      std::lock_guard<std::mutex> lock(c->mutex);
      c->queue.push(Frame{true, foxglove::time_frame(time_ns)});
    }
    impl_->post_flush(c);
  }
}

ServerStats WsServer::stats() const {
  ServerStats s;
  s.connections = impl_->connections;
  s.sent = impl_->sent;
  s.dropped = impl_->dropped_closed;
  s.refused = impl_->refused_closed;
  {
    std::lock_guard<std::mutex> lock(impl_->latency_mutex);
    s.latency_count = impl_->latency.count();
    s.latency_p50_ns = impl_->latency.quantile_ns(0.5);
    s.latency_p99_ns = impl_->latency.quantile_ns(0.99);
    s.latency_max_ns = impl_->latency.max_ns();
  }
  for (const auto& c : impl_->snapshot()) {
    std::lock_guard<std::mutex> lock(c->mutex);
    s.dropped += c->queue.dropped();
    s.refused += c->session.refused();
    ++s.clients;
  }
  return s;
}

}  // namespace ddsbot::bridge
