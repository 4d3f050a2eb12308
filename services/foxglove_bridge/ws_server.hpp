// The bridge's WebSocket server: Foxglove's protocol over websocketpp (Asio,
// standalone), on a thread of its own. Whoever publishes (the bridge node,
// on the graph's side) only puts frames into each subscribed client's
// bounded queue and then, once for all it put, wakes the server's thread
// (send_queued: a wake-up per sample cost a lockstep run as much as the
// frames themselves, docs/performance.md); that thread alone touches
// sockets, and sends a client more only while its socket takes it. So a slow
// client loses its own oldest messages, counted, and slows no one else.
// GET / on the same port serves the live page. With a certificate it speaks
// TLS (websocketpp's Asio TLS over OpenSSL); with a token it answers only
// requests that carry it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ddsbot_foxglove/client_queue.hpp"
#include "ddsbot_foxglove/protocol.hpp"
#include "ddsbot_foxglove/session.hpp"

namespace ddsbot::bridge {

struct ServerOptions {
  std::string address = "127.0.0.1";
  int port = 8765;
  std::size_t client_queue_messages = 2048;
  std::string name;                       // serverInfo's name
  std::vector<std::string> capabilities;  // serverInfo's
  std::string page_html;                  // GET /
  // wss:// and https:// with this certificate (chain) and key, both PEM;
  // empty: ws:// and http://.
  std::string tls_certificate;
  std::string tls_key;
  // Non-empty: every request (the WebSocket, the page) must present it, as
  // ?token= or "Authorization: Bearer"; others get 401.
  std::string token;
};

struct ServerStats {
  std::size_t clients = 0;          // connected now
  std::uint64_t connections = 0;    // since the start
  std::uint64_t sent = 0;           // message frames handed to sockets
  std::uint64_t dropped = 0;        // message frames dropped from full queues
  std::uint64_t refused = 0;        // client frames answered with an error status
  // From a sample's writing (its DDS source time) to its frame handed to the
  // client's socket, over every frame sent: ns.
  std::uint64_t latency_count = 0;
  std::int64_t latency_p50_ns = 0, latency_p99_ns = 0, latency_max_ns = 0;
};

class WsServer {
 public:
  WsServer(ServerOptions options, std::vector<foxglove::ServerChannel> channels,
           foxglove::SessionPolicy policy, foxglove::Host& host);
  ~WsServer();
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  // Binds and starts the server's thread; throws std::runtime_error naming
  // the address and port when it cannot listen.
  void start();
  void stop();

  // Any thread; never waits on a socket.
  // `source_ns`: when the sample was written (wall clock), for the latency.
  void publish(std::uint32_t channel_id, std::uint64_t log_time_ns, const std::uint8_t* data,
               std::size_t size, std::int64_t source_ns = 0);
  void publish_time(std::uint64_t time_ns);  // to every client (capability "time")
  // Hands what publish and publish_time queued to the server's thread.
  void send_queued();

  ServerStats stats() const;
  // Some client is subscribed to the channel (cheap when none is connected).
  bool wanted(std::uint32_t channel_id) const;

  struct Impl;  // websocketpp, plain or TLS (ws_server.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ddsbot::bridge
