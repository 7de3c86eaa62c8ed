#include "pki_core.hpp"

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/lineage_keys.hpp"
#include "groundcell/topics.hpp"

namespace groundcell::pki {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

template <class T, void (*F)(T*)>
struct Deleter {
  void operator()(T* p) const { F(p); }
};
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Name = std::unique_ptr<X509_NAME, Deleter<X509_NAME, X509_NAME_free>>;
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Crl = std::unique_ptr<X509_CRL, Deleter<X509_CRL, X509_CRL_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

/** OpenSSL's own reason for the last failure, for an Error. */
std::string SslError(const std::string& what) {
  std::string why;
  unsigned long e;
  while ((e = ERR_get_error()) != 0) {
    char b[256];
    ERR_error_string_n(e, b, sizeof b);
    why += (why.empty() ? "" : "; ") + std::string(b);
  }
  return what + (why.empty() ? "" : " (" + why + ")");
}

void Check(bool ok, const std::string& what) {
  if (!ok) throw Error(SslError(what));
}

std::string Read(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string BioText(BIO* b) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(b, &data);
  return std::string(data, static_cast<size_t>(n));
}

Key NewKey() {
  Key k(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"));  // ECDSA P-256: what both vendors take
  Check(k != nullptr, "cannot make an EC P-256 key");
  return k;
}

std::string KeyPem(EVP_PKEY* k) {
  Bio b(BIO_new(BIO_s_mem()));
  Check(PEM_write_bio_PrivateKey(b.get(), k, nullptr, nullptr, 0, nullptr, nullptr) == 1, "cannot encode a key");
  return BioText(b.get());
}

std::string CertPem(X509* c) {
  Bio b(BIO_new(BIO_s_mem()));
  Check(PEM_write_bio_X509(b.get(), c) == 1, "cannot encode a certificate");
  return BioText(b.get());
}

Key LoadKey(const std::string& file) {
  const std::string pem = Read(file);
  Bio b(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  Key k(PEM_read_bio_PrivateKey(b.get(), nullptr, nullptr, nullptr));
  Check(k != nullptr, file + ": not a private key");
  return k;
}

Cert LoadCert(const std::string& file) {
  const std::string pem = Read(file);
  Bio b(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  Cert c(PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr));
  Check(c != nullptr, file + ": not a certificate");
  return c;
}

/** CN=<cn>,OU=<cell>,O=groundcell (the RFC 2253 order; entries added most significant first). */
Name MakeName(const std::string& cell, const std::string& cn) {
  Name n(X509_NAME_new());
  auto add = [&](const char* field, const std::string& v) {
    Check(X509_NAME_add_entry_by_txt(n.get(), field, MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(v.c_str()),
                                     -1, -1, 0) == 1,
          std::string("cannot name a certificate's ") + field);
  };
  add("O", "groundcell");
  add("OU", cell);
  add("CN", cn);
  return n;
}

std::string Rfc2253(const X509_NAME* n) {
  Bio b(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(b.get(), n, 0, XN_FLAG_RFC2253);
  return BioText(b.get());
}

std::string SerialHex(X509* c) {
  BIGNUM* bn = ASN1_INTEGER_to_BN(X509_get_serialNumber(c), nullptr);
  char* hex = BN_bn2hex(bn);
  std::string s = hex;
  OPENSSL_free(hex);
  BN_free(bn);
  return s;
}

void AddExt(X509* c, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, c, nullptr, nullptr, 0);
  X509_EXTENSION* e = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  Check(e != nullptr, std::string("cannot make the extension ") + value);
  X509_add_ext(c, e, -1);
  X509_EXTENSION_free(e);
}

/** A certificate for `key`'s public half named `subject`, issued by `issuer` (itself when null) and signed by `signer`. */
Cert Issue(const X509_NAME* subject, EVP_PKEY* key, X509* issuer, EVP_PKEY* signer, int days, bool ca) {
  Cert c(X509_new());
  X509_set_version(c.get(), 2);
  unsigned char serial[16];
  Check(RAND_bytes(serial, sizeof serial) == 1, "the random source failed");
  serial[0] &= 0x7f;  // positive
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(c.get()));
  BN_free(bn);
  X509_gmtime_adj(X509_getm_notBefore(c.get()), -3600);  // an hour of clock skew between hosts
  X509_gmtime_adj(X509_getm_notAfter(c.get()), static_cast<long>(days) * 86400);
  X509_set_subject_name(c.get(), subject);
  X509_set_issuer_name(c.get(), issuer != nullptr ? X509_get_subject_name(issuer) : subject);
  X509_set_pubkey(c.get(), key);
  X509* by = issuer != nullptr ? issuer : c.get();
  if (ca) {
    AddExt(c.get(), by, NID_basic_constraints, "critical,CA:TRUE");
    // digitalSignature: Fast DDS verifies the signed documents with the CA for the S/MIME purpose
    AddExt(c.get(), by, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    AddExt(c.get(), by, NID_basic_constraints, "critical,CA:FALSE");
    AddExt(c.get(), by, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  AddExt(c.get(), by, NID_subject_key_identifier, "hash");
  Check(X509_sign(c.get(), signer, EVP_sha256()) > 0, "cannot sign a certificate");
  return c;
}

/** S/MIME with a text/plain part, detached, as `openssl smime -sign -text` writes it. */
std::string SignText(const std::string& text, X509* ca, EVP_PKEY* key) {
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Pkcs7 p7(PKCS7_sign(ca, key, nullptr, in.get(), flags));
  Check(p7 != nullptr, "cannot sign a document");
  Bio out(BIO_new(BIO_s_mem()));
  Check(SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) == 1, "cannot write a signed document");
  return BioText(out.get());
}

std::string Timestamp(int days_from_now) {
  const std::time_t t = std::time(nullptr) + static_cast<std::time_t>(days_from_now) * 86400;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%S", &tm);
  return b;
}

std::string Escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      default: o += ch;
    }
  }
  return o;
}

std::string Domains(const PkiOptions& o) {
  return "<domains><id_range><min>" + std::to_string(o.domain_min) + "</min><max>" + std::to_string(o.domain_max) +
         "</max></id_range></domains>";
}

/**
 * Every participant authenticated (no unauthenticated participant is admitted), join access
 * control, discovery and liveliness encrypted, every topic's metadata and data encrypted, with
 * read and write access control. RTPS-message protection stays NONE: the one level both vendors
 * are known to interoperate at (docs/security.md).
 */
std::string GovernanceXml(const PkiOptions& o) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n    <domain_rule>\n      " +
         Domains(o) +
         "\n      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
}

