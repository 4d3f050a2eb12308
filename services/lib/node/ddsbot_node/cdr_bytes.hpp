// A sample's CDR bytes as its topic carries them (the type's own generated
// serializer, with the encapsulation header), into a payload kept between
// calls: no allocation per sample once it has grown to the type's size. The
// topic tap and the recorder's batches both need them.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace ddsbot {

class CdrBytes {
 public:
  template <typename PubSubType>
  void serialize(typename PubSubType::type& sample) {
    PubSubType type;
    const std::uint32_t size = type.getSerializedSizeProvider(&sample)();
    if (payload_.max_size < size) payload_.reserve(size);
    payload_.length = 0;
    payload_.pos = 0;
    if (!type.serialize(&sample, &payload_)) {
      throw std::runtime_error("cannot serialize a sample of " + std::string(type.getName()));
    }
  }
  // What the last serialize() wrote.
  const std::uint8_t* data() const { return payload_.data; }
  std::size_t size() const { return payload_.length; }

 private:
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

}  // namespace ddsbot
