#include "ws_server.hpp"

#define ASIO_STANDALONE
#include <websocketpp/config/asio.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <openssl/crypto.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ddsbot_core/latency_histogram.hpp"
#include "ddsbot_node/log.hpp"

namespace ddsbot::bridge {

using foxglove::Frame;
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

// The value of `name` in a request's query ("/?token=abc": "abc").
std::string query_value(const std::string& resource, const std::string& name) {
  const std::size_t question = resource.find('?');
  if (question == std::string::npos) return "";
  std::size_t at = question + 1;
  while (at < resource.size()) {
    const std::size_t end = std::min(resource.find('&', at), resource.size());
    const std::string pair = resource.substr(at, end - at);
    if (pair.rfind(name + "=", 0) == 0) return pair.substr(name.size() + 1);
    at = end + 1;
  }
  return "";
}

std::string path_of(const std::string& resource) { return resource.substr(0, resource.find('?')); }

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

// What WsServer does, whatever its transport (plain or TLS).
struct WsServer::Impl {
  virtual ~Impl() = default;
  virtual void start() = 0;
  virtual void stop() = 0;
  virtual void publish(std::uint32_t channel_id, std::uint64_t log_time_ns,
                       const std::uint8_t* data, std::size_t size, std::int64_t source_ns) = 0;
  virtual void publish_time(std::uint64_t time_ns) = 0;
  virtual void send_queued() = 0;
  virtual ServerStats stats() const = 0;
  virtual bool wanted(std::uint32_t channel_id) const = 0;
};

namespace {

// websocketpp's server for its config: asio (ws://) or asio_tls (wss://).
template <typename Config>
struct ServerImpl final : WsServer::Impl {
  using Server = websocketpp::server<Config>;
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

  ServerImpl(ServerOptions o, std::vector<foxglove::ServerChannel> c, foxglove::SessionPolicy p,
             foxglove::Host& h)
      : options(std::move(o)), channels(std::move(c)), policy(std::move(p)), host(h) {
    Server& s = server;
    s.clear_access_channels(websocketpp::log::alevel::all);
    s.clear_error_channels(websocketpp::log::elevel::all);
    s.init_asio();
    s.set_reuse_addr(true);
    s.set_max_message_size(kMaxClientFrameBytes);
    s.set_open_handler([this](Handle h) { on_open(h); });
    s.set_close_handler([this](Handle h) { on_close(h); });
    s.set_fail_handler([this](Handle h) { on_close(h); });
    s.set_message_handler([this](Handle h, typename Server::message_ptr m) { on_message(h, m); });
    s.set_http_handler([this](Handle h) { on_http(h); });
    s.set_validate_handler([this](Handle h) { return on_validate(h); });
    set_tls(s);
  }
  ~ServerImpl() override { stop(); }

  // TLS: the certificate and key of the options, TLS 1.2 or later.
  std::shared_ptr<asio::ssl::context> tls_context() const {
    auto context = std::make_shared<asio::ssl::context>(asio::ssl::context::tls_server);
    context->set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                         asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 |
                         asio::ssl::context::no_tlsv1_1);
    context->use_certificate_chain_file(options.tls_certificate);
    context->use_private_key_file(options.tls_key, asio::ssl::context::pem);
    return context;
  }
  void set_tls(websocketpp::server<websocketpp::config::asio>&) {}
  void set_tls(websocketpp::server<websocketpp::config::asio_tls>& s) {
    s.set_tls_init_handler([this](Handle) { return tls_context(); });
  }
  // At start, not at the first client: a certificate that does not load, or
  // a key that is not its, refuses the bridge.
  void check_tls(websocketpp::server<websocketpp::config::asio>&) const {}
  void check_tls(websocketpp::server<websocketpp::config::asio_tls>&) const {
    try {
      auto context = tls_context();
      if (SSL_CTX_check_private_key(context->native_handle()) != 1) {
        throw asio::system_error(asio::error::invalid_argument, "SSL_CTX_check_private_key");
      }
    } catch (const asio::system_error& e) {
      throw std::runtime_error("bridge.tls_key " + options.tls_key +
                               " does not go with bridge.tls_certificate " +
                               options.tls_certificate +
                               " (a file missing, not PEM, or a key that is not the "
                               "certificate's): " + e.what());
    }
  }

  // The token, when the options have one: from the query (?token=) or an
  // "Authorization: Bearer" header, compared in constant time.
  bool authorized(const typename Server::connection_ptr& con) const {
    if (options.token.empty()) return true;
    std::string given = query_value(con->get_resource(), "token");
    const std::string header = con->get_request_header("Authorization");
    if (given.empty() && header.rfind("Bearer ", 0) == 0) given = header.substr(7);
    return given.size() == options.token.size() &&
           CRYPTO_memcmp(given.data(), options.token.data(), given.size()) == 0;
  }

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

  // Wake the server's thread for a client, once per batch of frames: while a
  // flush is posted or a full socket's retry is pending, nobody posts again.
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
    typename Server::connection_ptr con = server.get_con_from_hdl(c->handle, ec);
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
    // The socket is full: the retry flushes. Until it does, publishers only
    // queue (a client that never reads would otherwise wake this thread for
    // every sample, to find its socket still full).
    c->flush_posted = true;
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