std::string TopicList(const std::vector<std::string>& topics) {
  std::string s = "<topics>";
  for (const auto& t : topics) s += "<topic>" + Escape(t) + "</topic>";
  return s + "</topics>";
}

/** What identity `spec` may do, as its permissions document's allow_rule. */
std::string AllowRule(const PkiOptions& o, const IdentitySpec& spec) {
  // heartbeats: each identity writes gc/heartbeat only in the partition of its own name
  // (groundcell/heartbeats.hpp); every other topic in the default partition
  const std::string hb(topics::kHeartbeatSpec.name);
  std::vector<std::string> publishes;
  bool beats = false;
  for (const auto& t : spec.publishes) {
    if (t == hb) beats = true;
    else publishes.push_back(t);
  }
  bool reads_beats = false;
  for (const auto& t : spec.subscribes) reads_beats = reads_beats || t == hb || t == "gc/*";
  auto partition = [](const std::string& p) { return "<partitions><partition>" + Escape(p) + "</partition></partitions>"; };
  std::string rule = "        <allow_rule>\n          " + Domains(o) + "\n";
  if (!publishes.empty()) rule += "          <publish>" + TopicList(publishes) + "</publish>\n";
  if (beats) rule += "          <publish>" + TopicList({hb}) + partition(spec.name) + "</publish>\n";
  if (!spec.subscribes.empty()) rule += "          <subscribe>" + TopicList(spec.subscribes) + "</subscribe>\n";
  if (reads_beats) rule += "          <subscribe>" + TopicList({hb}) + partition("*") + "</subscribe>\n";
  rule += "        </allow_rule>\n";
  return rule;
}

std::string PermissionsXml(const PkiOptions& o, const IdentitySpec& spec, const std::string& subject) {
  const std::string rule = AllowRule(o, spec);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n    <grant name=\"" +
         Escape(spec.name) + "\">\n      <subject_name>" + Escape(subject) + "</subject_name>\n" +
         "      <validity><not_before>" + Timestamp(-1) + "</not_before><not_after>" + Timestamp(o.valid_days) +
         "</not_after></validity>\n" + rule + "      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
}

