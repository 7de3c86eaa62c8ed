// The cell's public-key infrastructure for DDS Security (issue "Authority enforced by the
// transport", item 1; docs/security.md), with OpenSSL's library, no DDS: one self-signed ECDSA
// P-256 CA that is both the identity CA and the permissions CA (Cyclone DDS accepts only a
// self-signed identity CA, and both vendors check remote permissions against the local
// permissions CA); one identity (key and certificate) per service, per approver's console and for
// the command line; the governance document and one permissions document per identity, each
// signed by the CA as S/MIME with a text/plain part (both vendors verify with PKCS7_TEXT); a CRL
// of revoked identities. Keys are written mode 0600 and never leave the directory.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace groundcell::pki {

/** Who an identity is, and what it may publish (topic names of common/topics.hpp). */
struct IdentitySpec {
  std::string name;  // e.g. schema_gate, console-shift_lead, cli
  std::string role;  // service | console | cli
  std::vector<std::string> publishes;
  std::vector<std::string> subscribes;
};

/** An identity as it is on disk. */
struct Identity {
  std::string name;
  std::string role;
  std::string subject;  // RFC 2253, as the permissions documents name it
  std::string serial;   // hex
  std::string certificate, key, permissions_xml, permissions_p7s;  // absolute paths
};

struct PkiOptions {
  std::string dir;      // where the CA, identities and documents go
  std::string cell_id;  // names the CA and every subject (OU)
  int domain_min = 0, domain_max = 230;  // Cyclone 0.10 parses no domain ID above 230
  int valid_days = 3650;
};

/**
 * The identities of a mesh: every service of the manifest (`services`), the web console
 * (`console-web`) and one console per approver of the cell, the supervisor (it reads
 * heartbeats only), the command line (`cli`, also `groundcell run`'s own participants), each
 * publishing what the topic table lets it publish and reading what ReadsOf names.
 */
/** The topics identity `who` may subscribe to: what its node reads; `gc/*` for the observers (watchdog, ledger, evaluator, cli). */
std::vector<std::string> ReadsOf(const std::string& who);

std::vector<IdentitySpec> MeshIdentities(const std::vector<std::string>& services, const std::vector<std::string>& approvers,
                                         const std::vector<std::string>& speaking = {});

/**
 * Makes the CA, every identity, the governance and the permissions documents in `o.dir`, which
 * must not hold a CA yet (Error otherwise, naming it). The evaluator's subject is chosen so that
 * its DDS Security participant GUID sorts below every other identity's (docs/security.md: the
 * handshake's initiator, which picks the key agreement).
 */
std::vector<Identity> Init(const PkiOptions& o, const std::vector<IdentitySpec>& identities);

/** A new key and certificate for identity `name` (the old certificate is revoked); its permissions re-signed. */
Identity Regenerate(const PkiOptions& o, const IdentitySpec& spec);

/** Revokes identity `name`: its serial goes to the CRL, its key, certificate and permissions are deleted. */
void Revoke(const PkiOptions& o, const std::string& name);

/** Identities revoked and not issued again (`groundcell pki regen NAME` issues one again). */
std::vector<std::string> Revoked(const std::string& dir);

/** Whether `o.dir` holds identity `spec.name` with a key, permitted exactly what `spec` says (its allow rule). */
bool Grants(const PkiOptions& o, const IdentitySpec& spec);

/** The identities in `dir` (its index, pki.json). */
std::vector<Identity> List(const std::string& dir);

/** The 6 leading octets of the DDS Security participant GUID prefix for `subject_der` (0x80 | SHA-256[0..5]). */
std::string GuidPrefixHex(const std::string& certificate_pem_file);

/** Checks a signed document against the CA (S/MIME, text): the signed XML, or Error naming what failed. */
std::string VerifySigned(const std::string& p7s_file, const std::string& ca_pem_file);

/** Whether the certificate was issued by the CA, is within its validity, and is not on the CRL; why not otherwise. */
std::string CheckIdentity(const std::string& certificate_pem_file, const std::string& dir);

}  // namespace groundcell::pki
