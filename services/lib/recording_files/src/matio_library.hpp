// libmatio, opened on first use instead of linked. Through HDF5 it brings
// some thirty libraries (curl, GnuTLS, Kerberos, LDAP ...) whose loading and
// constructors cost every process linked with it about as much CPU at start
// as Fast DDS does (docs/performance.md, The start and end of a run). The launcher
// (every `ddsbot` command) and the recorder link this library; only MAT
// import and export need matio.
#pragma once

#include <matio.h>

namespace ddsbot::recording {

struct MatioLibrary {
  decltype(&Mat_CreateVer) create_ver;
  decltype(&Mat_Open) open;
  decltype(&Mat_Close) close;
  decltype(&Mat_VarCreate) var_create;
  decltype(&Mat_VarWrite) var_write;
  decltype(&Mat_VarReadNext) var_read_next;
  decltype(&Mat_VarFree) var_free;
};

// Opens it once, for the process's life. Throws std::runtime_error naming
// the library, how to install it and what the loader said, when it cannot.
const MatioLibrary& matio();

}  // namespace ddsbot::recording
