// `ddsbot keys init DIR --config FILE` and `ddsbot keys add NAME --config
// FILE`: a keystore for DDS Security (dds.security.keys): a CA (ECDSA
// P-256), the governance signed by it, and for every participant of the
// config's graph an identity (key, certificate) and its signed permissions.
// Made with Debian's `openssl` program; docs/security.md.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ddsbot::launcher {

struct KeysRequest {
  std::string config_path;
  std::string dir;   // init: the keystore to make; add: "" for the config's dds.security.keys
  std::string name;  // add: the identity
  int days = 365;    // the certificates' and permissions' validity
  bool force = false;
};

struct KeysCommands {
  CLI::App* init = nullptr;
  CLI::App* add = nullptr;
};

KeysCommands add_keys_command(CLI::App& app, KeysRequest& request);
int run_keys_init(const KeysRequest& request);
int run_keys_add(const KeysRequest& request);

}  // namespace ddsbot::launcher
