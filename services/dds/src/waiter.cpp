#include "ddsbot_dds/waiter.hpp"

namespace ddsbot::dds {

namespace fdds = eprosima::fastdds::dds;

Waiter::Waiter(ShutdownSignal& shutdown) : shutdown_(shutdown) {
  wait_set_.attach_condition(shutdown_.guard());
}

Waiter::~Waiter() {
  fdds::ConditionSeq attached;
  wait_set_.get_conditions(attached);
  for (fdds::Condition* condition : attached) wait_set_.detach_condition(*condition);
}

void Waiter::attach(fdds::Condition& condition) { wait_set_.attach_condition(condition); }

WaitResult Waiter::wait(std::chrono::nanoseconds timeout) {
  if (shutdown_.requested()) return WaitResult::stop;
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(timeout);
  const auto nanos = timeout - seconds;
  fdds::ConditionSeq active;
  const auto result = wait_set_.wait(
      active, eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(seconds.count()),
                                             static_cast<std::uint32_t>(nanos.count())));
  if (shutdown_.requested()) return WaitResult::stop;
  return result == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ? WaitResult::triggered
                                                                       : WaitResult::timeout;
}

}  // namespace ddsbot::dds
