// groundcell: the command line of the mesh (up, down, status, echo, topics).
#include <CLI/CLI.hpp>

#include <stdlib.h>

#include <cstdio>

#include "commands.hpp"
#include "groundcell/error.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/run_paths.hpp"
#include "receipt.hpp"

namespace {

using groundcell::cli::MeshLocation;

/** `--pki`, `--insecure`; `makes`: the command makes the PKI when it is not there (up, run). */
void AddSecurity(CLI::App* cmd, std::string& pki_dir_opt, bool& insecure_opt, bool makes = false) {
  CLI::Option* pki = cmd->add_option(
      "--pki", pki_dir_opt,
      makes ? "DDS Security: the cell's PKI, made or completed here (default .groundcell/pki/CELL)"
            : "DDS Security: the cell's PKI (default: the mesh's, else .groundcell/pki/CELL)");
  if (!makes) pki->check(CLI::ExistingDirectory);
  cmd->add_flag("--insecure", insecure_opt, "plain DDS, no authentication or encryption: for debugging only");
}

void AddLocation(CLI::App* cmd, MeshLocation& where, int& domain_opt, std::string& run_dir_opt) {
  cmd->add_option("--domain", domain_opt, "DDS domain ID (default GROUNDCELL_DOMAIN or 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--run-dir", run_dir_opt, "run directory (default GROUNDCELL_RUN_DIR or /tmp/groundcell-UID/domain-N)");
  (void)where;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"groundcell: typed, evidence-linked task proposals from instructions and scene evidence"};
  app.require_subcommand(1);
  int domain = -1;
  std::string run_dir;
  std::string pki_dir;
  bool insecure = false;
  std::string qos = groundcell::DefaultQosFile();

  groundcell::cli::UpOptions up;
  up.manifest = groundcell::SourceRoot() + "/deploy/cell.yaml";
  CLI::App* up_cmd = app.add_subcommand("up", "start the mesh: one supervised process per service of the manifest");
  AddSecurity(up_cmd, pki_dir, insecure, true);
  AddLocation(up_cmd, up.where, domain, run_dir);
  up_cmd->add_option("--manifest", up.manifest, "deployment manifest")->capture_default_str();
  up_cmd->add_option("--cell", up.cell, "cell file passed to every service");
  up_cmd->add_option("--qos", qos, "Fast DDS QoS profile file")->capture_default_str();
  up_cmd->add_option("--frame-root", up.frame_roots,
                     "a directory perception may read recordings from (besides the cell's frame_roots and the run dir)");
  up_cmd->add_option("--services", up.services, "run only these services of the manifest: this host's share (docs/hosts.md)")
      ->delimiter(',');
  up_cmd->add_option("--timeout", up.timeout_s, "seconds to wait for every heartbeat")->check(CLI::Range(1.0, 600.0));

  groundcell::cli::DownOptions down;
  CLI::App* down_cmd = app.add_subcommand("down", "stop the mesh and clean up");
  AddLocation(down_cmd, down.where, domain, run_dir);
  down_cmd->add_option("--timeout", down.timeout_s, "seconds to wait for a clean stop")->check(CLI::Range(1.0, 600.0));

  groundcell::cli::StatusOptions status;
  CLI::App* status_cmd = app.add_subcommand("status", "each service with PID, uptime, heartbeat age and restarts");
  AddLocation(status_cmd, status.where, domain, run_dir);
  status_cmd->add_flag("--json", status.json, "print JSON");

