// The Foxglove protocol as bytes and one client's session, without a
// socket: frame layouts written out byte by byte from the spec, every kind
// of bad client frame, and the bounded queue dropping its oldest.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ddsbot_foxglove/client_queue.hpp"
#include "ddsbot_foxglove/protocol.hpp"
#include "ddsbot_foxglove/session.hpp"

namespace ddsbot::foxglove {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionTimeAndPayloadLittleEndian) {
  const std::uint8_t payload[] = {0xAA, 0xBB};
  const std::string f = message_data(0x01020304u, 0x1122334455667788ull, payload, 2);
  // 1 opcode + 4 subscription id + 8 log time + 2 payload = 15 bytes.
  const std::string expected("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11\xAA\xBB", 15);
  EXPECT_EQ(f, expected);
}

TEST(FoxgloveProtocol, TimeIsOpcodeTwoAndNanoseconds) {
  // 1.5 s = 1 500 000 000 ns = 0x59682F00.
  EXPECT_EQ(time_frame(1'500'000'000ull), std::string("\x02\x00\x2F\x68\x59\x00\x00\x00\x00", 9));
}

TEST(FoxgloveProtocol, ServerMessagesCarryTheSpecsFieldNames) {
  const json info = json::parse(server_info("ddsbot", {kCapTime}, {"cdr"}, "7"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json::array({"time"}));
  EXPECT_EQ(info["sessionId"], "7");
  const json ad = json::parse(advertise({{3, "t", "cdr", "a::B", "struct B {};", "omgidl"}}));
  EXPECT_EQ(ad["channels"][0], (json{{"id", 3}, {"topic", "t"}, {"encoding", "cdr"}, {"schemaName", "a::B"},
                                     {"schema", "struct B {};"}, {"schemaEncoding", "omgidl"}}));
  const json values = json::parse(parameter_values({{"k", 2.5}}, std::string("r1")));
  EXPECT_EQ(values, (json{{"op", "parameterValues"}, {"parameters", {{{"name", "k"}, {"value", 2.5}}}}, {"id", "r1"}}));
}

TEST(FoxgloveProtocol, BadClientFramesSayWhatIsWrong) {
  EXPECT_FALSE(parse_text("{").op);
  EXPECT_NE(parse_text("{").error.find("not JSON"), std::string::npos);
  EXPECT_FALSE(parse_text("[1]").op);
  EXPECT_FALSE(parse_text(R"({"op": 3})").op);
  EXPECT_FALSE(parse_text(R"({"op": "subscribe", "subscriptions": [{"id": -1, "channelId": 1}]})").op);
  EXPECT_FALSE(parse_text(R"({"op": "subscribe", "subscriptions": [{"id": 4294967296, "channelId": 1}]})").op);
  EXPECT_FALSE(parse_text(R"({"op": "unsubscribe", "subscriptionIds": "x"})").op);
  EXPECT_FALSE(parse_binary(std::string_view()).op);
  EXPECT_FALSE(parse_binary(std::string("\x01\x00\x00", 3)).op);  // shorter than 5 bytes
  EXPECT_FALSE(parse_binary(std::string("\x02\x00\x00\x00\x00", 5)).op);  // a service call: not offered
  const Parsed unknown = parse_text(R"({"op": "fetchAsset"})");
  ASSERT_TRUE(unknown.op);
  EXPECT_TRUE(std::holds_alternative<Unsupported>(*unknown.op));
  const Parsed message = parse_binary(std::string("\x01\x07\x00\x00\x00hi", 7));
  ASSERT_TRUE(message.op);
  EXPECT_EQ(std::get<ClientMessage>(*message.op).channel_id, 7u);
  EXPECT_EQ(std::get<ClientMessage>(*message.op).payload, "hi");
}

class FakeHost final : public Host {
 public:
  std::vector<Parameter> parameters(const std::vector<std::string>& names) const override {
    std::vector<Parameter> out;
    for (const Parameter& p : values) {
      if (names.empty() || std::find(names.begin(), names.end(), p.name) != names.end()) out.push_back(p);
    }
    return out;
  }
  std::string set_parameter(const Parameter&) override { return "read-only"; }
  std::string publish(const std::string& topic, const std::string& encoding,
                      const std::string& payload) override {
    published.push_back(topic + "|" + encoding + "|" + payload);
    return payload == "bad" ? "does not decode" : "";
  }
  std::vector<Parameter> values{{"a", 1}, {"b", true}};
  std::vector<std::string> published;
};

int level_of(const Frame& f) { return json::parse(f.bytes).value("level", -1); }

std::vector<ServerChannel> two_channels() {
  return {{1, "x", "cdr", "X", "", "omgidl"}, {2, "y", "json", "Y", "", "jsonschema"}};
}

TEST(FoxgloveSession, SubscriptionsMapChannelsToTheClientsIds) {
  FakeHost host;
  const auto channels = two_channels();
  Session s(channels, {}, host);
  EXPECT_TRUE(s.on_text(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":2}]})").empty());
  EXPECT_EQ(s.subscription_of(2), 10u);
  EXPECT_FALSE(s.subscription_of(1));
  // A channel that does not exist, an id taken, a channel twice: three errors.
  const auto replies = s.on_text(
      R"({"op":"subscribe","subscriptions":[{"id":11,"channelId":9},{"id":10,"channelId":1},{"id":12,"channelId":2}]})");
  ASSERT_EQ(replies.size(), 3u);
  for (const Frame& f : replies) EXPECT_EQ(level_of(f), 2);
  EXPECT_TRUE(s.on_text(R"({"op":"unsubscribe","subscriptionIds":[10]})").empty());
  EXPECT_FALSE(s.subscription_of(2));
  EXPECT_EQ(s.on_text(R"({"op":"unsubscribe","subscriptionIds":[10]})").size(), 1u);
  EXPECT_EQ(s.refused(), 4u);
}

TEST(FoxgloveSession, AClientPublishesTheDriveTopicOnlyAndOnlyWhenAllowed) {
  FakeHost host;
  const auto channels = two_channels();
  const std::string ad = R"({"op":"advertise","channels":[{"id":5,"topic":"drive","encoding":"json"}]})";
  const std::string msg("\x01\x05\x00\x00\x00{}", 7);
  Session closed(channels, {false, "drive", {"json"}}, host);
  EXPECT_EQ(closed.on_text(ad).size(), 1u);   // refused: driving is off
  EXPECT_EQ(closed.on_binary(msg).size(), 1u);  // so channel 5 is unknown
  EXPECT_TRUE(host.published.empty());

  Session open(channels, {true, "drive", {"json"}}, host);
  EXPECT_EQ(open.on_text(R"({"op":"advertise","channels":[{"id":6,"topic":"other","encoding":"json"}]})").size(), 1u);
  EXPECT_EQ(open.on_text(R"({"op":"advertise","channels":[{"id":7,"topic":"drive","encoding":"ros1"}]})").size(), 1u);
  EXPECT_TRUE(open.on_text(ad).empty());
  EXPECT_TRUE(open.on_binary(msg).empty());
  EXPECT_EQ(host.published, std::vector<std::string>{"drive|json|{}"});
  EXPECT_EQ(open.on_binary(std::string("\x01\x05\x00\x00\x00" "bad", 8)).size(), 1u);  // the host's refusal
}

TEST(FoxgloveSession, ParametersAreReadAndASetIsAnsweredWithTheValuesAfterIt) {
  FakeHost host;
  const auto channels = two_channels();
  Session s(channels, {}, host);
  const auto all = s.on_text(R"({"op":"getParameters","parameterNames":[],"id":"q"})");
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(json::parse(all[0].bytes)["parameters"].size(), 2u);
  const auto set = s.on_text(R"({"op":"setParameters","parameters":[{"name":"a","value":5}],"id":"s"})");
  ASSERT_EQ(set.size(), 2u);  // the refusal, then the value as it is
  EXPECT_EQ(level_of(set[0]), 2);
  EXPECT_EQ(json::parse(set[1].bytes)["parameters"][0]["value"], 1);
}

TEST(FoxgloveClientQueue, WhenFullTheOldestGoesAndIsCounted) {
  ClientQueue q(3);
  for (int i = 0; i < 5; ++i) q.push(Frame{true, std::to_string(i)});
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 2u);
  EXPECT_EQ(q.pop().bytes, "2");  // 0 and 1 were dropped
  EXPECT_EQ(q.pop().bytes, "3");
  EXPECT_EQ(q.pop().bytes, "4");
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace ddsbot::foxglove