std::string GuidPrefixOf(X509* c) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  Check(X509_NAME_digest(X509_get_subject_name(c), EVP_sha256(), md, &len) == 1, "cannot digest a subject");
  // DDS Security 1.1, 9.3.3: bit 47 set, then the first 47 bits of SHA-256(subject)
  unsigned char p[6];
  p[0] = static_cast<unsigned char>(0x80 | (md[0] >> 1));
  for (int i = 1; i < 6; ++i) p[i] = static_cast<unsigned char>((md[i - 1] << 7) | (md[i] >> 1));
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char b : p) s += std::string{hex[b >> 4], hex[b & 15]};
  return s;
}

struct Layout {
  std::string dir;
  std::string ca_pem() const { return dir + "/ca.pem"; }
  std::string ca_key() const { return dir + "/ca.key"; }
  std::string crl() const { return dir + "/crl.pem"; }
  std::string index() const { return dir + "/pki.json"; }
  std::string governance_xml() const { return dir + "/governance.xml"; }
  std::string governance_p7s() const { return dir + "/governance.p7s"; }
  std::string cert(const std::string& n) const { return dir + "/identities/" + n + ".pem"; }
  std::string key(const std::string& n) const { return dir + "/identities/" + n + ".key"; }
  std::string perm_xml(const std::string& n) const { return dir + "/permissions/" + n + ".xml"; }
  std::string perm_p7s(const std::string& n) const { return dir + "/permissions/" + n + ".p7s"; }
};

Layout LayoutOf(const std::string& dir) { return {fs::absolute(dir).lexically_normal().string()}; }

Json LoadIndex(const Layout& l) {
  const auto j = Json::parse(Read(l.index()), nullptr, false);
  if (j.is_discarded() || !j.contains("identities")) throw Error(l.index() + ": not a groundcell PKI index");
  return j;
}

void WriteCrl(const Layout& l, const Json& index, X509* ca, EVP_PKEY* key) {
  Crl crl(X509_CRL_new());
  X509_CRL_set_version(crl.get(), 1);
  X509_CRL_set_issuer_name(crl.get(), X509_get_subject_name(ca));
  ASN1_TIME* now = ASN1_TIME_set(nullptr, std::time(nullptr));
  ASN1_TIME* next = ASN1_TIME_set(nullptr, std::time(nullptr) + 3650L * 86400);
  X509_CRL_set1_lastUpdate(crl.get(), now);
  X509_CRL_set1_nextUpdate(crl.get(), next);
  for (const auto& r : index.value("revoked", Json::array())) {
    X509_REVOKED* rev = X509_REVOKED_new();
    BIGNUM* bn = nullptr;
    BN_hex2bn(&bn, r.at("serial").get<std::string>().c_str());
    ASN1_INTEGER* serial = BN_to_ASN1_INTEGER(bn, nullptr);
    X509_REVOKED_set_serialNumber(rev, serial);
    X509_REVOKED_set_revocationDate(rev, now);
    X509_CRL_add0_revoked(crl.get(), rev);
    ASN1_INTEGER_free(serial);
    BN_free(bn);
  }
  X509_CRL_sort(crl.get());
  ASN1_TIME_free(now);
  ASN1_TIME_free(next);
  Check(X509_CRL_sign(crl.get(), key, EVP_sha256()) > 0, "cannot sign the CRL");
  Bio b(BIO_new(BIO_s_mem()));
  Check(PEM_write_bio_X509_CRL(b.get(), crl.get()) == 1, "cannot encode the CRL");
  WriteFileAtomic(l.crl(), BioText(b.get()), 0644);
}

/** Makes (or remakes) one identity with subject CN `cn`; returns its index entry. */
Json MakeIdentity(const Layout& l, const PkiOptions& o, const IdentitySpec& spec, const std::string& cn, X509* ca,
                  EVP_PKEY* ca_key, Cert* out_cert = nullptr) {
  const Key key = NewKey();
  const Name name = MakeName(o.cell_id, cn);
  Cert c = Issue(name.get(), key.get(), ca, ca_key, o.valid_days, false);
  WriteFileAtomic(l.key(spec.name), KeyPem(key.get()), 0600);
  WriteFileAtomic(l.cert(spec.name), CertPem(c.get()), 0644);
  const std::string subject = Rfc2253(X509_get_subject_name(c.get()));
  const std::string xml = PermissionsXml(o, spec, subject);
  WriteFileAtomic(l.perm_xml(spec.name), xml, 0644);
  WriteFileAtomic(l.perm_p7s(spec.name), SignText(xml, ca, ca_key), 0644);
  MakeLineageKeys(l.dir, spec.name);  // what it signs its work with, above DDS
  Json j{{"name", spec.name},       {"role", spec.role},       {"subject", subject},
         {"serial", SerialHex(c.get())}, {"guid_prefix", GuidPrefixOf(c.get())},
         {"publishes", spec.publishes}, {"subscribes", spec.subscribes}, {"allow_rule", AllowRule(o, spec)}};
  if (out_cert != nullptr) *out_cert = std::move(c);
  return j;
}