  void on_message(Handle h, const typename Server::message_ptr& message) {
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
    typename Server::connection_ptr con = server.get_con_from_hdl(h);
    const std::string resource = path_of(con->get_resource());
    if (!authorized(con)) {
      con->set_status(websocketpp::http::status_code::unauthorized);
      con->append_header("Content-Type", "text/plain");
      con->set_body("this bridge needs its token: open /?token=TOKEN (bridge.token_file)\n");
    } else if (resource == "/" || resource == "/index.html") {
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
    typename Server::connection_ptr con = server.get_con_from_hdl(h);
    if (!authorized(con)) {
      con->set_status(websocketpp::http::status_code::unauthorized);
      con->set_body("this bridge needs its token: ?token=TOKEN or Authorization: Bearer TOKEN\n");
      return false;
    }
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == foxglove::kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    con->set_body(std::string("ask for the WebSocket subprotocol ") + foxglove::kSubprotocol + "\n");
    return false;
  }

  void start() override {
    Server& s = server;
    check_tls(s);
    asio::error_code ec;
    const asio::ip::address address = asio::ip::make_address(options.address, ec);
    if (ec) throw std::runtime_error("bridge.address " + options.address + ": " + ec.message());
    const asio::ip::tcp::endpoint endpoint(address, static_cast<unsigned short>(options.port));
    websocketpp::lib::error_code wec;
    s.listen(endpoint, wec);
    if (wec) {
      throw std::runtime_error("cannot listen on " + options.address + ":" +
                               std::to_string(options.port) + ": " + wec.message());
    }
    s.start_accept(wec);
    if (wec) throw std::runtime_error("cannot accept connections: " + wec.message());
    running = true;
    thread = std::thread([this] {
      try {
        server.run();
      } catch (const std::exception& e) {
        log::warn("bridge: the WebSocket server stopped: %s", e.what());
      }
    });
  }

  void stop() override {
    if (!running.exchange(false)) return;
    asio::post(server.get_io_service(), [this] {
      websocketpp::lib::error_code ec;
      server.stop_listening(ec);
      for (const auto& c : snapshot()) {
        server.close(c->handle, websocketpp::close::status::going_away, "the run ended", ec);
      }
    });
    // Closing handshakes get a moment; then the loop stops regardless.
    auto timer = std::make_shared<asio::steady_timer>(server.get_io_service(),
                                                      std::chrono::milliseconds(200));
    timer->async_wait([this, timer](const asio::error_code&) { server.stop(); });
    if (thread.joinable()) thread.join();
  }

  bool wanted(std::uint32_t channel_id) const override {
    if (open_clients == 0) return false;
    for (const auto& c : snapshot()) {
      std::lock_guard<std::mutex> lock(c->mutex);
      if (c->session.subscription_of(channel_id)) return true;
    }
    return false;
  }

  void publish(std::uint32_t channel_id, std::uint64_t log_time_ns, const std::uint8_t* data,
               std::size_t size, std::int64_t source_ns) override {
    if (open_clients == 0) return;
    for (const auto& c : snapshot()) {
      std::lock_guard<std::mutex> lock(c->mutex);
      const std::optional<std::uint32_t> sub = c->session.subscription_of(channel_id);
      if (!sub) continue;
      c->queue.push(Frame{true, foxglove::message_data(*sub, log_time_ns, data, size), source_ns});
    }
  }

  void publish_time(std::uint64_t time_ns) override {
    if (open_clients == 0) return;
    for (const auto& c : snapshot()) {
      std::lock_guard<std::mutex> lock(c->mutex);
      c->queue.push(Frame{true, foxglove::time_frame(time_ns)});
    }
  }

  void send_queued() override {
    if (open_clients == 0) return;
    for (const auto& c : snapshot()) {
      bool queued = false;
      {
        std::lock_guard<std::mutex> lock(c->mutex);
        queued = !c->queue.empty();
      }
      if (queued) post_flush(c);
    }
  }

  ServerStats stats() const override {
    ServerStats s;
    s.connections = connections;
    s.sent = sent;
    s.dropped = dropped_closed;
    s.refused = refused_closed;
    {
      std::lock_guard<std::mutex> lock(latency_mutex);
      s.latency_count = latency.count();
      s.latency_p50_ns = latency.quantile_ns(0.5);
      s.latency_p99_ns = latency.quantile_ns(0.99);
      s.latency_max_ns = latency.max_ns();
    }
    for (const auto& c : snapshot()) {
      std::lock_guard<std::mutex> lock(c->mutex);
      s.dropped += c->queue.dropped();
      s.refused += c->session.refused();
      ++s.clients;
    }
    return s;
  }
};

}  // namespace

WsServer::WsServer(ServerOptions options, std::vector<foxglove::ServerChannel> channels,
                   foxglove::SessionPolicy policy, foxglove::Host& host) {
  if (options.tls_certificate.empty()) {
    impl_ = std::make_unique<ServerImpl<websocketpp::config::asio>>(
        std::move(options), std::move(channels), std::move(policy), host);
  } else {
    impl_ = std::make_unique<ServerImpl<websocketpp::config::asio_tls>>(
        std::move(options), std::move(channels), std::move(policy), host);
  }
}

WsServer::~WsServer() { impl_->stop(); }

void WsServer::start() { impl_->start(); }

void WsServer::stop() { impl_->stop(); }

bool WsServer::wanted(std::uint32_t channel_id) const { return impl_->wanted(channel_id); }

void WsServer::publish(std::uint32_t channel_id, std::uint64_t log_time_ns,
                       const std::uint8_t* data, std::size_t size, std::int64_t source_ns) {
  impl_->publish(channel_id, log_time_ns, data, size, source_ns);
}

void WsServer::publish_time(std::uint64_t time_ns) { impl_->publish_time(time_ns); }

void WsServer::send_queued() { impl_->send_queued(); }

ServerStats WsServer::stats() const { return impl_->stats(); }

}  // namespace ddsbot::bridge
