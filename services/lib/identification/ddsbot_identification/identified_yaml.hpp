// identified.yaml: the fitted motors as a fragment robot.yaml takes as it is
// (its `motors:` block), with the fit's quality in comments. Plain text, so
// the pure library needs no YAML library to write it.
#pragma once

#include <optional>
#include <string>

#include "ddsbot_core/side.hpp"
#include "ddsbot_identification/identify.hpp"

namespace ddsbot::sysid {

// A wheel without an identification (the course's `data` has one wheel) gets
// the other's values, said so in a comment: robot.yaml needs both.
// Throws std::invalid_argument when neither wheel has one.
std::string identified_yaml(const std::string& source_file,
                            const core::PerWheel<std::optional<Identification>>& wheels);

}  // namespace ddsbot::sysid
