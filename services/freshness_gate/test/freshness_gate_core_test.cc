// The freshness gate's logic without DDS: grounded tasks with evidence links against the default
// cell's limits (instance 1.0 s, fixture 2.0 s, gripper 0.5 s) and later snapshots.
#include "freshness_gate_core.hpp"

#include <gtest/gtest.h>

#include "gc_records_fast.hpp"
#include "groundcell/scene_store.hpp"

namespace groundcell::freshness {
namespace {

const FreshnessCore& Core() {
  static const FreshnessCore core(LoadCell(DefaultCellFile()));
  return core;
}

groundcell::SceneSnapshot Snap(uint64_t id, uint32_t frame, double at, double x, uint32_t generation = 1) {
  groundcell::SceneSnapshot s;
  s.id(id);
  s.scene("session-1");
  s.camera("cam-1");
  s.frame_index(frame);
  s.frame_count(2);
  s.event_time_s(at);
  s.arrival_time_s(at + 0.05);
  s.calibrated(true);
  s.calibration_generation(generation);
  groundcell::SceneInstance in;
  in.instance_id(1);
  in.label("inst-1");
  groundcell::Pose3 p;
  p.valid(true);
  p.position({x, 0.1, 0.02});
  in.pose(p);
  in.last_verified_s(at);
  s.instances().push_back(in);
  return s;
}

groundcell::EvidenceLink Link(EvidenceKind kind, const groundcell::SceneSnapshot& s, uint32_t entity) {
  groundcell::EvidenceLink e;
  e.field(kind == EVIDENCE_KIND_INSTANCE ? "bindings[0]" : "snapshot");
  e.kind(kind);
  e.source(s.id());
  e.entity(entity);
  e.event_time_s(s.event_time_s());
  e.arrival_time_s(s.arrival_time_s());
  e.calibration_generation(s.calibration_generation());
  return e;
}

groundcell::GroundedTask Task(const groundcell::SceneSnapshot& s) {
  groundcell::GroundedTask t;
  t.snapshot_id(s.id());
  groundcell::Binding b;
  b.ref("o1");
  b.instance_id(1);
  b.instance_label("inst-1");
  t.bindings().push_back(b);
  t.evidence().push_back(Link(EVIDENCE_KIND_SCENE_SNAPSHOT, s, 0));
  t.evidence().push_back(Link(EVIDENCE_KIND_CALIBRATION, s, 0));
  t.evidence().push_back(Link(EVIDENCE_KIND_INSTANCE, s, 1));
  return t;
}

TEST(FreshnessCore, FreshEvidencePassesWithItsUseTime) {
  const groundcell::SceneSnapshot s = Snap(10, 0, 0.0, 0.40);
  const groundcell::GroundedTask t = Task(s);
  const FreshnessDecision d = Core().Evaluate({&t, &s, {&s}, 0.3});
  EXPECT_TRUE(d.pass) << d.detail;
  ASSERT_EQ(d.evidence.size(), 3u);
  EXPECT_DOUBLE_EQ(d.evidence[2].use_time_s(), 0.3);
  EXPECT_DOUBLE_EQ(d.max_age_s, 0.3);
}

TEST(FreshnessCore, AnObservationOlderThanItsLimitIsStale) {
  const groundcell::SceneSnapshot s = Snap(10, 0, 0.0, 0.40);
  const groundcell::GroundedTask t = Task(s);
  const FreshnessDecision d = Core().Evaluate({&t, &s, {&s}, 1.5});
  EXPECT_FALSE(d.pass);
  EXPECT_EQ(d.reason, REASON_STALE_OBSERVATION);
  // scene_snapshot and instance are both over their 1.0 s limits
  ASSERT_EQ(d.stale.size(), 2u);
  EXPECT_NE(d.stale[0].find("age 1.500 s exceeds the scene_snapshot limit of 1.000 s"), std::string::npos)
      << d.stale[0];
  EXPECT_NE(d.stale[1].find("instance 1"), std::string::npos) << d.stale[1];
}

/** `t` with every observation in its evidence made at `observed_wall_ns` on the wall clock. */
groundcell::GroundedTask ObservedAt(groundcell::GroundedTask t, int64_t observed_wall_ns) {
  for (auto& e : t.evidence()) {
    if (e.kind() != EVIDENCE_KIND_CALIBRATION) e.observed_wall_ns(observed_wall_ns);
  }
  return t;
}

TEST(FreshnessCore, EvidenceOlderThanItsLimitOnTheWallClockIsStaleThoughFreshOnTheRecording) {
  // issue 10: after a stall, evidence 0.3 s old on the recording clock was 2.4 s old when used
  const groundcell::SceneSnapshot s = Snap(10, 0, 0.0, 0.40);
  const int64_t observed = 1'000'000'000'000;
  const groundcell::GroundedTask t = ObservedAt(Task(s), observed);
  FreshnessInput in{&t, &s, {&s}, 0.3};
  in.use_wall_ns = observed + 400'000'000;  // used 0.4 s after it was observed: fresh on both clocks
  FreshnessDecision d = Core().Evaluate(in);
  EXPECT_TRUE(d.pass) << d.detail;
  EXPECT_DOUBLE_EQ(d.max_wall_age_s, 0.4);
  EXPECT_EQ(d.evidence[2].wall_age_ns(), 400'000'000);
  in.use_wall_ns = observed + 2'400'000'000;
  d = Core().Evaluate(in);
  EXPECT_FALSE(d.pass);
  EXPECT_EQ(d.reason, REASON_STALE_OBSERVATION);
  EXPECT_NE(d.detail.find("was observed 2.400 s ago on the wall clock, past the scene_snapshot limit of 1.000 s"),
            std::string::npos)
      << d.detail;
  // without a wall-clock time of use (a replay judged on the recording clock only) it passes
  in.use_wall_ns = 0;
  EXPECT_TRUE(Core().Evaluate(in).pass);
}

// Evidence fresh when the turn began that aged past its limit while the record waited in the mesh
// (a stalled or overloaded gate) is the mesh's delay, not the instruction's evidence: an honest
// deadline_missed, never stale_observation; so is older evidence bound while a newer observation
// within the limit is at hand (the binding came late). Evidence already past its limit when the
// turn began, with nothing newer, is stale (a camera that stopped).
TEST(FreshnessCore, EvidenceThatAgedWhileTheRecordWaitedIsADeadlineMissNotStale) {
  const groundcell::SceneSnapshot s = Snap(10, 0, 0.0, 0.40);
  const int64_t observed = 1'000'000'000'000;
  const groundcell::GroundedTask t = ObservedAt(Task(s), observed);
  FreshnessInput in{&t, &s, {&s}, 0.3};
  in.said_wall_ns = observed + 300'000'000;   // said 0.3 s after it was observed
  in.use_wall_ns = observed + 1'400'000'000;  // used 1.1 s later, past the 1 s limit
  FreshnessDecision d = Core().Evaluate(in);
  EXPECT_FALSE(d.pass);
  EXPECT_EQ(d.reason, REASON_DEADLINE_MISSED) << d.detail;
  EXPECT_TRUE(d.stale.empty());
  EXPECT_NE(d.detail.find("was observed 1.400 s ago on the wall clock"), std::string::npos) << d.detail;
  EXPECT_NE(d.detail.find("it was 0.300 s old when the turn began 1.100 s before"), std::string::npos) << d.detail;
  in.said_wall_ns = observed + 1'200'000'000;  // already past its limit when said, nothing newer
  d = Core().Evaluate(in);
  EXPECT_EQ(d.reason, REASON_STALE_OBSERVATION) << d.detail;
  // a newer observation of the scene, 0.2 s old, is at hand: the camera is alive, the binding was late
  groundcell::SceneSnapshot newer = Snap(11, 1, 1.2, 0.40);
  newer.observed_wall_ns(observed + 1'200'000'000);
  in.observed = {&s, &newer};
  d = Core().Evaluate(in);
  EXPECT_EQ(d.reason, REASON_DEADLINE_MISSED) << d.detail;
  EXPECT_NE(d.detail.find("a newer observation of the scene, 0.200 s old, came too late to be bound"),
            std::string::npos)
      << d.detail;
  // stale on the recording clock as well: stale, whatever happened on the way
  in.observed = {&s};
  in.said_wall_ns = observed + 300'000'000;
  in.use_time_s = 1.6;
  d = Core().Evaluate(in);
  EXPECT_EQ(d.reason, REASON_STALE_OBSERVATION) << d.detail;
}

TEST(FreshnessCore, EvidenceThatArrivedAfterItsUseIsStale) {
  const groundcell::SceneSnapshot s = Snap(10, 0, 0.0, 0.40);
  const groundcell::GroundedTask t = Task(s);
  const FreshnessDecision d = Core().Evaluate({&t, &s, {&s}, 0.02});
  EXPECT_FALSE(d.pass);
  EXPECT_NE(d.detail.find("arrived at 0.050 s, after its use at 0.020 s"), std::string::npos) << d.detail;
}

TEST(FreshnessCore, AnOlderCalibrationGenerationIsStale) {
  const groundcell::SceneSnapshot s = Snap(10, 0, 0.0, 0.40, 0);
  const groundcell::GroundedTask t = Task(s);
  const FreshnessDecision d = Core().Evaluate({&t, &s, {&s}, 0.3});
  EXPECT_FALSE(d.pass);
  EXPECT_EQ(d.detail, "calibration generation 0 is older than the cell's generation 1");
}

TEST(FreshnessCore, ANewerObservationThatMovedTheBoundInstanceMakesTheBindingStale) {
  const groundcell::SceneSnapshot s0 = Snap(10, 0, 0.0, 0.40);
  const groundcell::SceneSnapshot s1 = Snap(11, 1, 0.5, 0.58);
  const groundcell::GroundedTask t = Task(s0);
  const FreshnessDecision d = Core().Evaluate({&t, &s0, {&s0, &s1}, 0.52});
  EXPECT_FALSE(d.pass);
  EXPECT_NE(d.detail.find("inst-1 moved 0.180 m in the observation at 0.500 s"), std::string::npos) << d.detail;
  // the same instance a few millimetres away (noise) is no move
  const groundcell::SceneSnapshot s2 = Snap(12, 1, 0.5, 0.405);
  EXPECT_TRUE(Core().Evaluate({&t, &s0, {&s0, &s2}, 0.52}).pass);
}

TEST(SceneStore, LatestArrivedWaitsUntilLaterFramesCannotMatter) {
  SceneStore store;
  store.Add(Snap(10, 0, 0.0, 0.40));
  // frame 1 of 2 not in yet: whether it arrived by 0.6 s is unknown
  SceneStore::Lookup l = store.LatestArrived("session-1", 0.6);
  EXPECT_EQ(l.snapshot->id(), 10u);
  EXPECT_FALSE(l.settled);
  store.Add(Snap(11, 1, 0.5, 0.58));
  l = store.LatestArrived("session-1", 0.52);  // frame 1 arrives at 0.55
  EXPECT_EQ(l.snapshot->id(), 10u);
  EXPECT_TRUE(l.settled);
  l = store.LatestArrived("session-1", 0.6);
  EXPECT_EQ(l.snapshot->id(), 11u);
  EXPECT_TRUE(l.settled);
  bool settled = false;
  EXPECT_EQ(store.ObservedBy("session-1", 0.52, &settled).size(), 2u);
  EXPECT_TRUE(settled);
  EXPECT_FALSE(store.Add(Snap(11, 1, 0.5, 0.58)));
  EXPECT_EQ(store.ById(11)->frame_index(), 1u);
  EXPECT_EQ(store.ById(99), nullptr);
}

TEST(SceneStore, ALaterPlaybackOfTheSessionReplacesTheEarlierOneWhole) {
  auto played = [](uint64_t id, uint32_t index, double x, uint64_t playback, int64_t observed_wall_ns) {
    groundcell::SceneSnapshot s = Snap(id, index, 0.5 * index, x);
    s.playback_id(playback);
    s.observed_wall_ns(observed_wall_ns);
    return s;
  };
  SceneStore store;
  store.Add(played(10, 0, 0.40, 1, 1000));
  store.Add(played(11, 1, 0.41, 1, 1001));
  EXPECT_EQ(store.LatestArrived("session-1", 0.6).snapshot->id(), 11u);
  // the recording seen again: its first frame replaces the session, which waits for the rest
  EXPECT_TRUE(store.Add(played(20, 0, 0.40, 2, 5000)));
  SceneStore::Lookup l = store.LatestArrived("session-1", 0.6);
  EXPECT_EQ(l.snapshot->id(), 20u);
  EXPECT_FALSE(l.settled);
  // a task bound to a replaced frame is still judged against that frame
  ASSERT_NE(store.ById(11), nullptr);
  EXPECT_EQ(store.ById(11)->playback_id(), 1u);
  EXPECT_TRUE(store.Add(played(21, 1, 0.41, 2, 5001)));
  l = store.LatestArrived("session-1", 0.6);
  EXPECT_EQ(l.snapshot->id(), 21u);
  EXPECT_TRUE(l.settled);
  // the earlier playback delivered late (a transient-local replay) changes nothing
  EXPECT_FALSE(store.Add(played(10, 0, 0.40, 1, 1000)));
  EXPECT_EQ(store.LatestArrived("session-1", 0.6).snapshot->id(), 21u);
}

}  // namespace
}  // namespace groundcell::freshness
