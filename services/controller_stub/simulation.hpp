// The controller stub's simulated execution (issue "Approval, simulated execution and independent
// evaluation", item 3): the approved chain, step by step, on a kinematic model of the cell. The
// arm follows the approved joint path (forward kinematics of the cell's arm); a grasp attaches the
// object at the TCP, transport and pre-contact carry it, an insertion seats it along the socket
// axis, a placement or a release lets it go. Every motion ends off its target by a Gaussian draw
// (the cell's execution_noise) from a generator seeded with the cell's seed and the Sent, so
// repeated runs are identical. An injected fault makes a step fail (its skill's first failure
// state) or overrun its deadline (timeout); the step's declared fallback (retreat) then runs and
// the chain ends failed. No DDS.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "arm_model.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/injected_faults.hpp"
#include "skill_library.hpp"

namespace groundcell::controller {

/** Joint speed of the simulated arm: a motion of L rad (joint-space length) takes L / kJointSpeed seconds. */
inline constexpr double kJointSpeed_rad_s = 1.0;
/** Every step settles this long; a contact step (insert, place) pushes this much longer. */
inline constexpr double kSettle_s = 0.2;
inline constexpr double kContact_s = 0.5;
/** The fallback retreat lifts the TCP this far straight up. */
inline constexpr double kRetreat_m = 0.05;
/** An object the TCP or the held object passes this close to (beyond its box) counts as touched. */
inline constexpr double kTouch_m = 0.005;

/** One record of the execution, in order. */
struct SimEvent {
  ExecState state = EXEC_STATE_NONE;  // step started / completed / failed, fallback
  uint32_t step = 0;
  std::string skill;        // name@version
  std::string skill_state;  // the skill's completion or failure state
  double sim_time_s = 0;
  double duration_s = 0;
  std::string detail;
  /** step_completed: every object as the step left it (a goal of that step is judged on it). */
  std::vector<groundcell::SimObjectState> objects;
  uint32_t held_instance = 0;
};

struct SimInput {
  const groundcell::Sent* sent = nullptr;
  const groundcell::SceneSnapshot* scene = nullptr;  // the observation the task was bound in
  const CellConfig* cell = nullptr;
  const skills::SkillLibrary* library = nullptr;
  const geometry::ArmModel* arm = nullptr;
  ExecutionFault fault;  // for this Sent's dialogue (none: both steps 0)
};

struct SimResult {
  bool executed = false;  // every step completed
  std::vector<SimEvent> events;
  std::vector<groundcell::SimObjectState> end_state;
  std::vector<Eigen::Vector3d> tcp_path;
  std::vector<Eigen::Vector3d> held_path;
  uint32_t held_instance = 0;  // the object grasped (0: none)
  std::vector<std::string> calls;  // every skill call made, the fallback's too
  uint32_t steps_done = 0;
  double sim_time_s = 0;
  std::string detail;
};

/** Runs the chain of an admitted Sent (controller_core.hpp's Refusal was ""). */
SimResult Simulate(const SimInput& in);

}  // namespace groundcell::controller