  groundcell::cli::EchoOptions echo;
  CLI::App* echo_cmd = app.add_subcommand("echo", "print the records of a topic as JSON lines, field by field");
  AddSecurity(echo_cmd, pki_dir, insecure);
  groundcell::cli::EchoFileOptions echo_file;
  echo_cmd->add_option("topic", echo.topic, "a topic of the running mesh (e.g. gc/heartbeat), or an MCAP recording (FILE.mcap)")
      ->required();
  echo_cmd->add_option("--topic", echo_file.topics, "of a recording, only this topic (repeatable)");
  echo_cmd->add_flag("--summary", echo_file.summary, "of a recording: records and bytes per topic, against JSON lines");
  echo_cmd->add_flag("--unfinished", echo_file.unfinished,
                     "of a recording its recorder never closed (killed): its whole records, saying so");
  echo_cmd->add_option("--domain", domain, "DDS domain ID")->check(CLI::Range(0, 232));
  echo_cmd->add_option("--count", echo.count, "stop after N records")->check(CLI::Range(1, 100000000));
  echo_cmd->add_option("--timeout", echo.timeout_s, "stop after S seconds")->check(CLI::Range(0.01, 86400.0));
  echo_cmd->add_flag("--canonical", echo.canonical, "leave wall-clock fields out (as hashed)");
  echo_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::RecordOptions record;
  CLI::App* record_cmd = app.add_subcommand("record", "record topics of the running mesh into an MCAP file");
  AddSecurity(record_cmd, pki_dir, insecure);
  record_cmd->add_option("topics", record.topics, "topic names, e.g. gc/intent gc/verdict");
  record_cmd->add_flag("--all", record.all, "every topic of the mesh");
  record_cmd->add_option("-o,--out", record.out, "the recording, FILE.mcap (written beside as FILE.mcap.partial until closed)")
      ->required();
  record_cmd->add_option("--domain", domain, "DDS domain ID")->check(CLI::Range(0, 232));
  record_cmd->add_option("--duration", record.duration_s, "stop after S seconds")->check(CLI::Range(0.01, 86400.0));
  record_cmd->add_option("--count", record.count, "stop after N records")->check(CLI::Range(1, 100000000));
  record_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::DiscoveryOptions discovery;
  CLI::App* discovery_cmd =
      app.add_subcommand("discovery", "print what DDS discovery sees (participants, readers, writers) as JSON lines");
  AddSecurity(discovery_cmd, pki_dir, insecure);
  discovery_cmd->add_option("--domain", domain, "DDS domain ID")->check(CLI::Range(0, 232));
  discovery_cmd->add_option("--timeout", discovery.timeout_s, "stop after S seconds")->check(CLI::Range(0.01, 86400.0));
  discovery_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::SayOptions say;
  CLI::App* say_cmd = app.add_subcommand("say", "say an instruction to the running mesh and print the outcome record");
  AddSecurity(say_cmd, pki_dir, insecure);
  say_cmd->add_option("text", say.text, "the instruction (or, with --answer, the reply); - reads it from stdin")
      ->required();
  AddLocation(say_cmd, say.where, domain, run_dir);
  say_cmd->add_option("--speaker", say.speaker, "who says it")->capture_default_str();
  say_cmd->add_option("--as", say.identity,
                      "the PKI identity that says it (secure mesh): the cell's speaker_identities must let it speak as --speaker")
      ->capture_default_str();
  say_cmd->add_option("--scene", say.scene, "scene directory the instruction refers to");
  say_cmd->add_option("--dialogue", say.dialogue, "dialogue ID (default: a new dialogue)");
  say_cmd->add_flag("--answer", say.answer, "reply to the open question of --dialogue");
  say_cmd->add_option("--timeout", say.timeout_s, "seconds to wait for the outcome")->check(CLI::Range(0.1, 600.0));
  say_cmd->add_flag("--wait-approval", say.wait_approval,
                    "at a projection, wait for a console's decision (up to the cell's approval timeout)");
  say_cmd->add_flag("--live", say.live,
                    "with --wait-approval: observe the scene again every 0.3 s while the person decides, as a live camera");
  say_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::FaultOptions fault;
  CLI::App* fault_cmd = app.add_subcommand("fault", "inject a fault into a service of the running mesh");
  fault_cmd->add_option("kind", fault.kind, "kill (SIGKILL), stop (SIGSTOP for --for), delay (inputs by --ms), clear")
      ->required()
      ->check(CLI::IsMember({"kill", "stop", "delay", "clear"}));
  fault_cmd->add_option("service", fault.service, "the service (as `groundcell status` names it)")->required();
  AddLocation(fault_cmd, fault.where, domain, run_dir);
  fault_cmd->add_option("--for", fault.for_s, "stop: seconds stopped")->check(CLI::Range(0.01, 600.0));
  fault_cmd->add_option("--ms", fault.delay_ms, "delay: milliseconds each input is held")->check(CLI::Range(1, 60000));

