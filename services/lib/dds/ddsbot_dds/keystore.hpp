// Where a keystore (`ddsbot keys init DIR`) keeps what DDS Security reads:
// one CA, which signs the identities and the documents; the signed
// governance; and per identity (a service's name, the launcher's) its key,
// its certificate and its signed permissions. Written by `ddsbot keys`,
// read by every participant of a graph with dds.security.keys: the layout is
// declared here, once.
#pragma once

#include <string>

namespace ddsbot::dds {

struct SecurityFiles {
  std::string ca_certificate;  // identity CA and permissions CA: the same
  std::string certificate;     // this identity's, signed by the CA
  std::string private_key;     // this identity's (ECDSA P-256), PEM, unencrypted
  std::string governance;      // S/MIME signed by the CA
  std::string permissions;     // this identity's, S/MIME signed by the CA
};

namespace keystore {
inline std::string ca_certificate(const std::string& dir) { return dir + "/ca.pem"; }
// The CA's private key: who holds it can admit any participant. Keep the
// keystore's folder to its owner (keys init makes it 0700).
inline std::string ca_key(const std::string& dir) { return dir + "/ca_key.pem"; }
inline std::string governance(const std::string& dir) { return dir + "/governance.p7s"; }
inline std::string identity_dir(const std::string& dir, const std::string& identity) {
  return dir + "/identities/" + identity;
}
inline SecurityFiles files_for(const std::string& dir, const std::string& identity) {
  const std::string own = identity_dir(dir, identity);
  return {ca_certificate(dir), own + "/cert.pem", own + "/key.pem", governance(dir),
          own + "/permissions.p7s"};
}
}  // namespace keystore

}  // namespace ddsbot::dds
