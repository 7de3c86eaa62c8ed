#include "groundcell/signed_lineage.hpp"

#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"

namespace groundcell {

namespace {

std::string ToHex(const LineageSignature& sig) {
  static const char* kDigits = "0123456789abcdef";
  std::string out;
  out.reserve(sig.size() * 2);
  for (uint8_t b : sig) {
    out += kDigits[b >> 4];
    out += kDigits[b & 0xf];
  }
  return out;
}

bool FromHex(std::string_view hex, LineageSignature& sig) {
  if (hex.size() != sig.size() * 2) return false;
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  for (size_t i = 0; i < sig.size(); ++i) {
    const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    sig[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  return true;
}

std::string Where(const std::vector<groundcell::GatePass>& lineage, size_t i) {
  return "lineage[" + std::to_string(i) + "] (" + lineage[i].gate().to_string() + ")";
}

}  // namespace

std::string_view LineageKind(Stage stage) {
  switch (stage) {
    case STAGE_PROPOSER: return "candidate";
    case STAGE_SCHEMA: return "intent";
    case STAGE_GROUNDING: return "grounded";
    case STAGE_FRESHNESS: return "fresh";
    case STAGE_PRECONDITION: return "proposal";
    case STAGE_GEOMETRY: return "projected";
    case STAGE_APPROVAL: return "sent";
    default: return "";
  }
}

std::string LineageSignerOf(const groundcell::GatePass& pass) {
  return pass.stage() == STAGE_PROPOSER ? "schema_gate" : pass.gate().to_string();
}

std::string LineageMessage(const groundcell::GatePass& pass) {
  return "groundcell-lineage/1\n" + std::string(idl::ToString(pass.stage())) + "\n" + pass.gate().to_string() + "\n" +
         HexU64(pass.record()) + "\n" + HexU64(pass.parent()) + "\n" + pass.content_sha256().to_string();
}

std::string LineageContentHash(nlohmann::json record_json) {
  record_json.erase("id");
  record_json.erase("lineage");
  return Sha256Hex(CanonicalDump(record_json));
}

std::string PublisherMessage(nlohmann::json record_json) {
  const std::string publisher = record_json.at("prov").value("publisher", "");
  const uint64_t id = record_json.value("id", uint64_t{0});
  record_json.erase("signature");  // everything else, a verdict's lineage too
  return "groundcell-record/1\n" + publisher + "\n" + HexU64(id) + "\n" + Sha256Hex(CanonicalDump(record_json));
}

std::string_view VerdictGateOf(Stage stage) {
  switch (stage) {
    case STAGE_SCHEMA: return "schema_gate";
    case STAGE_GROUNDING: return "grounding_gate";
    case STAGE_FRESHNESS: return "freshness_gate";
    case STAGE_PRECONDITION: return "precondition_gate";
    case STAGE_GEOMETRY: return "geometry_gate";
    case STAGE_APPROVAL: return "approval_gate";
    case STAGE_CONTROLLER: return "controller_stub";
    case STAGE_WATCHDOG: return "watchdog";
    default: return "";
  }
}

std::string LineageAuthority::CheckVerdict(const groundcell::GateVerdict& v) const {
  if (!secure()) return "";
  if (std::string bad = CheckPublisher(v); !bad.empty()) return bad;
  const std::string who = v.prov().publisher().to_string();
  if (VerdictGateOf(v.stage()) != who) {
    return "a verdict of stage " + std::string(idl::ToString(v.stage())) + " published by " + who;
  }
  return "";
}

std::string LineageAuthority::SignatureHex(const std::string& message) const { return ToHex(signer_->Sign(message)); }

std::string LineageAuthority::CheckPublisherSignature(const std::string& publisher, const std::string& message,
                                                 const std::string& signature) const {
  LineageSignature sig{};
  if (!FromHex(signature, sig)) return "it is not signed by the identity that published it";
  if (!verifier_->Knows(publisher)) return "its publisher '" + publisher + "' has no lineage key in the cell's PKI";
  if (!verifier_->Verify(publisher, message, sig)) return "its signature is not its publisher " + publisher + "'s";
  return "";
}

uint64_t LineageRecordId(Stage stage, uint64_t parent, const std::string& stable) {
  return DeriveRecordId(LineageKind(stage), parent, stable);
}

LineageAuthority::LineageAuthority(const std::string& pki_dir, const std::string& name)
    : signer_(std::make_shared<LineageSigner>(pki_dir, name)), verifier_(std::make_shared<LineageVerifier>(pki_dir)) {}

groundcell::GatePass LineageAuthority::Pass(Stage stage, uint64_t record, uint64_t parent, const LineageHashes& h,
                                            const std::string& gate) const {
  groundcell::GatePass p = MakePass(stage, record, gate);
  p.parent(parent);
  p.content_sha256(h.full);
  if (signer_ != nullptr) p.signature(ToHex(signer_->Sign(LineageMessage(p))));
  return p;
}

std::string LineageAuthority::CheckSignatures(const std::vector<groundcell::GatePass>& lineage) const {
  if (verifier_ == nullptr) return "";
  for (size_t i = 0; i < lineage.size(); ++i) {
    const groundcell::GatePass& p = lineage[i];
    LineageSignature sig{};
    if (!FromHex(p.signature().to_string(), sig)) return Where(lineage, i) + ": the pass is not signed";
    const std::string signer = LineageSignerOf(p);
    if (!verifier_->Knows(signer)) return Where(lineage, i) + ": " + signer + " has no lineage key in the cell's PKI";
    if (!verifier_->Verify(signer, LineageMessage(p), sig)) {
      return Where(lineage, i) + ": the signature is not " + signer + "'s";
    }
    if (i > 0 && p.parent() != lineage[i - 1].record()) {
      return Where(lineage, i) + ": its parent is not the record of the pass before";
    }
  }
  return "";
}

std::string LineageAuthority::Check(const std::vector<groundcell::GatePass>& lineage, Stage stage, uint64_t record,
                                    uint64_t parent, const LineageHashes& h) const {
  if (std::string gap = LineageGap(lineage, stage, record); !gap.empty()) return gap;
  if (!secure()) return "";
  if (std::string bad = CheckSignatures(lineage); !bad.empty()) return bad;
  const groundcell::GatePass& last = lineage.back();
  const size_t i = lineage.size() - 1;
  if (last.parent() != parent) return Where(lineage, i) + ": the pass names another parent than the record's";
  if (last.content_sha256().to_string() != h.full) {
    return Where(lineage, i) + ": the record's content is not what its gate signed";
  }
  if (LineageRecordId(last.stage(), parent, h.stable) != record) {
    return Where(lineage, i) + ": the record's ID is not derived from its content and parent";
  }
  return "";
}

}  // namespace groundcell
