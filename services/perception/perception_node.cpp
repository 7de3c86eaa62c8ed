#include "perception_node.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/service_cell.hpp"
#include "perception_core.hpp"

namespace groundcell::perception {

namespace {

constexpr const char* kPerceptionVersion = "gc-perception@1";

/** Where a session's instance-label images go: <run_dir>/masks/<session>/ (or the temp dir). */
std::string MaskDir(const ServiceContext& ctx, const std::string& session) {
  std::string safe;
  for (char c : session) safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  const std::string root =
      ctx.options().run_dir.empty() ? std::filesystem::temp_directory_path().string() : ctx.options().run_dir;
  return root + "/masks/" + safe;
}

}  // namespace

PerceptionService::PerceptionService(ServiceContext& ctx)
    : ctx_(ctx),
      cell_(ServiceCell(ctx)),
      assets_(LoadAssetLibrary(ctx.Param("assets", DefaultAssetDir()))),
      scenes_(ctx.Advertise(topics::kScene)),
      security_(ctx.Advertise(topics::kSecurity)),
      roots_(ServiceFrameRoots(ctx, cell_)) {
  worker_ = std::thread([this] { Work(); });
  subs_.push_back(ctx.Subscribe(topics::kPlayback, [this](const groundcell::PlaybackRequest& r, const SampleInfo&) {
    if (!seen_.Insert(r.id())) return;
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back(r);
    cv_.notify_one();
  }));
  ctx.log().info("cell {}, {} cameras, asset library {}", cell_.VersionString(), cell_.cameras.size(), assets_.sha256);
  std::string roots;
  for (const std::string& r : roots_.roots()) roots += (roots.empty() ? "" : ", ") + r;
  ctx.log().info("recordings are read only under: {}", roots.empty() ? "nothing" : roots);
}

PerceptionService::~PerceptionService() {
  subs_.clear();
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    cv_.notify_one();
  }
  worker_.join();
}

void PerceptionService::Work() {
  for (;;) {
    groundcell::PlaybackRequest r;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      r = queue_.front();
      queue_.pop_front();
    }
    Play(r);
  }
}

