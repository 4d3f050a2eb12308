// The config as every process of a graph must see it: the file, then the
// command line's --mode, and the domain from --domain, else the environment's
// DDSBOT_DOMAIN_ID, else the file's dds.domain_id.
#pragma once

#include <optional>
#include <string>

#include "ddsbot_config/config.hpp"

namespace ddsbot::config {

// DDSBOT_DOMAIN_ID if set; nullopt if unset; throws std::invalid_argument if
// malformed or out of range, whether or not --domain is given: a bad setting
// is an error.
std::optional<int> domain_id_from_environment();

// Throws ConfigErrors (the file) or std::invalid_argument (the rest).
Config load_effective_config(const std::string& path, const std::optional<std::string>& mode,
                             std::optional<int> domain_override);

}  // namespace ddsbot::config