Identity IdentityOf(const Layout& l, const Json& j) {
  const std::string n = j.at("name");
  return {n, j.at("role"), j.at("subject"), j.at("serial"), l.cert(n), l.key(n), l.perm_xml(n), l.perm_p7s(n)};
}

/** The evaluator's subject: a CN whose GUID prefix sorts below every other identity's (Cyclone starts the handshake). */
std::string LowestCn(const PkiOptions& o, const std::string& base, const std::string& below) {
  for (int n = 0; n < 1'000'000; ++n) {
    const std::string cn = base + "-" + std::to_string(n);
    const Name name = MakeName(o.cell_id, cn);
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    Check(X509_NAME_digest(name.get(), EVP_sha256(), md, &len) == 1, "cannot digest a subject");
    if (md[0] != 0) continue;  // prefix 0x80 0x00..0x7f: below all but 1 in 256 of the others
    Cert probe(X509_new());
    X509_set_subject_name(probe.get(), name.get());
    if (GuidPrefixOf(probe.get()) < below) return cn;
  }
  throw Error("found no evaluator subject that sorts below every other identity");
}

}  // namespace

std::vector<std::string> ReadsOf(const std::string& who) {
  // what each node subscribes to (services/*/ *_node.cpp, tools/console, tools/launcher); the
  // observers (watchdog, ledger, evaluator, the command line) account for every record and read all
  static const std::map<std::string, std::vector<std::string>> kReads = {
      {"language_proposer", {"gc/instruction", "gc/answer", "gc/verdict"}},
      {"schema_gate",
       {"gc/instruction", "gc/answer", "gc/verdict", "gc/candidate", "gc/grounded", "gc/fresh", "gc/proposal",
        "gc/projected"}},
      {"perception", {"gc/playback"}},
      {"grounding_gate", {"gc/instruction", "gc/answer", "gc/intent", "gc/scene", "gc/verdict"}},
      {"freshness_gate", {"gc/grounded", "gc/scene"}},
      {"precondition_gate", {"gc/fresh", "gc/scene"}},
      {"geometry_gate", {"gc/proposal", "gc/scene"}},
      {"approval_gate",
       {"gc/instruction", "gc/answer", "gc/intent", "gc/fresh", "gc/projected", "gc/approval_decision", "gc/playback",
        "gc/scene"}},
      {"controller_stub", {"gc/fresh", "gc/projected", "gc/sent", "gc/scene"}},
      {"supervisor", {"gc/heartbeat"}},
  };
  if (who.rfind("console-", 0) == 0) return {"gc/approval_request", "gc/approval_audit"};
  const auto it = kReads.find(who);
  return it == kReads.end() ? std::vector<std::string>{"gc/*"} : it->second;
}

std::vector<IdentitySpec> MeshIdentities(const std::vector<std::string>& services, const std::vector<std::string>& approvers,
                                         const std::vector<std::string>& speaking) {
  std::vector<IdentitySpec> out;
  auto publishes_of = [](const std::string& who) {
    std::vector<std::string> t;
    for (const TopicSpec* s : AllTopics()) {
      const std::string pubs(s->publishers);
      std::set<std::string> names;
      std::stringstream ss(pubs);
      std::string n;
      while (std::getline(ss, n, ',')) names.insert(n);
      const bool service = who != "cli" && who.rfind("console-", 0) != 0;
      if (names.count(who) != 0 || (pubs == "every service" && service) ||
          (who == "cli" && names.count("suite_runner") != 0) ||  // run's instructions; its console is a console identity
          (who.rfind("console-", 0) == 0 && names.count("console") != 0)) {
        t.emplace_back(s->name);
      }
    }
    return t;
  };
  for (const auto& s : services) out.push_back({s, "service", publishes_of(s), ReadsOf(s)});
  std::vector<std::string> consoles{"console-web"};  // `groundcell console`: every approver signs in to it
  for (const auto& a : approvers) consoles.push_back("console-" + a);
  for (const auto& c : consoles) out.push_back({c, "console", publishes_of(c), ReadsOf(c)});
  out.push_back({"supervisor", "supervisor", {}, ReadsOf("supervisor")});
  out.push_back({"cli", "cli", publishes_of("cli"), ReadsOf("cli")});
  // the operator stations the cell lets speak (speaker_identities): the command line's grants
  for (const auto& s : speaking) {
    if (std::none_of(out.begin(), out.end(), [&](const IdentitySpec& i) { return i.name == s; })) {
      out.push_back({s, "cli", publishes_of("cli"), ReadsOf("cli")});
    }
  }
  return out;
}

