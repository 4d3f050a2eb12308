// A run's identity: every `ddsbot launch` gets a fresh id, and every service
// of the run joins the DDS partition named after it, so graphs that share a
// domain never see each other.
#pragma once

#include <string>

namespace ddsbot {

// "20261214-214405-31337-a3f0": local date and time, the launcher's pid, and
// four random hex digits.
std::string new_run_id();
// "" if `id` may name a run (letters, digits, '-', '_', at most 64), else why not.
std::string check_run_id(const std::string& id);
// "ddsbot-run-<id>", or "" (the default partition) for services started by
// hand without a run id.
std::string partition_of(const std::string& run_id);

}  // namespace ddsbot