  groundcell::cli::RunOptions run;
  run.manifest = up.manifest;
  CLI::App* run_cmd = app.add_subcommand("run", "start the mesh, replay a suite, write report.md and report.json");
  AddSecurity(run_cmd, pki_dir, insecure, true);
  run_cmd->add_option("suite", run.suite, "suite file")->required();
  AddLocation(run_cmd, run.where, domain, run_dir);
  run_cmd->add_option("--out", run.out_dir, "report directory (default: out/<suite name>)");
  run_cmd->add_option("--manifest", run.manifest, "deployment manifest")->capture_default_str();
  run_cmd->add_option("--cell", run.cell, "cell file");
  run_cmd->add_option("--services", run.services,
                      "start only these services of the manifest (or none); the others run on other hosts (docs/hosts.md)")
      ->delimiter(',');
  run_cmd->add_option("--case-timeout", run.case_timeout_s, "seconds to wait for each outcome")
      ->check(CLI::Range(0.1, 600.0));
  run_cmd->add_option("--approver", run.approver, "who the scripted console decides approval requests as")
      ->capture_default_str();
  run_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::ReplayOptions replay;
  replay.manifest = up.manifest;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay", "play a run's recording into a fresh mesh and compare every dialogue's replay hash with the recorded one");
  AddSecurity(replay_cmd, pki_dir, insecure, true);
  replay_cmd->add_option("file", replay.file, "the run's recording, OUT/run/ledger.mcap")->required()->check(CLI::ExistingFile);
  AddLocation(replay_cmd, replay.where, domain, run_dir);
  replay_cmd->add_option("--manifest", replay.manifest, "deployment manifest")->capture_default_str();
  replay_cmd->add_option("--cell", replay.cell, "cell file");
  replay_cmd->add_option("--approver", replay.approver, "who the scripted console decides as")->capture_default_str();
  replay_cmd->add_option("--case-timeout", replay.case_timeout_s, "seconds to wait for each outcome")->check(CLI::Range(0.1, 600.0));
  replay_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::VerifyOptions verify;
  CLI::App* verify_cmd = app.add_subcommand(
      "verify", "the restore test of a run's grounding_receipt.json: the version tuple, then a rerun and its hashes");
  verify_cmd->add_option("receipt", verify.receipt, "OUT/grounding_receipt.json")->required();
  verify_cmd->add_option("--out", verify.out_dir, "where the rerun writes (default: OUT/verify)");
  verify_cmd->add_option("--domain", domain, "DDS domain ID of the rerun")->check(CLI::Range(0, 232));
  verify_cmd->add_flag("--tuple-only", verify.tuple_only, "compare the version tuple, do not rerun");

  groundcell::cli::RenderOptions render;
  CLI::App* render_cmd =
      app.add_subcommand("render", "render a synthetic scene's frames and frames.yaml from its truth");
  render_cmd->add_option("scene", render.scene_dir, "scene directory (with scene.yaml)")->required();
  render_cmd->add_option("--out", render.out_dir, "output directory (default: SCENE/render)");

  groundcell::cli::PerceiveOptions perceive;
  CLI::App* perceive_cmd =
      app.add_subcommand("perceive", "run perception on a scene's frames; write snapshots, overlays and scores");
  perceive_cmd->add_option("scene", perceive.scene_dir, "scene directory (with scene.yaml)")->required();
  perceive_cmd->add_option("--out", perceive.out_dir, "output directory (default: SCENE/perceive)");

