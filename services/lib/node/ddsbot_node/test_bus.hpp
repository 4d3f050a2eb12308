// A node's inputs and outputs without DDS, for unit tests: NodeIo built on a
// TestBus hands the node readers whose samples the test feeds, and writers
// whose samples the test reads back. The node cannot tell: it reacts as it
// would to a participant's. Time is the test's too: it calls start() and
// react() with the times it wants.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

namespace ddsbot {

template <typename Sample>
struct TestTopic {
  struct Fed {
    Sample sample;
    std::int64_t written_ns = 0;
    std::uint64_t writer = 1;
  };
  std::deque<Fed> inbox;         // what the node's readers will take, in order
  std::vector<Sample> written;   // what the node's writers wrote, in order
};

class TestBus {
 public:
  // The topic `name` of sample type T; made on first use. Using one name
  // with two types is a test's mistake: std::logic_error.
  template <typename Sample>
  std::shared_ptr<TestTopic<Sample>> topic(const std::string& name) {
    auto found = topics_.find(name);
    if (found == topics_.end()) {
      auto made = std::make_shared<TestTopic<Sample>>();
      topics_.emplace(name, Entry{std::type_index(typeid(Sample)), made});
      return made;
    }
    if (found->second.type != std::type_index(typeid(Sample))) {
      throw std::logic_error("TestBus: topic " + name + " used with two sample types");
    }
    return std::static_pointer_cast<TestTopic<Sample>>(found->second.topic);
  }

  // A sample for the node's readers of `name` (from writer `writer`).
  template <typename Sample>
  void feed(const std::string& name, const Sample& sample, std::uint64_t writer = 1) {
    topic<Sample>(name)->inbox.push_back({sample, 0, writer});
  }
  // What the node wrote on `name`, in order; taken (cleared) if asked.
  template <typename Sample>
  std::vector<Sample> written(const std::string& name, bool take = false) {
    auto t = topic<Sample>(name);
    std::vector<Sample> out = t->written;
    if (take) t->written.clear();
    return out;
  }

 private:
  struct Entry {
    std::type_index type;
    std::shared_ptr<void> topic;
  };
  std::map<std::string, Entry> topics_;
};

}  // namespace ddsbot