void PerceptionService::Play(const groundcell::PlaybackRequest& r) {
  const std::string session = r.session().to_string();
  groundcell::VersionTuple v;
  v.perception(kPerceptionVersion);
  v.cell(Bounded(cell_.VersionString(), 40));
  v.asset_library(Bounded(assets_.sha256, 40));
  auto stamp = [&](groundcell::SceneSnapshot& s, uint32_t index) {
    s.playback_id(r.id());
    s.scene(Bounded(session, 64));
    s.frame_index(index);
    // an aged recording (fault injection): every observation time moves back together
    const double age = r.age_s();
    s.event_time_s(s.event_time_s() - age);
    for (auto& i : s.instances()) {
      i.event_time_s(i.event_time_s() - age);
      i.last_verified_s(i.last_verified_s() - age);
    }
    for (auto& rel : s.relations()) rel.last_verified_s(rel.last_verified_s() - age);
    for (auto& fx : s.fixtures()) fx.last_verified_s(fx.last_verified_s() - age);
    s.gripper().last_verified_s(s.gripper().last_verified_s() - age);
    s.tool().last_verified_s(s.tool().last_verified_s() - age);
    s.arrival_time_s(s.event_time_s() + kFrameLatency_s + r.delay_s());
    v.calibration_generation(s.calibration_generation());
    s.prov(MakeProvenance(ctx_.name(), r.id(), session, v, s.arrival_time_s()));
    s.id(DeriveRecordId("snapshot", r.id(), std::to_string(index)));
  };
  FramesManifest m;
  if (const auto why = roots_.Refusal(r.frames_file().to_string())) {
    RefusePath(r, *why, stamp);
    return;
  }
  try {
    m = LoadFramesManifest(r.frames_file().to_string());
    // everything the manifest names is judged before anything of it is opened
    // (the cell file this process itself runs is readable wherever it is)
    std::vector<std::string> named;
    std::error_code ec;
    if (!std::filesystem::equivalent(m.cell_file, cell_.file, ec)) named.push_back(m.cell_file);
    for (const ManifestFrame& f : m.frames) {
      for (const std::string* file : {&f.rgb, &f.depth, &f.cloud}) {
        if (!file->empty()) named.push_back(*file);
      }
    }
    for (const std::string& file : named) {
      if (const auto why = roots_.Refusal(file)) {
        RefusePath(r, "the frames manifest " + m.file + " names " + *why, stamp);
        return;
      }
    }
    const CellConfig rec_cell = LoadCell(m.cell_file);
    if (rec_cell.id != cell_.id) {
      throw Error("the recording " + m.file + " is of cell '" + rec_cell.id + "', this mesh runs cell '" + cell_.id +
                  "'");
    }
  } catch (const Error& e) {
    groundcell::SceneSnapshot s;
    s.frame_count(1);
    s.error(Bounded(e.what(), 256));
    stamp(s, 0);
    v.scene("");
    ctx_.log().error("playback {} of session {}: {}", HexU64(r.id()), session, e.what());
    scenes_.Write(s);
    return;
  }
  v.scene(Bounded(m.recording, 40));
  Perceiver perceiver(m, cell_, assets_);
  for (const ManifestFrame& f : m.frames) {
    groundcell::SceneSnapshot s;
    // when the frame was observed on the wall clock: gates judge its live age from here
    const int64_t observed_wall_ns = WallNowNs();
    try {
      const FrameImages images = ReadFrame(f, m);
      Perceiver::Result res = perceiver.Process(f, images);
      s = std::move(res.snapshot);
      // the masks go out of band, as one 16-bit label image per frame; mask_ref points into it
      if (!res.labels.empty()) {
        const std::string dir = MaskDir(ctx_, session);
        std::filesystem::create_directories(dir);
        char name[32];
        std::snprintf(name, sizeof name, "labels_%04u.png", f.index);
        std::vector<uchar> png;
        if (!cv::imencode(".png", res.labels, png))
          throw Error("cannot encode the label image of frame " + std::to_string(f.index));
        WriteFileAtomic(dir + "/" + name, std::string(png.begin(), png.end()));
        for (auto& inst : s.instances()) {
          inst.mask_ref(Bounded(dir + "/" + name + "#" + std::to_string(inst.instance_id()), 128));
        }
      }
      ctx_.log().info("session {} frame {}: {} instances in {:.1f} ms", session, f.index, s.instances().size(),
                      res.elapsed_ms);
    } catch (const Error& e) {
      s = groundcell::SceneSnapshot();
      s.camera(Bounded(m.camera, 32));
      s.event_time_s(f.at_s);
      s.error(Bounded(e.what(), 256));
      ctx_.log().error("session {} frame {}: {}", session, f.index, e.what());
    }
    s.recording(Bounded(m.recording, 64));
    s.observed_wall_ns(observed_wall_ns);
    s.frame_count(static_cast<uint32_t>(m.frames.size()));
    stamp(s, f.index);
    scenes_.Write(s);
  }
}

void PerceptionService::RefusePath(const groundcell::PlaybackRequest& r, const std::string& why,
                                   const std::function<void(groundcell::SceneSnapshot&, uint32_t)>& stamp) {
  ctx_.log().error("playback {} of session {} refused: {}", HexU64(r.id()), r.session().to_string(), why);
  groundcell::SecurityEvent e;
  e.parent_id(r.id());
  e.prov(MakeProvenance(ctx_.name(), r.id(), r.session().to_string(), {}, 0));
  e.kind(SECURITY_KIND_PATH_OUTSIDE_ROOTS);
  e.stage(STAGE_PERCEPTION);
  e.matched(Bounded(r.frames_file().to_string(), 128));
  e.excerpt(Bounded(why, 512));
  e.id(DeriveRecordId("security", r.id(), "path/" + why));
  security_.Write(e);
  groundcell::SceneSnapshot s;
  s.frame_count(1);
  s.error(Bounded("refused: " + why, 256));
  stamp(s, 0);
  scenes_.Write(s);
}

}  // namespace groundcell::perception
