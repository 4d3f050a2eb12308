#include "ddsbot_dds/security_check.hpp"

#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cstdio>
#include <memory>

namespace ddsbot::dds {

namespace {

template <typename T, void (*Free)(T*)>
struct Freer {
  void operator()(T* p) const { Free(p); }
};
using X509Ptr = std::unique_ptr<X509, Freer<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Freer<EVP_PKEY, EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Freer<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Freer<X509_STORE_CTX, X509_STORE_CTX_free>>;
using BioPtr = std::unique_ptr<BIO, Freer<BIO, BIO_free_all>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Freer<PKCS7, PKCS7_free>>;

std::string openssl_error() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "not readable";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

X509Ptr read_certificate(const std::string& path, std::vector<std::string>& problems) {
  BioPtr bio(BIO_new_file(path.c_str(), "r"));
  X509Ptr cert(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) problems.push_back(path + ": not a PEM certificate (" + openssl_error() + ")");
  return cert;
}

// S/MIME signed by the CA, and the text as it was signed.
void check_signed(const std::string& path, X509_STORE* store, std::vector<std::string>& problems) {
  BioPtr bio(BIO_new_file(path.c_str(), "r"));
  BIO* content = nullptr;
  Pkcs7Ptr p7(bio ? SMIME_read_PKCS7(bio.get(), &content) : nullptr);
  BioPtr content_owner(content);
  if (!p7) {
    problems.push_back(path + ": not an S/MIME signed document (" + openssl_error() + ")");
    return;
  }
  BioPtr out(BIO_new(BIO_s_null()));
  if (PKCS7_verify(p7.get(), nullptr, store, content, out.get(), PKCS7_TEXT) != 1) {
    problems.push_back(path + ": its signature does not verify against the keystore's CA (" +
                       "changed after signing, or signed by another CA): " + openssl_error());
  }
}

}  // namespace

std::vector<std::string> check_security_files(const SecurityFiles& files) {
  std::vector<std::string> problems;
  const X509Ptr ca = read_certificate(files.ca_certificate, problems);
  const X509Ptr cert = read_certificate(files.certificate, problems);
  BioPtr key_bio(BIO_new_file(files.private_key.c_str(), "r"));
  const KeyPtr key(key_bio ? PEM_read_bio_PrivateKey(key_bio.get(), nullptr, nullptr, nullptr)
                           : nullptr);
  if (!key) problems.push_back(files.private_key + ": not a PEM private key (" + openssl_error() + ")");
  if (!ca) return problems;
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  if (cert) {
    StoreCtxPtr ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1) {
      problems.push_back(files.certificate + ": " +
                         X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) +
                         " (against " + files.ca_certificate + ")");
    }
    if (key && X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      problems.push_back(files.private_key + ": not the key of " + files.certificate);
    }
  }
  check_signed(files.governance, store.get(), problems);
  check_signed(files.permissions, store.get(), problems);
  return problems;
}

}  // namespace ddsbot::dds
