// Which DDS Security identity a participant takes, and the vendor settings that load it
// (docs/security.md). The keys, certificates and signed documents are made by `groundcell pki`
// (tools/pki); this only names their files, so every process can join the cell's secure mesh
// without OpenSSL code of its own.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace groundcell {

/** A participant's credentials: the cell's PKI directory and the identity's name in it; no directory: plain DDS. */
struct DdsIdentity {
  std::string pki_dir;
  std::string name;
  bool secure() const { return !pki_dir.empty(); }
};

/** The files of identity `name` in a PKI directory (the layout `groundcell pki` writes). */
struct PkiFiles {
  std::string ca, crl, governance, certificate, key, permissions;
};
PkiFiles PkiFilesOf(const DdsIdentity& id);

/**
 * Fast DDS participant properties for `id`: the builtin PKI-DH, Access-Permissions and
 * AES-GCM-GMAC plugins with file:// URIs; none for plain DDS. Error naming the missing file when
 * the identity is not in the PKI.
 */
std::vector<std::pair<std::string, std::string>> FastDdsSecurityProperties(const DdsIdentity& id);

/** Cyclone DDS's <Security> configuration for `id`, a document for CYCLONEDDS_URI (Error as above). */
std::string CycloneSecurityXml(const DdsIdentity& id);

/** The environment variable the supervisor gives each service: the PKI directory (unset: plain DDS). */
inline constexpr const char* kPkiDirEnv = "GROUNDCELL_PKI_DIR";

}  // namespace groundcell
