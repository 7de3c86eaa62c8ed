#include "groundcell/lineage_keys.hpp"

#include <openssl/evp.h>
#include <openssl/pem.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"

namespace groundcell {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPubSuffix = ".lineage.pub";

std::string Pem(EVP_PKEY* k, bool private_key) {
  std::unique_ptr<BIO, decltype(&BIO_free)> b(BIO_new(BIO_s_mem()), BIO_free);
  const int ok = private_key ? PEM_write_bio_PrivateKey(b.get(), k, nullptr, nullptr, 0, nullptr, nullptr)
                             : PEM_write_bio_PUBKEY(b.get(), k);
  if (ok != 1) throw Error("cannot encode an Ed25519 key");
  char* data = nullptr;
  const long n = BIO_get_mem_data(b.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

EVP_PKEY* ReadKey(const std::string& file, bool private_key) {
  std::FILE* f = std::fopen(file.c_str(), "r");
  if (f == nullptr) throw Error(file + ": cannot read (no lineage key; `groundcell pki regen` makes one)");
  EVP_PKEY* k = private_key ? PEM_read_PrivateKey(f, nullptr, nullptr, nullptr) : PEM_read_PUBKEY(f, nullptr, nullptr, nullptr);
  std::fclose(f);
  if (k == nullptr || EVP_PKEY_get_id(k) != EVP_PKEY_ED25519) {
    EVP_PKEY_free(k);
    throw Error(file + ": not an Ed25519 " + (private_key ? "private" : "public") + " key");
  }
  return k;
}

}  // namespace

std::string LineageKeyFile(const std::string& pki_dir, const std::string& name) {
  return pki_dir + "/identities/" + name + ".lineage.key";
}

std::string LineagePublicFile(const std::string& pki_dir, const std::string& name) {
  return pki_dir + "/identities/" + name + std::string(kPubSuffix);
}

void MakeLineageKeys(const std::string& pki_dir, const std::string& name) {
  std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> k(EVP_PKEY_Q_keygen(nullptr, nullptr, "ED25519"), EVP_PKEY_free);
  if (k == nullptr) throw Error("cannot make an Ed25519 key for " + name);
  WriteFileAtomic(LineageKeyFile(pki_dir, name), Pem(k.get(), true), 0600);
  WriteFileAtomic(LineagePublicFile(pki_dir, name), Pem(k.get(), false), 0644);
}

LineageSigner::LineageSigner(const std::string& pki_dir, const std::string& name)
    : name_(name), key_(ReadKey(LineageKeyFile(pki_dir, name), true)) {}

LineageSigner::~LineageSigner() { EVP_PKEY_free(static_cast<EVP_PKEY*>(key_)); }

LineageSignature LineageSigner::Sign(std::string_view message) const {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  LineageSignature sig{};
  size_t len = sig.size();
  if (ctx == nullptr || EVP_DigestSignInit(ctx.get(), nullptr, nullptr, nullptr, static_cast<EVP_PKEY*>(key_)) != 1 ||
      EVP_DigestSign(ctx.get(), sig.data(), &len, reinterpret_cast<const unsigned char*>(message.data()),
                     message.size()) != 1 ||
      len != sig.size()) {
    throw Error("cannot sign as " + name_);
  }
  return sig;
}

LineageVerifier::LineageVerifier(const std::string& pki_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(pki_dir + "/identities", ec)) {
    const std::string file = e.path().filename().string();
    if (file.size() <= kPubSuffix.size() || file.compare(file.size() - kPubSuffix.size(), kPubSuffix.size(), kPubSuffix) != 0) {
      continue;
    }
    const std::string name = file.substr(0, file.size() - kPubSuffix.size());
    keys_[name] = ReadKey(e.path().string(), false);
  }
  if (ec) throw Error(pki_dir + "/identities: " + ec.message());
}

LineageVerifier::~LineageVerifier() {
  for (auto& [name, k] : keys_) EVP_PKEY_free(static_cast<EVP_PKEY*>(k));
}

bool LineageVerifier::Verify(const std::string& name, std::string_view message, const LineageSignature& signature) const {
  const auto it = keys_.find(name);
  if (it == keys_.end()) return false;
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  return ctx != nullptr &&
         EVP_DigestVerifyInit(ctx.get(), nullptr, nullptr, nullptr, static_cast<EVP_PKEY*>(it->second)) == 1 &&
         EVP_DigestVerify(ctx.get(), signature.data(), signature.size(),
                          reinterpret_cast<const unsigned char*>(message.data()), message.size()) == 1;
}

}  // namespace groundcell
