// A participant's DDS Security files checked before Fast DDS gets them, so
// that a bad keystore is refused at start naming the file and why (Fast DDS
// says only "cannot create participant"): the certificate signed by the
// keystore's CA and valid now, the key the certificate's, the governance and
// the permissions signed by the CA and not changed since.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_dds/keystore.hpp"

namespace ddsbot::dds {

// Each problem as "FILE: why"; empty when the files will do.
std::vector<std::string> check_security_files(const SecurityFiles& files);

}  // namespace ddsbot::dds
