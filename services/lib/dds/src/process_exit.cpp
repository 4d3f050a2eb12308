#include "ddsbot_dds/process_exit.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace ddsbot::dds {

void end_process(int exit_code) {
#if defined(__SANITIZE_ADDRESS__)
  std::exit(exit_code);
#else
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(exit_code);
#endif
}

}  // namespace ddsbot::dds
