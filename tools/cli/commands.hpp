// The groundcell subcommands. Each returns the process exit code: 0 success, 1 failure at run
// time, 2 bad input (arguments, files). Errors are printed as "groundcell <cmd>: message".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "groundcell/dds_security.hpp"

namespace groundcell {
struct CellConfig;
}
namespace groundcell::launcher {
struct Manifest;
}

namespace groundcell::cli {

/** Where a command finds its mesh. */
struct MeshLocation {
  int domain = 0;
  std::string run_dir;
  /** DDS Security's PKI to join with ("": the running mesh's, from its state file, else the default cell's). */
  std::string pki_dir;
  /** Plain DDS, for a mesh started with `up --insecure`. */
  bool insecure = false;
};

/**
 * The identity `who` (cli, console-NAME) takes to join the mesh at `where`: plain DDS with
 * `insecure` or when the running mesh is plain, `where.pki_dir` when given, else the running
 * mesh's PKI, else the default cell's when it has one.
 */
DdsIdentity ClientIdentity(const MeshLocation& where, const std::string& who);

struct UpOptions {
  MeshLocation where;
  std::string manifest;
  std::string cell;
  std::string qos_file;
  std::vector<std::string> frame_roots;  // more directories perception may read recordings from
  /** This host's share of the manifest (docs/hosts.md); empty = every service. */
  std::vector<std::string> services;
  double timeout_s = 20.0;
  /** DDS Security's PKI ("": DefaultPkiDir of the cell, made or completed by EnsurePki). */
  std::string pki_dir;
  /** Plain DDS: any participant on the domain can act as any gate. For debugging only; `status` says so. */
  bool insecure = false;
  /** Approvers whose console identities the PKI must also hold (run's scripted console). */
  std::vector<std::string> consoles;
};
int Up(const UpOptions& o);

/**
 * The services of `manifest` this host runs: `only` in manifest order, all when `only` is empty,
 * none when it is {"none"}. Error naming the manifest's services when `only` names one it does
 * not have.
 */
std::vector<std::string> HostShare(const launcher::Manifest& manifest, const std::vector<std::string>& only);

struct DownOptions {
  MeshLocation where;
  double timeout_s = 20.0;
};
int Down(const DownOptions& o);

struct StatusOptions {
  MeshLocation where;
  bool json = false;
};
int Status(const StatusOptions& o);

struct EchoOptions {
  int domain = 0;
  DdsIdentity security;
  std::string topic;
  std::string qos_file;
  int count = 0;          // 0 = until interrupted / timeout
  double timeout_s = 0;   // 0 = none
  bool canonical = false;
};
int Echo(const EchoOptions& o);

struct EchoFileOptions {
  std::string file;                // an MCAP recording (the ledger's, or `groundcell record`'s)
  std::vector<std::string> topics;  // only these (all when empty)
  int count = 0;                   // 0 = all
  bool canonical = false;
  bool summary = false;            // per topic: records, CDR bytes, bytes as JSON lines
  bool unfinished = false;         // read a recording its recorder never closed, saying so
};
/** Prints a recording's records as JSON lines (topic, type, hash, times, record). */
int EchoFile(const EchoFileOptions& o);

struct ReplayOptions {
  std::string file;          // a run's recording (OUT/run/ledger.mcap)
  MeshLocation where;        // the fresh mesh: its domain and run directory
  std::string manifest;
  std::string cell;
  std::string qos_file;
  std::string approver = "suite_runner";  // who the scripted console decides as again
  double case_timeout_s = 10.0;
};
/**
 * Plays a recording's instructions, answers and playback requests into a fresh mesh (its approval
 * decisions made again by the scripted console) and compares every dialogue's replay hash with the
 * recorded one, naming the first record that differs and why. 0: all the same; 1: some differ.
 */
int Replay(const ReplayOptions& o);

struct RecordOptions {
  int domain = 0;
  DdsIdentity security;
  std::string qos_file;
  std::vector<std::string> topics;
  bool all = false;        // every topic of the mesh
  std::string out;         // FILE.mcap
  double duration_s = 0;   // 0 = until interrupted
  int count = 0;           // 0 = no limit
};
/** Records topics of a running mesh into an MCAP file until interrupted (or --duration/--count). */
int Record(const RecordOptions& o);

struct DiscoveryOptions {
  int domain = 0;
  DdsIdentity security;
  std::string qos_file;
  double timeout_s = 0;  // 0 = until interrupted
};
/** Prints DDS discovery events (participants, readers, writers found or lost) as JSON lines. */
int Discovery(const DiscoveryOptions& o);

struct SayOptions {
  MeshLocation where;
  std::string qos_file;
  std::string text;
  std::string speaker = "operator";
  /** The PKI identity that says it (signs it, and joins the mesh as it): the cell's speaker_identities say whom it may speak as. */
  std::string identity = "cli";
  std::string scene;
  std::string dialogue;
  bool answer = false;
  double timeout_s = 10.0;
  /** At a projection, wait for the approval console's decision (Sent or a reject) instead of printing the proposal. */
  bool wait_approval = false;
  /** While waiting for the decision, observe the scene again every 0.3 s, as a live camera does. */
  bool live = false;
};
/** Says one instruction (or, with answer, one reply in a dialogue) and prints the outcome record. */
int Say(const SayOptions& o);

struct FaultOptions {
  MeshLocation where;
  std::string kind;  // kill | stop | delay | clear
  std::string service;
  double for_s = 1.0;     // stop
  int64_t delay_ms = 0;   // delay
};
/** Injects one fault into a service of the running mesh (docs/faults.md) and says what it did. */
int Fault(const FaultOptions& o);

struct RunOptions {
  MeshLocation where;
  std::string qos_file;
  std::string suite;
  std::string out_dir;
  std::string manifest;
  std::string cell;
  /** This host's share of the manifest; the others run on other hosts of the domain. */
  std::vector<std::string> services;
  double case_timeout_s = 10.0;
  /** Who the scripted console decides as (one of the cell's approvers for a case to pass approval). */
  std::string approver = "suite_runner";
};
/** The main job: brings a mesh up, replays a suite, writes report.md and report.json. */
int Run(const RunOptions& o);

struct RenderOptions {
  std::string scene_dir;
  std::string out_dir;  // default: <scene_dir>/render
};
/** Renders a synthetic scene's frames (rgb, depth, truth) and frames.yaml from its truth. */
int Render(const RenderOptions& o);

struct PerceiveOptions {
  std::string scene_dir;
  std::string out_dir;  // default: <scene_dir>/perceive
};
/** Runs perception on every frame of a scene; writes snapshots, overlays and, with truth, scores. */
int Perceive(const PerceiveOptions& o);

struct EvaluateCloudsOptions {
  std::string dir;          // the labelled .pcd clouds
  std::string labels_file;  // colours and kinds written down per cloud ("": none)
  std::string out_dir;      // "": print only; else evaluation.md, scores.json and overlays
  std::string segmentation = "lccp";  // lccp or euclidean
};
/** Perceives every labelled cloud of a directory and scores it (docs/perception-eval.md). */
int EvaluateClouds(const EvaluateCloudsOptions& o);

struct ConsoleOptions {
  MeshLocation where;
  std::string qos_file;
  std::string cell;             // "": the running mesh's cell, else the default cell
  std::string bind = "127.0.0.1";
  int port = 8470;
  std::string name;             // the console's name in its decisions ("": web-<port>)
  double run_for_s = 0;         // 0: until interrupted
};
/** Serves the web approval console (docs/approval.md) until interrupted. */
int Console(const ConsoleOptions& o);

struct TokenOptions {
  MeshLocation where;
  std::string cell;
  std::string name;  // one of the cell's approvers
};
/** Makes a new sign-in token for approver `name`: its hash goes to the cell's approver_tokens file, the token to stdout. */
int Token(const TokenOptions& o);

struct PkiOptions {
  std::string action;  // init | regen | revoke | list
  std::string name;    // regen, revoke: the identity
  std::string dir;     // "": DefaultPkiDir(cell id)
  std::string cell;
  std::string manifest;
};
/** The cell's DDS Security PKI (docs/security.md). */
int Pki(const PkiOptions& o);
/** <source>/.groundcell/pki/<cell id>. */
std::string DefaultPkiDir(const std::string& cell_id);
/**
 * Makes the cell's PKI in `dir`, or completes it: an identity for every one of `services`, for
 * the web console, for each of the cell's approvers and of `consoles` (console-NAME), for the
 * supervisor and the command line, each permitted what MeshIdentities grants (re-issued when its
 * grants changed). A revoked identity is not issued again (Error naming it). What it did, or "".
 */
std::string EnsurePki(const std::string& dir, const CellConfig& cell, const std::vector<std::string>& services,
                      const std::vector<std::string>& consoles);

/** Prints every topic with its record type and QoS (Markdown with `markdown`). */
int Topics(const std::string& qos_file, bool markdown);

/** Directory of the running groundcell binary (service binaries live beside it). */
std::string BinDir();

}  // namespace groundcell::cli
