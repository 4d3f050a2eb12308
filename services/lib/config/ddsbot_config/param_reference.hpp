// The reference of every parameter, rendered from the declaration tables for
// `ddsbot params` (text) and for docs/configuration.md (Markdown).
#pragma once

#include <string>
#include <vector>

#include "ddsbot_config/tables.hpp"

namespace ddsbot::config {

std::string render_reference_text(const std::vector<ParamGroup>& groups);
std::string render_reference_markdown(const std::vector<ParamGroup>& groups);

}  // namespace ddsbot::config
