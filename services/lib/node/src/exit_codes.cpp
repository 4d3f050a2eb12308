#include "ddsbot_node/exit_codes.hpp"

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "ddsbot_config/config_loader.hpp"

namespace ddsbot {

int exit_code_of_current_exception() {
  try {
    throw;
  } catch (const config::ConfigErrors& e) {
    // Already file:line:column lines.
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfigError;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitRuntimeError;
  } catch (...) {
    std::fprintf(stderr, "error: an unknown exception\n");
    return kExitRuntimeError;
  }
}

}  // namespace ddsbot