  groundcell::cli::EvaluateCloudsOptions evaluate;
  CLI::App* evaluate_cmd = app.add_subcommand(
      "evaluate-clouds", "score perception against labelled clouds (instances, box centres, plane, colour, time)");
  evaluate_cmd->add_option("dir", evaluate.dir, "directory of labelled organised .pcd clouds")->required();
  evaluate_cmd->add_option("--labels", evaluate.labels_file, "what each cloud shows: kind, colour per object (YAML)");
  evaluate_cmd->add_option("--out", evaluate.out_dir, "write evaluation.md, scores.json and overlays here");
  evaluate_cmd->add_option("--segmentation", evaluate.segmentation, "lccp or euclidean (to compare them)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lccp", "euclidean"}));

  groundcell::cli::ConsoleOptions console;
  CLI::App* console_cmd = app.add_subcommand("console", "serve the web approval console (localhost by default)");
  AddSecurity(console_cmd, pki_dir, insecure);
  AddLocation(console_cmd, console.where, domain, run_dir);
  console_cmd->add_option("--port", console.port, "TCP port (0: any free one)")->capture_default_str()->check(CLI::Range(0, 65535));
  console_cmd->add_option("--bind", console.bind, "address to listen on")->capture_default_str();
  console_cmd->add_option("--cell", console.cell, "cell file (default: the running mesh's)");
  console_cmd->add_option("--name", console.name, "this console's name in its decisions (default web-PORT)")
      ->check([](const std::string& s) { return s.empty() || s.size() > 32 ? "1 to 32 characters" : ""; });
  console_cmd->add_option("--for", console.run_for_s, "stop after S seconds")->check(CLI::Range(0.1, 86400.0));
  console_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  groundcell::cli::TokenOptions token;
  CLI::App* token_cmd = app.add_subcommand("token", "make a new web-console sign-in token for an approver");
  token_cmd->add_option("name", token.name, "one of the cell's approvers")->required();
  AddLocation(token_cmd, token.where, domain, run_dir);
  token_cmd->add_option("--cell", token.cell, "cell file (default: the running mesh's)");

  groundcell::cli::PkiOptions pki;
  pki.manifest = up.manifest;
  CLI::App* pki_cmd = app.add_subcommand("pki", "the cell's DDS Security keys: init, regen NAME, revoke NAME, list");
  pki_cmd->add_option("action", pki.action, "init | regen | revoke | list")
      ->required()
      ->check(CLI::IsMember({"init", "regen", "revoke", "list"}));
  pki_cmd->add_option("name", pki.name, "regen, revoke: the identity (a service, console-APPROVER or cli)");
  pki_cmd->add_option("--dir", pki.dir, "where the keys are (default .groundcell/pki/CELL in the source tree)");
  pki_cmd->add_option("--cell", pki.cell, "cell file");
  pki_cmd->add_option("--manifest", pki.manifest, "deployment manifest (its services get identities)")->capture_default_str();

  bool markdown = false;
  CLI::App* topics_cmd = app.add_subcommand("topics", "list every topic with its record type and QoS");
  topics_cmd->add_flag("--markdown", markdown, "print the table of docs/qos.md");
  topics_cmd->add_option("--qos", qos, "Fast DDS QoS profile file");

  if (argc >= 2 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      found = found || sub->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    if (!found) {
      std::fprintf(stderr, "groundcell: unknown command '%s' (commands: %s)\n", argv[1], known.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  MeshLocation where;
  try {
    where.domain = domain >= 0 ? domain : groundcell::DefaultDomain();
    where.run_dir = run_dir.empty() ? groundcell::DefaultRunDir(where.domain) : run_dir;
    where.pki_dir = pki_dir;
    where.insecure = insecure;
    if (where.insecure && !where.pki_dir.empty()) throw groundcell::Error("--insecure and --pki: choose one");
  } catch (const groundcell::Error& e) {
    std::fprintf(stderr, "groundcell: %s\n", e.what());
    return 2;
  }
  // a command's own errors are its to report; one that escapes (a missing identity's key, a
  // participant DDS refuses) is still a message and exit 2, never an abort
  auto dispatch = [&]() -> int {
  if (*up_cmd) {
    up.where = where;
    up.qos_file = qos;
    up.pki_dir = where.pki_dir;
    up.insecure = where.insecure;
    return groundcell::cli::Up(up);
  }
  if (*down_cmd) {
    down.where = where;
    return groundcell::cli::Down(down);
  }
  if (*status_cmd) {
    status.where = where;
    return groundcell::cli::Status(status);
  }
  if (*echo_cmd && (echo.topic.size() > 5 && echo.topic.substr(echo.topic.size() - 5) == ".mcap")) {
    echo_file.file = echo.topic;
    echo_file.count = echo.count;
    echo_file.canonical = echo.canonical;
    return groundcell::cli::EchoFile(echo_file);
  }
  if (*echo_cmd && (!echo_file.topics.empty() || echo_file.summary || echo_file.unfinished)) {
    std::fprintf(stderr, "groundcell echo: --topic, --summary and --unfinished are for a recording (FILE.mcap)\n");
    return 2;
  }
  if (*replay_cmd) {
    replay.where = where;
    if (run_dir.empty()) {  // a fresh mesh of its own, never a running mesh's directory
      char tmpl[] = "/tmp/gc-replay-XXXXXX";
      if (::mkdtemp(tmpl) == nullptr) throw groundcell::Error("cannot make a run directory in /tmp");
      replay.where.run_dir = std::string(tmpl) + "/run";
    }
    replay.qos_file = qos;
    return groundcell::cli::Replay(replay);
  }
  if (*verify_cmd) {
    verify.domain = domain;
    return groundcell::cli::Verify(verify);
  }
  if (*record_cmd) {
    record.domain = where.domain;
    record.qos_file = qos;
    record.security = groundcell::cli::ClientIdentity(where, "cli");
    return groundcell::cli::Record(record);
  }
  if (*echo_cmd) {
    echo.domain = where.domain;
    echo.qos_file = qos;
    echo.security = groundcell::cli::ClientIdentity(where, "cli");
    return groundcell::cli::Echo(echo);
  }
  if (*discovery_cmd) {
    discovery.domain = where.domain;
    discovery.qos_file = qos;
    discovery.security = groundcell::cli::ClientIdentity(where, "cli");
    return groundcell::cli::Discovery(discovery);
  }
  if (*say_cmd) {
    say.where = where;
    say.qos_file = qos;
    return groundcell::cli::Say(say);
  }
  if (*fault_cmd) {
    fault.where = where;
    if (fault.kind == "delay" && fault.delay_ms == 0) {
      std::fprintf(stderr, "groundcell fault: delay needs --ms\n");
      return 2;
    }
    return groundcell::cli::Fault(fault);
  }
  if (*run_cmd) {
    run.where = where;
    run.qos_file = qos;
    return groundcell::cli::Run(run);
  }
  if (*render_cmd) return groundcell::cli::Render(render);
  if (*perceive_cmd) return groundcell::cli::Perceive(perceive);
  if (*evaluate_cmd) return groundcell::cli::EvaluateClouds(evaluate);
  if (*console_cmd) {
    console.where = where;
    console.qos_file = qos;
    return groundcell::cli::Console(console);
  }
  if (*token_cmd) {
    token.where = where;
    return groundcell::cli::Token(token);
  }
  if (*pki_cmd) return groundcell::cli::Pki(pki);
  if (*topics_cmd) return groundcell::cli::Topics(qos, markdown);
  return 2;
  };
  try {
    return dispatch();
  } catch (const groundcell::Error& e) {
    std::fprintf(stderr, "groundcell: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {  // a library's own (filesystem, OpenCV, allocation): still a message
    std::fprintf(stderr, "groundcell: %s\n", e.what());
    return 1;
  }
}
