#include "groundcell/topics.hpp"

namespace groundcell {

const std::vector<const TopicSpec*>& AllTopics() {
  using namespace topics;
  static const std::vector<const TopicSpec*> all{
      &kInstructionSpec, &kAnswerSpec,           &kCandidateSpec,        &kIntentSpec,       &kGroundedSpec,
      &kFreshSpec,       &kProposalSpec,         &kProjectedSpec,        &kApprovalRequestSpec,
      &kApprovalDecisionSpec, &kApprovalAuditSpec, &kSentSpec,        &kExecutedSpec,         &kEvaluationSpec,   &kVerdictSpec,
      &kPlaybackSpec,    &kSceneSpec,       &kHeartbeatSpec,        &kServiceStateSpec,     &kSecuritySpec,     &kBenchPingSpec,
      &kBenchPongSpec};
  return all;
}

const TopicSpec* FindTopic(std::string_view name) {
  for (const TopicSpec* t : AllTopics()) {
    if (t->name == name) return t;
  }
  return nullptr;
}

}  // namespace groundcell
