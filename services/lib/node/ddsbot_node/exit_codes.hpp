// The exit codes of every ddsbot program, and the one place an exception
// becomes one: 2 for a bad config or command line (nothing is retried: it
// would fail the same way), 3 for a runtime error.
#pragma once

namespace ddsbot {

inline constexpr int kExitConfigError = 2;
inline constexpr int kExitRuntimeError = 3;

// Inside a catch block: says the exception on stderr and returns its exit
// code (config::ConfigErrors and std::invalid_argument: 2; else 3).
int exit_code_of_current_exception();

}  // namespace ddsbot
