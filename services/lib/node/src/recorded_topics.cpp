#include "ddsbot_node/recorded_topics.hpp"

#include <stdexcept>

#include "ddsbot_node/topics.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/LinkPubSubTypes.h"
#include "msg/MonitorPubSubTypes.h"
#include "msg/ParameterPubSubTypes.h"
#include "msg/RecorderPubSubTypes.h"
#include "msg/StatusPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "msg/schemas.hpp"

namespace ddsbot::topics {

namespace {
template <class PubSub>
std::string type_name() {
  return PubSub().getName();
}
}  // namespace

std::vector<RecordedTopic> recorded_topics() {
  std::vector<RecordedTopic> out;
  for (core::Side side : core::kSides) {
    out.push_back({topics::wheel_state(side), type_name<msg::WheelStatePubSubType>()});
    out.push_back({topics::wheel_command(side), type_name<msg::WheelCommandPubSubType>()});
    out.push_back({topics::wheel_setpoint(side), type_name<msg::WheelSetpointPubSubType>()});
  }
  out.push_back({topics::kBodyCommand, type_name<msg::BodyCommandPubSubType>()});
  out.push_back({topics::kOdometry, type_name<msg::OdometryEstimatePubSubType>()});
  out.push_back({topics::kOdometryResume, type_name<msg::OdometryEstimatePubSubType>()});
  out.push_back({topics::kGroundTruth, type_name<msg::Pose2DPubSubType>()});
  out.push_back({topics::kTickDigest, type_name<msg::TickDigestBatchPubSubType>()});
  out.push_back({topics::kLinkHealth, type_name<msg::LinkHealthPubSubType>()});
  out.push_back({topics::kStatus, type_name<msg::ServiceStatusPubSubType>()});
  out.push_back({topics::kParameterChange, type_name<msg::ParameterChangePubSubType>()});
  return out;
}

bool batched_in_lockstep(std::string_view topic) {
  for (core::Side side : core::kSides) {
    if (topic == wheel_state(side) || topic == wheel_command(side) ||
        topic == wheel_setpoint(side)) {
      return true;
    }
  }
  return topic == kBodyCommand || topic == kOdometry || topic == kGroundTruth;
}

std::string_view schema_of(std::string_view type_name) {
  for (const msg::SchemaText& s : msg::kSchemaTexts) {
    if (s.type_name == type_name) return s.idl;
  }
  throw std::logic_error("no IDL schema for " + std::string(type_name));
}

}  // namespace ddsbot::topics
