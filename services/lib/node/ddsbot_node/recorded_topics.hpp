// What a recording holds: every topic of a run, each an MCAP channel whose
// messages are the samples' CDR bytes and whose schema is the type's IDL
// text; and the metadata records that make a recording stand alone.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ddsbot::topics {

inline constexpr const char* kMessageEncoding = "cdr";
inline constexpr const char* kSchemaEncoding = "omgidl";

// Metadata records (MCAP's name -> key/value map).
inline constexpr const char* kRunMetadata = "ddsbot.run";            // run_id, mode, version
inline constexpr const char* kConfigMetadata = "ddsbot.config";      // yaml: the effective config
inline constexpr const char* kSettingsMetadata = "ddsbot.recorder";  // what export needs (below)

struct RecordedTopic {
  std::string topic;
  std::string type_name;  // fully qualified IDL name, e.g. ddsbot::msg::WheelState
};

// Every topic of a run, in a fixed order (the channels' ids).
std::vector<RecordedTopic> recorded_topics();

// The topics a lockstep service repeats in its batches for the recorder
// (SampleBatcher): those written every tick, of small fixed-size types, and
// only by the graph's own services in a lockstep run (a lockstep graph is
// closed: its clock and references come from its scenario).
bool batched_in_lockstep(std::string_view topic);

// The IDL text of a type (includes resolved, no preprocessor lines); throws
// for a type idl/ does not define.
std::string_view schema_of(std::string_view type_name);

}  // namespace ddsbot::topics
