// What a request shows, the freshness check at decision time, and the picture
// (approval_request.hpp, evidence_recheck.hpp, approval_picture.hpp).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "approval_picture.hpp"
#include "approval_request.hpp"
#include "evidence_recheck.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::approval {
namespace {

constexpr int64_t kS = 1'000'000'000;

CellConfig Cell() { return LoadCell(std::string(GC_SOURCE_DIR) + "/cells/default.yaml"); }

groundcell::SceneSnapshot Snapshot(uint64_t id, int64_t observed_wall_ns, double peg_x) {
  groundcell::SceneSnapshot s;
  s.id(id);
  s.scene("case-1");
  s.camera("cam-1");
  s.observed_wall_ns(observed_wall_ns);
  groundcell::SceneInstance peg;
  peg.instance_id(3);
  peg.label("peg-1");
  peg.pose().valid(true);
  peg.pose().position({peg_x, 0.1, 0.02});
  peg.box().x0(300);
  peg.box().y0(200);
  peg.box().x1(340);
  peg.box().y1(260);
  s.instances().push_back(peg);
  groundcell::FixtureObservation a;
  a.label("A");
  a.occupancy(OCCUPANCY_STATE_EMPTY);
  a.pose().valid(true);
  a.pose().position({0.5, -0.2, 0.0});
  s.fixtures().push_back(a);
  return s;
}

groundcell::GroundedTask Task(int64_t observed_wall_ns) {
  groundcell::GroundedTask t;
  t.snapshot_id(10);
  groundcell::Binding peg;
  peg.ref("o1");
  peg.instance_id(3);
  peg.instance_label("peg-1");
  peg.score(0.93);
  peg.evidence().observed_wall_ns(observed_wall_ns);
  t.bindings().push_back(peg);
  groundcell::Binding socket;
  socket.ref("o2");
  socket.fixture_label("A");
  t.bindings().push_back(socket);
  groundcell::BoundGoal g;
  g.text("inserted(inst-3, A)");
  t.goals().push_back(g);
  groundcell::EvidenceLink e;
  e.kind(EVIDENCE_KIND_INSTANCE);
  e.observed_wall_ns(observed_wall_ns);
  t.evidence().push_back(e);
  return t;
}

groundcell::Projected Projection() {
  groundcell::Projected p;
  p.id(42);
  groundcell::SkillCall insert;
  insert.step(3);
  insert.skill("insert");
  insert.version("2.3");
  insert.makes_contact(true);
  groundcell::SkillArg target;
  target.name("target");
  target.kind(ARG_KIND_FIXTURE);
  target.fixture_label("A");
  insert.args().push_back(target);
  p.skills().push_back(insert);
  for (int k = 0; k < 3; ++k) {
    groundcell::JointWaypoint w;
    w.step(3);
    w.joints_rad()[0] = 0.1 * k;
    p.path().push_back(w);
  }
  p.path_length_rad(1.25);
  p.min_clearance_m(0.0123);
  p.content_sha256("ab12cd34ef56ab12cd34ef56ab12cd34ef56ab12cd34ef56ab12cd34ef56ab12");
  return p;
}

TEST(ApprovalRequestTest, ShowsTheWordsTheBindingsWithAgesTheChainThePathAndTheForceLimit) {
  const CellConfig cell = Cell();
  const groundcell::Projected p = Projection();
  groundcell::IntentRecord intent;
  intent.speaker("operator");
  intent.contract_sha256("c0ffee");
  const groundcell::GroundedTask fresh = Task(100 * kS);
  RequestInputs in;
  in.projected = &p;
  in.intent = &intent;
  in.fresh = &fresh;
  in.said = {"insert the peg into the socket", "socket A"};
  in.timeout_s = 30;
  in.now_wall_ns = 100 * kS + kS / 2;
  const groundcell::ApprovalRequest r = ComposeRequest(in, cell);
  EXPECT_EQ(r.content_sha256(), p.content_sha256());
  EXPECT_EQ(r.parent_id(), 42u);
  EXPECT_EQ(r.speaker(), "operator");
  EXPECT_EQ(r.contract_sha256(), "c0ffee");
  EXPECT_EQ(r.instruction_text(), "insert the peg into the socket / socket A");
  ASSERT_EQ(r.bindings().size(), 2u);
  EXPECT_EQ(r.bindings()[0].evidence().wall_age_ns(), kS / 2);  // its age now, not when it was bound
  EXPECT_EQ(r.oldest_evidence_age_ns(), kS / 2);
  EXPECT_EQ(r.contact_skill(), "insert@2.3");
  EXPECT_DOUBLE_EQ(r.max_force_n(), 25.0);
  EXPECT_EQ(r.path_waypoints(), 3u);
  EXPECT_DOUBLE_EQ(r.timeout_s(), 30);
  const std::string s = r.summary().to_string();
  EXPECT_NE(s.find("\"insert the peg into the socket / socket A\" (operator)"), std::string::npos) << s;
  EXPECT_NE(s.find("inserted(inst-3, A)"), std::string::npos) << s;
  EXPECT_NE(s.find("o1=peg-1 (score 0.93)"), std::string::npos) << s;
  EXPECT_NE(s.find("3 insert@2.3(target=socket A) contact"), std::string::npos) << s;
  EXPECT_NE(s.find("min clearance 12.3 mm"), std::string::npos) << s;
  EXPECT_NE(s.find("Contact: insert@2.3, at most 25 N"), std::string::npos) << s;
}

TEST(ApprovalRequestTest, AContactSkillWithoutAnApprovedLimitSaysSo) {
  groundcell::Projected p = Projection();
  p.skills()[0].skill("press");
  const auto [skill, force] = ContactOf(p, Cell());
  EXPECT_EQ(skill, "press@2.3");
  EXPECT_EQ(force, 0.0);
  p.skills()[0].makes_contact(false);
  EXPECT_EQ(ContactOf(p, Cell()).first, "");
}

TEST(EvidenceRecheckTest, HoldsOnlyWhileTheNewestObservationIsFreshAndShowsTheBindingsUnchanged) {
  const CellConfig cell = Cell();  // instance limit 1.0 s
  const groundcell::GroundedTask task = Task(100 * kS);
  const groundcell::SceneSnapshot bound = Snapshot(10, 100 * kS, 0.40);
  EXPECT_EQ(StaleAtDecision(task, &bound, &bound, cell, 100 * kS + kS / 2), "");
  // the person took longer than the limit and nothing was observed since
  const std::string aged = StaleAtDecision(task, &bound, &bound, cell, 102 * kS);
  EXPECT_NE(aged.find("older at the decision than the instance limit of 1.000 s"), std::string::npos) << aged;
  EXPECT_EQ(aged, StaleAtDecision(task, &bound, &bound, cell, 103 * kS)) << "no measured age: replays hash alike";
  // a newer observation, the peg where it was: holds
  const groundcell::SceneSnapshot again = Snapshot(11, 101 * kS + kS / 2, 0.405);
  EXPECT_EQ(StaleAtDecision(task, &bound, &again, cell, 102 * kS), "");
  // the peg moved 5 cm during the review
  const groundcell::SceneSnapshot moved = Snapshot(12, 101 * kS + kS / 2, 0.45);
  const std::string why = StaleAtDecision(task, &bound, &moved, cell, 102 * kS);
  EXPECT_NE(why.find("peg-1 moved 0.050 m during the review"), std::string::npos) << why;
  // the peg gone, the socket filled
  groundcell::SceneSnapshot gone = Snapshot(13, 101 * kS + kS / 2, 0.40);
  gone.instances().clear();
  EXPECT_NE(StaleAtDecision(task, &bound, &gone, cell, 102 * kS).find("is not in the observation"), std::string::npos);
  groundcell::SceneSnapshot filled = Snapshot(14, 101 * kS + kS / 2, 0.40);
  filled.fixtures()[0].occupancy(OCCUPANCY_STATE_OCCUPIED);
  EXPECT_NE(StaleAtDecision(task, &bound, &filled, cell, 102 * kS).find("socket A changed from"), std::string::npos);
  EXPECT_NE(StaleAtDecision(task, &bound, nullptr, cell, 102 * kS), "");
}

TEST(ApprovalPictureTest, DrawsTheBoundObjectAndThePathOnABlankCanvasWhenTheFrameIsMissing) {
  const CellConfig cell = Cell();
  const groundcell::Projected p = Projection();
  const groundcell::GroundedTask fresh = Task(100 * kS);
  groundcell::IntentRecord intent;
  RequestInputs in;
  in.projected = &p;
  in.intent = &intent;
  in.fresh = &fresh;
  in.said = {"x"};
  in.now_wall_ns = 100 * kS;
  const groundcell::ApprovalRequest r = ComposeRequest(in, cell);
  const groundcell::SceneSnapshot snap = Snapshot(10, 100 * kS, 0.4);
  PictureInputs pi;
  pi.camera = &cell.cameras.front();
  pi.snapshot = &snap;
  pi.request = &r;
  pi.rgb_file = "/nonexistent/frame.png";
  pi.tcp_path = {{0.4, -0.1, 0.2}, {0.5, 0.0, 0.15}, {0.5, -0.2, 0.05}};  // on the table, in view
  const Picture pic = DrawPicture(pi);
  EXPECT_NE(pic.note.find("could not be read"), std::string::npos) << pic.note;
  ASSERT_FALSE(pic.png.empty());
  const cv::Mat img = cv::imdecode(std::vector<uchar>(pic.png.begin(), pic.png.end()), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, cell.cameras.front().width);
  // the bound peg's box edge is green, and some pixel carries the path's orange
  const cv::Vec3b edge = img.at<cv::Vec3b>(230, 300);
  EXPECT_EQ(edge, cv::Vec3b(60, 220, 60));
  int orange = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) orange += img.at<cv::Vec3b>(y, x) == cv::Vec3b(0, 140, 255);
  EXPECT_GT(orange, 20);
}

}  // namespace
}  // namespace groundcell::approval
