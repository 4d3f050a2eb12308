// Where the configs that come with ddsbot are, for the commands that use one
// by default (bench, design): nothing about the source tree is compiled in,
// so a copied or installed `ddsbot` finds them relative to itself.
#pragma once

#include <filesystem>

namespace ddsbot::launcher {

// The first folder with a sim.yaml of: $DDSBOT_CONFIG_DIR, ./config (a
// checkout), <this program's folder>/../config (the build tree), and
// <this program's folder>/../share/ddsbot/config (an installed ddsbot).
// Throws std::runtime_error naming the places looked in.
std::filesystem::path shipped_config_dir();

}  // namespace ddsbot::launcher