std::vector<Identity> Init(const PkiOptions& o, const std::vector<IdentitySpec>& identities) {
  const Layout l = LayoutOf(o.dir);
  if (fs::exists(l.ca_key())) {
    throw Error(l.ca_key() + ": this directory has a CA already (regenerate one identity with `groundcell pki regen NAME`)");
  }
  fs::create_directories(l.dir + "/identities");
  fs::create_directories(l.dir + "/permissions");
  fs::permissions(l.dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec);
  const Key ca_key = NewKey();
  const Name ca_name = MakeName(o.cell_id, "groundcell CA " + o.cell_id);
  const Cert ca = Issue(ca_name.get(), ca_key.get(), nullptr, ca_key.get(), o.valid_days, true);
  WriteFileAtomic(l.ca_key(), KeyPem(ca_key.get()), 0600);
  WriteFileAtomic(l.ca_pem(), CertPem(ca.get()), 0644);
  const std::string gov = GovernanceXml(o);
  WriteFileAtomic(l.governance_xml(), gov, 0644);
  WriteFileAtomic(l.governance_p7s(), SignText(gov, ca.get(), ca_key.get()), 0644);

  Json index{{"cell", o.cell_id}, {"ca", {{"subject", Rfc2253(ca_name.get())}, {"serial", SerialHex(ca.get())}}},
             {"domains", {o.domain_min, o.domain_max}}, {"valid_days", o.valid_days},
             {"identities", Json::array()}, {"revoked", Json::array()}};
  std::string lowest = "ffffffffffff";
  for (const IdentitySpec& spec : identities) {
    if (spec.name == "evaluator") continue;  // last: its subject depends on every other's
    Json j = MakeIdentity(l, o, spec, spec.name, ca.get(), ca_key.get());
    lowest = std::min(lowest, j.at("guid_prefix").get<std::string>());
    index["identities"].push_back(j);
  }
  for (const IdentitySpec& spec : identities) {
    if (spec.name != "evaluator") continue;
    index["identities"].push_back(
        MakeIdentity(l, o, spec, LowestCn(o, spec.name, lowest), ca.get(), ca_key.get()));
  }
  WriteCrl(l, index, ca.get(), ca_key.get());
  WriteFileAtomic(l.index(), index.dump(2) + "\n", 0644);
  return List(l.dir);
}

Identity Regenerate(const PkiOptions& o, const IdentitySpec& spec) {
  const Layout l = LayoutOf(o.dir);
  Json index = LoadIndex(l);
  const Key ca_key = LoadKey(l.ca_key());
  const Cert ca = LoadCert(l.ca_pem());
  PkiOptions opts = o;
  opts.cell_id = index.at("cell");
  std::string lowest = "ffffffffffff";
  Json* old = nullptr;
  for (auto& j : index["identities"]) {
    if (j.at("name") == spec.name) old = &j;
    else lowest = std::min(lowest, j.at("guid_prefix").get<std::string>());
  }
  if (old != nullptr) index["revoked"].push_back({{"name", spec.name}, {"serial", old->at("serial")}});
  const std::string cn = spec.name == "evaluator" ? LowestCn(opts, spec.name, lowest) : spec.name;
  if (spec.name != "evaluator") {
    // a new identity (a re-issued one keeps its subject, so its GUID prefix) must not sort below
    // the evaluator, whose handshakes would then fail: refused before anything is written
    Cert probe(X509_new());
    const Name name = MakeName(opts.cell_id, cn);
    X509_set_subject_name(probe.get(), name.get());
    const std::string prefix = GuidPrefixOf(probe.get());
    for (const auto& e : index["identities"]) {
      if (e.at("name") == "evaluator" && e.at("guid_prefix").get<std::string>() > prefix) {
        throw Error("a " + spec.name + " identity would sort below the evaluator's; regenerate the evaluator after it");
      }
    }
  }
  Json j = MakeIdentity(l, opts, spec, cn, ca.get(), ca_key.get());
  if (old != nullptr) *old = j;
  else index["identities"].push_back(j);
  WriteCrl(l, index, ca.get(), ca_key.get());
  WriteFileAtomic(l.index(), index.dump(2) + "\n", 0644);
  return IdentityOf(l, j);
}

