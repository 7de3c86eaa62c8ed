// The keys a gate signs its work with (docs/security.md, "Signed lineage"): one Ed25519 key pair
// per identity of the cell's PKI, beside its DDS certificate (`groundcell pki` makes them;
// identities/NAME.lineage.key, mode 0600, and NAME.lineage.pub). DDS Security's identities stay
// ECDSA P-256, as both vendors require; these keys sign above DDS, so that even a participant
// with valid credentials cannot pass off another identity's work as that identity's. OpenSSL's
// library, no DDS.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace groundcell {

using LineageSignature = std::array<uint8_t, 64>;

/** The PEM files of identity `name`'s lineage key pair in PKI directory `pki_dir`. */
std::string LineageKeyFile(const std::string& pki_dir, const std::string& name);
std::string LineagePublicFile(const std::string& pki_dir, const std::string& name);

/** Makes a new Ed25519 key pair for `name` in `pki_dir` (the private key 0600); Error naming the file on failure. */
void MakeLineageKeys(const std::string& pki_dir, const std::string& name);

/** One identity's signing key. */
class LineageSigner {
 public:
  /** Loads `name`'s private key from `pki_dir`; Error naming the file when it is missing or not an Ed25519 key. */
  LineageSigner(const std::string& pki_dir, const std::string& name);
  ~LineageSigner();
  LineageSigner(const LineageSigner&) = delete;
  LineageSigner& operator=(const LineageSigner&) = delete;
  const std::string& name() const { return name_; }
  LineageSignature Sign(std::string_view message) const;

 private:
  std::string name_;
  void* key_ = nullptr;  // EVP_PKEY
};

/** Every identity's public key: whose signature a record carries, checked. */
class LineageVerifier {
 public:
  /** Loads every identities/NAME.lineage.pub of `pki_dir`; Error naming a file that is not an Ed25519 public key. */
  explicit LineageVerifier(const std::string& pki_dir);
  ~LineageVerifier();
  LineageVerifier(const LineageVerifier&) = delete;
  LineageVerifier& operator=(const LineageVerifier&) = delete;
  /** Whether `signature` over `message` is `name`'s; false for an unknown name. */
  bool Verify(const std::string& name, std::string_view message, const LineageSignature& signature) const;
  /** Whether `name` has a public key here. */
  bool Knows(const std::string& name) const { return keys_.count(name) != 0; }
  size_t size() const { return keys_.size(); }

 private:
  std::map<std::string, void*> keys_;  // EVP_PKEY per identity
};

}  // namespace groundcell
