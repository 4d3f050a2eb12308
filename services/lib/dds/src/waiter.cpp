#include "ddsbot_dds/waiter.hpp"

#include "ddsbot_dds/duration.hpp"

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

void Waiter::detach(fdds::Condition& condition) { wait_set_.detach_condition(condition); }

WaitResult Waiter::wait(std::chrono::nanoseconds timeout) {
  if (shutdown_.requested()) return WaitResult::stop;
  fdds::ConditionSeq active;
  const auto result = wait_set_.wait(active, to_duration(timeout));
  if (shutdown_.requested()) return WaitResult::stop;
  return result == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ? WaitResult::triggered
                                                                       : WaitResult::timeout;
}

}  // namespace ddsbot::dds
