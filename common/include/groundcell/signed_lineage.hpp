// Signed lineage (docs/security.md, "Signed lineage"): each gate signs the pass it adds to a
// record's lineage with its own Ed25519 key, and every gate downstream checks the whole chain
// against the cell's public keys, so that a participant with valid DDS credentials still cannot
// pass off work as another gate's, retarget a record, or replay one under a new ID. No DDS.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/lineage_keys.hpp"
#include "groundcell/spans.hpp"

namespace groundcell {

/** The record kind whose ID the pass of `stage` names ("intent" for STAGE_SCHEMA); "" for others. */
std::string_view LineageKind(Stage stage);

/** Who signs the pass of a stage: the gate it names; schema_gate for the proposer's, which it writes. */
std::string LineageSignerOf(const groundcell::GatePass& pass);

/** What a pass's signature is over: a version line, then stage, gate, record, parent, content hash. */
std::string LineageMessage(const groundcell::GatePass& pass);

/**
 * The two hashes of a record for its pass, from its JSON without `id` and `lineage`: stable over
 * the canonical JSON (wall-clock fields left out: what the record's ID is derived from, the
 * same on every replay); full over the complete JSON (what the pass's signature covers, so that a
 * rewritten deadline or expiry is caught too).
 */
struct LineageHashes {
  std::string stable;
  std::string full;
};
std::string LineageContentHash(nlohmann::json record_json);
template <class T>
LineageHashes LineageHashesOf(const T& record) {
  spans::Scope span("lineage content hashes");
  // the same bytes as LineageContentHash(idl::ToJson(record, ...)), written without the JSON value
  std::string stable, full;
  idl::AppendJson(record, /*canonical=*/true, stable, /*content=*/true);
  idl::AppendJson(record, /*canonical=*/false, full, /*content=*/true);
  return {Sha256Hex(stable), Sha256Hex(full)};
}

/** A record's lineage parent: the record of the pass before its own (a Sent's projection, else its parent_id). */
template <class T>
uint64_t LineageParentOf(const T& record) {
  if constexpr (std::is_same_v<T, groundcell::Sent>) {
    return record.projected_id();
  } else {
    return record.parent_id();
  }
}

/** The ID of a record of `kind` with lineage parent `parent` and stable content hash `stable`. */
uint64_t LineageRecordId(Stage stage, uint64_t parent, const std::string& stable);

/**
 * What the signature of a record its publisher signs as a whole (an instruction, an answer, a
 * verdict; its complete JSON) is over: a version line, publisher, ID, content hash.
 */
std::string PublisherMessage(nlohmann::json record_json);

/** The service whose verdicts a stage's are: its gate (schema_gate ... approval_gate, controller_stub), watchdog; "" for none. */
std::string_view VerdictGateOf(Stage stage);

/**
 * One identity's side of the signed lineage: it signs the passes it adds, and checks the lineage
 * of every record it takes. Without a PKI (a plain mesh, `up --insecure`) it signs nothing and
 * checks the structure alone (LineageGap), which is all a plain mesh can know.
 */
class LineageAuthority {
 public:
  /** A plain authority: no keys. */
  LineageAuthority() = default;
  /** Signs as `name` with its key in `pki_dir` and verifies against every public key there; Error naming a missing or bad key file. */
  LineageAuthority(const std::string& pki_dir, const std::string& name);
  bool secure() const { return signer_ != nullptr; }

  /** The pass of `stage` for `record` (derived from `parent` and content hashes `h`), named `gate`, signed by this identity. */
  groundcell::GatePass Pass(Stage stage, uint64_t record, uint64_t parent, const LineageHashes& h,
                            const std::string& gate) const;

  /**
   * "" when `lineage` is whole for a record taken at `stage`: every gate upstream in path order
   * (LineageGap), and on a secure mesh also each pass signed by its gate, each pass's parent the
   * record of the one before, and the last pass the record itself: its ID `record`, its lineage
   * parent `parent`, its content hashes `h` and its ID derived from them. Else the first thing
   * wrong ("lineage[3] (freshness_gate): the signature is not freshness_gate's").
   */
  std::string Check(const std::vector<groundcell::GatePass>& lineage, Stage stage, uint64_t record, uint64_t parent,
                    const LineageHashes& h) const;
  template <class Seq>
  std::string Check(const Seq& lineage, Stage stage, uint64_t record, uint64_t parent, const LineageHashes& h) const {
    return Check(std::vector<groundcell::GatePass>(lineage.begin(), lineage.end()), stage, record, parent, h);
  }

  /** Check for record `r` taken at `stage`, whose lineage parent is `parent` (its parent_id, a Sent's projected_id). */
  template <class T>
  std::string CheckRecord(const T& r, Stage stage, uint64_t parent) const {
    spans::Scope span("lineage check");
    return Check(r.lineage(), stage, r.id(), parent, secure() ? LineageHashesOf(r) : LineageHashes{});
  }

  /**
   * Gives `record`, whose lineage holds the upstream passes and every other field is final, its
   * ID (derived from `parent` and its content) and appends this gate's signed pass as `gate`.
   */
  template <class T>
  void Seal(T& record, Stage stage, uint64_t parent, const std::string& gate) const {
    spans::Scope span("lineage seal");
    const LineageHashes h = LineageHashesOf(record);  // its ID and lineage are left out
    record.id(LineageRecordId(stage, parent, h.stable));
    record.lineage().push_back(Pass(stage, record.id(), parent, h, gate));
  }

  /** Signs an instruction, answer or verdict as this identity (its publisher); a plain authority leaves it unsigned. */
  template <class T>
  void SignAsPublisher(T& said) const {
    if (!secure()) return;
    said.prov().publisher(signer_->name());
    said.signature(SignatureHex(PublisherMessage(idl::ToJson(said, /*canonical=*/false))));
  }
  /** On a secure mesh, "" when an instruction, answer or verdict is signed by its publisher, else why not. */
  template <class T>
  std::string CheckPublisher(const T& said) const {
    if (!secure()) return "";
    return CheckPublisherSignature(said.prov().publisher().to_string(), PublisherMessage(idl::ToJson(said, false)),
                              said.signature().to_string());
  }

  /**
   * On a secure mesh, "" when a verdict is signed by its publisher and that publisher is the
   * gate of the stage it speaks for (VerdictGateOf); else why not. Plain: "".
   */
  std::string CheckVerdict(const groundcell::GateVerdict& v) const;

  /** On a secure mesh, "" when every pass's signature is its gate's and the chain links; the structure is the caller's. */
  std::string CheckSignatures(const std::vector<groundcell::GatePass>& lineage) const;

 private:
  std::string SignatureHex(const std::string& message) const;
  std::string CheckPublisherSignature(const std::string& publisher, const std::string& message,
                                 const std::string& signature) const;
  std::shared_ptr<LineageSigner> signer_;
  std::shared_ptr<LineageVerifier> verifier_;
};

}  // namespace groundcell
