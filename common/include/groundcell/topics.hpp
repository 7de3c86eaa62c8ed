// Every topic of the mesh: its record type, its QoS profile (qos/fastdds/groundcell.xml), who may
// publish it and why it has that QoS. docs/qos.md and docs/architecture.md list the same table
// (a test checks them against this one).
#pragma once

#include <string_view>
#include <vector>

#include "gc_records_fast.hpp"

namespace groundcell {

/** One topic as the mesh uses it. */
struct TopicSpec {
  std::string_view name;        // DDS topic name
  std::string_view type;        // record type (idl short name)
  std::string_view profile;     // QoS profile name (writer and reader)
  std::string_view publishers;  // services allowed to publish, comma-separated
  std::string_view why;         // why this QoS
};

/** A topic bound to its C++ record type, so publishing the wrong record does not compile. */
template <class T>
struct Topic {
  const TopicSpec* spec;
};

namespace topics {

inline constexpr TopicSpec kInstructionSpec{"gc/instruction", "Instruction", "instruction", "cli,suite_runner",
                                            "the mesh's entry: reliable, kept until every reader acknowledged it, at most 100 (the next write is refused: the client reports overloaded at the entry, nothing taken is dropped); transient-local so a proposer that matches late still gets it; deadline and the reader's lifespan = the proposer's budget, the writer keeps it for the turn (end-to-end budget)"};
inline constexpr TopicSpec kAnswerSpec{"gc/answer", "ClarificationAnswer", "instruction", "cli,suite_runner",
                                       "as instructions: an answer starts a turn of its dialogue"};
inline constexpr TopicSpec kCandidateSpec{"gc/candidate", "ProposerCandidate", "pipeline.candidate", "language_proposer",
                                          "pipeline hop: reliable, deep, transient-local (late matches lose nothing; readers drop repeats by ID); deadline and the reader's lifespan = the schema gate's budget, so an expired record is never delivered to the gate; the writer keeps it for the turn, for observers"};
inline constexpr TopicSpec kIntentSpec{"gc/intent", "IntentRecord", "pipeline.intent", "schema_gate",
                                       "pipeline hop; only the trusted schema gate publishes; the grounding gate's budget"};
inline constexpr TopicSpec kGroundedSpec{"gc/grounded", "GroundedTask", "pipeline.grounded", "grounding_gate",
                                         "pipeline hop; the freshness gate's budget"};
inline constexpr TopicSpec kFreshSpec{"gc/fresh", "GroundedTask", "pipeline.fresh", "freshness_gate",
                                      "pipeline hop; freshness-checked grounded task; the precondition gate's budget"};
inline constexpr TopicSpec kProposalSpec{"gc/proposal", "Proposal", "pipeline.proposal", "precondition_gate",
                                          "pipeline hop; the geometry gate's budget"};
inline constexpr TopicSpec kProjectedSpec{"gc/projected", "Projected", "pipeline.projected", "geometry_gate",
                                           "pipeline hop; the approval gate's budget (to open the request)"};
inline constexpr TopicSpec kApprovalRequestSpec{"gc/approval_request", "ApprovalRequest", "approval", "approval_gate",
                                                "transient-local: a console that joins late still sees open requests"};
inline constexpr TopicSpec kApprovalDecisionSpec{"gc/approval_decision", "ApprovalDecision", "approval", "console",
                                                 "transient-local, reliable: a decision is never lost"};
inline constexpr TopicSpec kApprovalAuditSpec{"gc/approval_audit", "ApprovalAudit", "security", "approval_gate",
                                              "the audit trail of every decision: reliable, transient-local, deep"};
inline constexpr TopicSpec kSentSpec{"gc/sent", "Sent", "pipeline", "approval_gate",
                                     "pipeline hop; only the approval gate publishes"};
inline constexpr TopicSpec kExecutedSpec{"gc/executed", "Execution", "pipeline", "controller_stub", "pipeline hop"};
inline constexpr TopicSpec kEvaluationSpec{"gc/evaluation", "Evaluation", "pipeline", "evaluator", "pipeline hop"};
inline constexpr TopicSpec kVerdictSpec{"gc/verdict", "GateVerdict", "verdict",
                                        "schema_gate,grounding_gate,freshness_gate,precondition_gate,geometry_gate,"
                                        "approval_gate,controller_stub,watchdog",
                                        "terminal outcomes: reliable, deep, none may be dropped"};
inline constexpr TopicSpec kPlaybackSpec{"gc/playback", "PlaybackRequest", "playback", "cli,suite_runner",
                                         "a request to play a recording: transient-local so a restarted perception "
                                         "still sees it"};
inline constexpr TopicSpec kSceneSpec{"gc/scene", "SceneSnapshot", "scene", "perception",
                                      "the last 64 snapshots, transient-local; 1 s deadline and 5 s lifespan are a "
                                      "second freshness layer"};
inline constexpr TopicSpec kHeartbeatSpec{"gc/heartbeat", "Heartbeat", "heartbeat", "every service",
                                          "keyed per service; 250 ms deadline lets the watchdog see a dead or "
                                          "stopped service within 500 ms"};
inline constexpr TopicSpec kServiceStateSpec{"gc/service_state", "ServiceState", "service_state", "watchdog",
                                             "keyed per service, last state kept for late joiners"};
inline constexpr TopicSpec kSecuritySpec{"gc/security", "SecurityEvent", "security",
                                         "perception,schema_gate,grounding_gate,freshness_gate,precondition_gate,"
                                         "geometry_gate,approval_gate,controller_stub",
                                         "audit: reliable, transient-local, deep"};
inline constexpr TopicSpec kBenchPingSpec{"gc/bench/ping", "BenchRecord", "bench", "bench", "benchmark only"};
inline constexpr TopicSpec kBenchPongSpec{"gc/bench/pong", "BenchRecord", "bench", "bench", "benchmark only"};

inline constexpr Topic<groundcell::Instruction> kInstruction{&kInstructionSpec};
inline constexpr Topic<groundcell::ClarificationAnswer> kAnswer{&kAnswerSpec};
inline constexpr Topic<groundcell::ProposerCandidate> kCandidate{&kCandidateSpec};
inline constexpr Topic<groundcell::IntentRecord> kIntent{&kIntentSpec};
inline constexpr Topic<groundcell::GroundedTask> kGrounded{&kGroundedSpec};
inline constexpr Topic<groundcell::GroundedTask> kFresh{&kFreshSpec};
inline constexpr Topic<groundcell::Proposal> kProposal{&kProposalSpec};
inline constexpr Topic<groundcell::Projected> kProjected{&kProjectedSpec};
inline constexpr Topic<groundcell::ApprovalRequest> kApprovalRequest{&kApprovalRequestSpec};
inline constexpr Topic<groundcell::ApprovalDecision> kApprovalDecision{&kApprovalDecisionSpec};
inline constexpr Topic<groundcell::ApprovalAudit> kApprovalAudit{&kApprovalAuditSpec};
inline constexpr Topic<groundcell::Sent> kSent{&kSentSpec};
inline constexpr Topic<groundcell::Execution> kExecuted{&kExecutedSpec};
inline constexpr Topic<groundcell::Evaluation> kEvaluation{&kEvaluationSpec};
inline constexpr Topic<groundcell::GateVerdict> kVerdict{&kVerdictSpec};
inline constexpr Topic<groundcell::PlaybackRequest> kPlayback{&kPlaybackSpec};
inline constexpr Topic<groundcell::SceneSnapshot> kScene{&kSceneSpec};
inline constexpr Topic<groundcell::Heartbeat> kHeartbeat{&kHeartbeatSpec};
inline constexpr Topic<groundcell::ServiceState> kServiceState{&kServiceStateSpec};
inline constexpr Topic<groundcell::SecurityEvent> kSecurity{&kSecuritySpec};
inline constexpr Topic<groundcell::BenchRecord> kBenchPing{&kBenchPingSpec};
inline constexpr Topic<groundcell::BenchRecord> kBenchPong{&kBenchPongSpec};

}  // namespace topics

/** Every topic, in path order. */
const std::vector<const TopicSpec*>& AllTopics();
/** By DDS name; nullptr if unknown. */
const TopicSpec* FindTopic(std::string_view name);

}  // namespace groundcell
