// Typed IDs: an InstructionId cannot be passed where a ProposalId is expected.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace groundcell {

/** A 64-bit identifier tagged with what it identifies. 0 is "none". */
template <class Tag>
class Id {
 public:
  constexpr Id() = default;
  constexpr explicit Id(uint64_t value) : value_(value) {}
  constexpr uint64_t value() const { return value_; }
  constexpr bool valid() const { return value_ != 0; }
  constexpr auto operator<=>(const Id&) const = default;
  /** 16 lowercase hex digits. */
  std::string ToHex() const;

 private:
  uint64_t value_ = 0;
};

std::string HexU64(uint64_t v);
/** Parses 16 hex digits (optionally "0x"-prefixed); throws Error otherwise. */
uint64_t ParseHexU64(std::string_view text);

template <class Tag>
std::string Id<Tag>::ToHex() const {
  return HexU64(value_);
}

using InstructionId = Id<struct InstructionTag>;
using AnswerId = Id<struct AnswerTag>;
using CandidateId = Id<struct CandidateTag>;
using IntentId = Id<struct IntentTag>;
using GroundedTaskId = Id<struct GroundedTaskTag>;
using ProposalId = Id<struct ProposalTag>;
using ProjectedId = Id<struct ProjectedTag>;
using ApprovalRequestId = Id<struct ApprovalRequestTag>;
using ApprovalDecisionId = Id<struct ApprovalDecisionTag>;
using SentId = Id<struct SentTag>;
using ExecutionId = Id<struct ExecutionTag>;
using EvaluationId = Id<struct EvaluationTag>;
using VerdictId = Id<struct VerdictTag>;
using SnapshotId = Id<struct SnapshotTag>;
using SecurityEventId = Id<struct SecurityEventTag>;
/** Key of a service on the heartbeat and service-state topics. */
using ServiceKey = Id<struct ServiceKeyTag>;

/** Perceived instance IDs are 32-bit in the records. */
class InstanceId {
 public:
  constexpr InstanceId() = default;
  constexpr explicit InstanceId(uint32_t value) : value_(value) {}
  constexpr uint32_t value() const { return value_; }
  constexpr auto operator<=>(const InstanceId&) const = default;

 private:
  uint32_t value_ = 0;
};

/**
 * Deterministic record ID: the first 8 bytes of SHA-256 over (kind, parent, content), so the
 * same inputs give the same IDs and replay hashes. Never 0.
 */
uint64_t DeriveRecordId(std::string_view kind, uint64_t parent, std::string_view content);

/** Stable key of a service name (FNV-1a 64). Never 0. */
ServiceKey ServiceKeyOf(std::string_view service);

}  // namespace groundcell

template <class Tag>
struct std::hash<groundcell::Id<Tag>> {
  size_t operator()(const groundcell::Id<Tag>& id) const noexcept { return std::hash<uint64_t>{}(id.value()); }
};
