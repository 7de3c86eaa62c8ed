// The perception process: playback requests (gc/playback) in, scene snapshots (gc/scene) out.
// It reads a recording's frames manifest (frames, intrinsics, calibration; never the truth),
// perceives every frame in order on a worker thread and publishes one snapshot per frame with
// its event time, arrival time and calibration generation. A frame that cannot be read still
// gives a snapshot, carrying the error, so the gates downstream close instead of waiting. It
// opens files only under its frame roots (frame_roots.hpp); a request naming any other path is
// refused unopened, with a security event.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "groundcell/asset_library.hpp"
#include "groundcell/seen_ids.hpp"
#include "groundcell/frame_roots.hpp"
#include "groundcell/service.hpp"

namespace groundcell::perception {

/** Arrival = event + this: the budget of one perception frame, so that replays are deterministic. */
inline constexpr double kFrameLatency_s = 0.05;

class PerceptionService : public Service {
 public:
  static constexpr const char* kName = "perception";
  static constexpr Stage kStage = STAGE_PERCEPTION;

  explicit PerceptionService(ServiceContext& ctx);
  ~PerceptionService() override;

 private:
  void Work();
  void Play(const groundcell::PlaybackRequest& r);
  /** Refuses a playback that names a file outside the frame roots: a security event and a snapshot error. */
  void RefusePath(const groundcell::PlaybackRequest& r, const std::string& why,
                  const std::function<void(groundcell::SceneSnapshot&, uint32_t)>& stamp);

  ServiceContext& ctx_;
  CellConfig cell_;
  AssetLibrary assets_;
  Writer<groundcell::SceneSnapshot> scenes_;
  Writer<groundcell::SecurityEvent> security_;
  FrameRoots roots_;
  SeenIds seen_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<groundcell::PlaybackRequest> queue_;
  bool stop_ = false;
  std::thread worker_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::perception