void Revoke(const PkiOptions& o, const std::string& name) {
  const Layout l = LayoutOf(o.dir);
  Json index = LoadIndex(l);
  Json kept = Json::array();
  bool found = false;
  for (const auto& j : index["identities"]) {
    if (j.at("name") == name) {
      found = true;
      index["revoked"].push_back({{"name", name}, {"serial", j.at("serial")}});
    } else {
      kept.push_back(j);
    }
  }
  if (!found) throw Error(l.index() + ": no identity '" + name + "'");
  index["identities"] = kept;
  const Key ca_key = LoadKey(l.ca_key());
  const Cert ca = LoadCert(l.ca_pem());
  WriteCrl(l, index, ca.get(), ca_key.get());
  WriteFileAtomic(l.index(), index.dump(2) + "\n", 0644);
  for (const std::string& f : {l.key(name), l.cert(name), l.perm_xml(name), l.perm_p7s(name),
                               LineageKeyFile(l.dir, name), LineagePublicFile(l.dir, name)}) {
    fs::remove(f);
  }
}

std::vector<std::string> Revoked(const std::string& dir) {
  const Layout l = LayoutOf(dir);
  const Json index = LoadIndex(l);
  std::set<std::string> current;
  for (const auto& j : index.at("identities")) current.insert(j.at("name"));
  std::vector<std::string> out;
  for (const auto& j : index.at("revoked")) {
    const std::string n = j.at("name");
    if (current.count(n) == 0 && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  return out;
}

bool Grants(const PkiOptions& o, const IdentitySpec& spec) {
  const Layout l = LayoutOf(o.dir);
  const Json index = LoadIndex(l);
  PkiOptions as_made = o;
  as_made.domain_min = index.at("domains").at(0);
  as_made.domain_max = index.at("domains").at(1);
  for (const auto& j : index.at("identities")) {
    if (j.at("name") != spec.name) continue;
    return j.value("allow_rule", "") == AllowRule(as_made, spec) && fs::exists(l.key(spec.name)) &&
           fs::exists(LineageKeyFile(l.dir, spec.name));
  }
  return false;
}

std::vector<Identity> List(const std::string& dir) {
  const Layout l = LayoutOf(dir);
  std::vector<Identity> out;
  const Json index = LoadIndex(l);
  for (const auto& j : index.at("identities")) out.push_back(IdentityOf(l, j));
  return out;
}

std::string GuidPrefixHex(const std::string& certificate_pem_file) {
  const Cert c = LoadCert(certificate_pem_file);
  return GuidPrefixOf(c.get());
}

std::string VerifySigned(const std::string& p7s_file, const std::string& ca_pem_file) {
  const std::string text = Read(p7s_file);
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  Check(p7 != nullptr, p7s_file + ": not an S/MIME signed document");
  const Cert ca = LoadCert(ca_pem_file);
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  Bio out(BIO_new(BIO_s_mem()));
  Check(PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) == 1,
        p7s_file + ": the signature does not verify against " + ca_pem_file);
  return BioText(out.get());
}

std::string CheckIdentity(const std::string& certificate_pem_file, const std::string& dir) {
  const Layout l = LayoutOf(dir);
  const Cert ca = LoadCert(l.ca_pem());
  const Cert c = LoadCert(certificate_pem_file);
  const std::string crl_pem = Read(l.crl());
  Bio b(BIO_new_mem_buf(crl_pem.data(), static_cast<int>(crl_pem.size())));
  Crl crl(PEM_read_bio_X509_CRL(b.get(), nullptr, nullptr, nullptr));
  Check(crl != nullptr, l.crl() + ": not a CRL");
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  X509_STORE_add_crl(store.get(), crl.get());
  X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store.get(), c.get(), nullptr);
  const bool ok = X509_verify_cert(ctx) == 1;
  const std::string why = ok ? "" : X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx));
  X509_STORE_CTX_free(ctx);
  return why;
}

}  // namespace groundcell::pki
