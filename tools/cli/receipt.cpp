#include "receipt.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/run_paths.hpp"
#include "lexicon.hpp"
#include "manifest.hpp"
#include "skill_library.hpp"
#include "task_config.hpp"

namespace groundcell::cli {

namespace fs = std::filesystem;

namespace {

std::string FileSha(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return Sha256Hex(s.str());
}

std::string Canonical(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).string() : c.string();
}

/** `p` relative to `base` when it lies under it; nullopt otherwise. */
std::optional<std::string> Under(const std::string& p, const std::string& base) {
  const std::string c = Canonical(p), b = Canonical(base);
  if (c.size() > b.size() && c.compare(0, b.size(), b) == 0 && c[b.size()] == '/') return c.substr(b.size() + 1);
  return std::nullopt;
}

std::string Encode(const std::string& p, const std::string& out_dir) {
  if (auto r = Under(p, SourceRoot())) return "root:" + *r;
  if (auto r = Under(p, out_dir)) return "out:" + *r;
  return Canonical(p);
}

std::string Decode(const std::string& p, const std::string& out_dir) {
  if (p.rfind("root:", 0) == 0) return SourceRoot() + "/" + p.substr(5);
  if (p.rfind("out:", 0) == 0) return out_dir + "/" + p.substr(4);
  return p;
}

/** Every regular file under `dir`, sorted, leaving out `skip` subdirectories (generated output). */
std::vector<std::string> FilesUnder(const std::string& dir, const std::set<std::string>& skip = {}) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory() && skip.count(it->path().filename().string()) != 0) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string SelfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace

std::vector<TupleElement> BuildTuple(const RunInputs& in, const std::string& out_dir) {
  std::vector<TupleElement> t;
  auto add = [&](const std::string& kind, const std::string& name, const std::string& path, const std::string& version = "") {
    t.push_back({kind, name, Encode(path, out_dir), FileSha(path), version});
  };
  add("suite", fs::path(in.suite).filename().string(), in.suite);
  for (const std::string& dir : in.scene_dirs) {
    const std::string scene = fs::path(Canonical(dir)).filename().string();
    for (const std::string& f : FilesUnder(dir, {"render", "perceive"})) {
      add("scene", scene + "/" + fs::relative(f, dir).string(), f);
    }
  }
  for (const std::string& f : in.frame_files) {
    if (auto rel = Under(f, out_dir)) add("frame", *rel, f);  // a real recording's frames are scene files
  }
  add("cell", fs::path(in.cell).filename().string(), in.cell);
  for (const std::string& f : FilesUnder(SourceRoot() + "/cells")) {
    if (Canonical(f) != Canonical(in.cell)) add("cell", fs::relative(f, SourceRoot() + "/cells").string(), f);
  }
  for (const std::string& f : FilesUnder(DefaultAssetDir())) add("asset", fs::relative(f, DefaultAssetDir()).string(), f);
  const skills::SkillLibrary lib = skills::LoadSkillLibrary(skills::DefaultSkillDir());
  for (const skills::Skill& s : lib.skills) add("skill", s.name, s.file, s.version);
  add("task", fs::path(skills::DefaultTaskFile()).filename().string(), skills::DefaultTaskFile());
  add("lexicon", fs::path(lexicon::DefaultLexiconFile()).filename().string(), lexicon::DefaultLexiconFile());
  const std::string qos = in.qos_file.empty() ? DefaultQosFile() : in.qos_file;
  add("qos", fs::path(qos).filename().string(), qos);
  for (const std::string& f : FilesUnder(SourceRoot() + "/qos")) {
    if (fs::path(f).extension() == ".xml" && f.find("/fastdds/") == std::string::npos) add("qos", fs::path(f).filename().string(), f);
  }
  add("manifest", fs::path(in.manifest).filename().string(), in.manifest);
  const std::string self = SelfExe();
  add("binary", "groundcell", self);
  const launcher::Manifest m = launcher::LoadManifest(in.manifest);
  std::set<std::string> execs;
  for (const launcher::ServiceSpec& s : m.services) execs.insert(s.exec);
  for (const std::string& e : execs) {
    const std::string path = e.find('/') != std::string::npos ? e : (fs::path(self).parent_path() / e).string();
    add("binary", fs::path(e).filename().string(), path);
  }
  return t;
}

namespace {

nlohmann::ordered_json TupleJson(const std::vector<TupleElement>& t) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const TupleElement& e : t) {
    nlohmann::ordered_json j;
    j["kind"] = e.kind;
    j["name"] = e.name;
    if (!e.version.empty()) j["version"] = e.version;
    j["path"] = e.path;
    j["sha256"] = e.sha256.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(e.sha256);
    a.push_back(j);
  }
  return a;
}

std::vector<TupleElement> TupleFrom(const nlohmann::json& a, const std::string& where) {
  std::vector<TupleElement> t;
  if (!a.is_array()) throw Error(where + ": 'tuple' is not an array");
  for (const auto& j : a) {
    if (!j.is_object() || !j.contains("kind") || !j.contains("name") || !j.contains("path") || !j.contains("sha256")) {
      throw Error(where + ": a tuple element without kind, name, path and sha256");
    }
    t.push_back({j.at("kind").get<std::string>(), j.at("name").get<std::string>(), j.at("path").get<std::string>(),
                 j.at("sha256").is_null() ? "" : j.at("sha256").get<std::string>(), j.value("version", "")});
  }
  return t;
}

}  // namespace

void WriteReceipt(const RunInputs& in, const Suite& suite, const std::vector<CaseResult>& results,
                  const std::string& suite_replay_hash, Stage deployed, const std::string& out_dir) {
  nlohmann::ordered_json r;
  r["format"] = kReceiptFormat;
  r["suite"] = suite.name;
  // the stage of evidence: recorded scenes replayed through the gates; with execution deployed and
  // a case executed, the execution simulated (the controller stub). Never shadow or bounded-real.
  bool executed = false;
  for (const CaseResult& cr : results) {
    for (const Observed& rec : cr.records) executed = executed || rec.topic == "gc/executed";
  }
  r["stage_of_evidence"] = executed ? "simulation" : "replay";
  nlohmann::ordered_json run;
  run["suite"] = Encode(in.suite, out_dir);
  run["cell"] = Encode(in.cell, out_dir);
  run["manifest"] = Encode(in.manifest, out_dir);
  run["qos"] = in.qos_file.empty() ? "" : Encode(in.qos_file, out_dir);
  run["services"] = in.services;
  run["insecure"] = in.insecure;
  run["approver"] = in.approver;
  run["case_timeout_s"] = in.case_timeout_s;
  r["run"] = run;
  const std::vector<TupleElement> tuple = BuildTuple(in, out_dir);
  r["tuple"] = TupleJson(tuple);
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  nlohmann::ordered_json not_exercised = nlohmann::ordered_json::array();
  for (const CaseResult& cr : results) {
    nlohmann::ordered_json c;
    c["id"] = cr.c->id;
    c["status"] = cr.status;
    c["replay_hash"] = cr.replay;
    c["contract_sha256"] = cr.contract;
    cases.push_back(c);
    if (cr.status == "incomplete") {
      std::string why;
      for (const std::string& w : cr.why) why += (why.empty() ? "" : "; ") + w;
      not_exercised.push_back("case " + cr.c->id + ": " + why);
    }
    if (cr.scene == nullptr) not_exercised.push_back("case " + cr.c->id + ": no scene, judged up to the schema gate");
  }
  for (Stage s : {STAGE_APPROVAL, STAGE_CONTROLLER, STAGE_EVALUATOR}) {
    if (deployed < s) not_exercised.push_back("stage " + std::string(idl::ToString(s)) + ": not deployed");
  }
  r["cases"] = cases;
  r["suite_replay_hash"] = suite_replay_hash;
  r["not_exercised"] = not_exercised;
  r["not_measured"] = {
      "shadow and bounded-real evidence: this product produces replay and simulation only",
      "execution on hardware: the controller is a simulation stub; no robot command exists",
      "perception against truth for recordings without truth (real clouds: see docs/perception-eval.md)"};
  nlohmann::ordered_json missing = nlohmann::ordered_json::array();
  for (const TupleElement& e : tuple) {
    if (e.sha256.empty()) missing.push_back(e.kind + " " + e.name + " (" + e.path + "): not readable when the run ended");
  }
  r["missing"] = missing;
  WriteFileAtomic(out_dir + "/" + kReceiptFile, r.dump(2) + "\n");
}

int Verify(const VerifyOptions& o) {
  nlohmann::json r;
  try {
    std::ifstream in(o.receipt);
    if (!in) throw Error(o.receipt + ": cannot read the receipt");
    r = nlohmann::json::parse(in, nullptr, false);
    if (r.is_discarded()) throw Error(o.receipt + ": not JSON");
    if (r.value("format", "") != kReceiptFormat) {
      throw Error(o.receipt + ": not a " + std::string(kReceiptFormat) + " receipt (format '" + r.value("format", "") + "')");
    }
    for (const char* key : {"run", "tuple", "cases", "suite_replay_hash"}) {
      if (!r.contains(key)) throw Error(o.receipt + ": no '" + key + "'");
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell verify: %s\n", e.what());
    return 2;
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "groundcell verify: %s: %s\n", o.receipt.c_str(), e.what());
    return 2;
  }
  const std::string receipt_dir = fs::path(Canonical(o.receipt)).parent_path().string();
  RunInputs in;
  std::vector<TupleElement> recorded;
  std::vector<TupleElement> now;
  try {
    const auto& run = r.at("run");
    in.suite = Decode(run.at("suite"), receipt_dir);
    in.cell = Decode(run.at("cell"), receipt_dir);
    in.manifest = Decode(run.at("manifest"), receipt_dir);
    in.qos_file = run.at("qos").get<std::string>().empty() ? "" : Decode(run.at("qos"), receipt_dir);
    in.services = run.at("services").get<std::vector<std::string>>();
    in.insecure = run.at("insecure");
    in.approver = run.at("approver");
    in.case_timeout_s = run.at("case_timeout_s");
    recorded = TupleFrom(r.at("tuple"), o.receipt);
    // the scenes and frames the run had: from the tuple itself
    std::set<std::string> dirs;
    for (const TupleElement& e : recorded) {
      if (e.kind == "scene") {
        const std::string file = Decode(e.path, receipt_dir);
        const std::string rel = e.name.substr(e.name.find('/') + 1);
        dirs.insert(file.substr(0, file.size() - rel.size() - 1));
      }
      if (e.kind == "frame") in.frame_files.push_back(Decode(e.path, receipt_dir));
    }
    in.scene_dirs.assign(dirs.begin(), dirs.end());
    now = BuildTuple(in, receipt_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "groundcell verify: %s: %s\n", o.receipt.c_str(), e.what());
    return 2;
  }
  // element by element: kind and name identify one
  std::map<std::pair<std::string, std::string>, const TupleElement*> then_by, now_by;
  for (const TupleElement& e : recorded) then_by[{e.kind, e.name}] = &e;
  for (const TupleElement& e : now) now_by[{e.kind, e.name}] = &e;
  int incompatible = 0;
  auto say = [&](const std::string& line) {
    std::printf("incompatible: %s\n", line.c_str());
    ++incompatible;
  };
  for (const auto& [key, e] : then_by) {
    const std::string what = e->kind + " " + e->name + " (" + e->path + ")";
    auto it = now_by.find(key);
    if (it == now_by.end() || it->second->sha256.empty()) {
      say(what + ": in the run, not in the tree now");
    } else if (it->second->version != e->version) {
      say(what + ": version " + e->version + " in the run, " + it->second->version + " now");
    } else if (it->second->sha256 != e->sha256) {
      say(what + ": SHA-256 " + e->sha256.substr(0, 16) + " in the run, " + it->second->sha256.substr(0, 16) + " now");
    }
  }
  for (const auto& [key, e] : now_by) {
    if (then_by.count(key) == 0) say(e->kind + " " + e->name + " (" + e->path + "): in the tree now, not in the run");
  }
  if (incompatible != 0) {
    std::printf("groundcell verify: %d element%s of the version tuple differ%s: the run cannot be restored from this tree\n",
                incompatible, incompatible == 1 ? "" : "s", incompatible == 1 ? "s" : "");
    return 3;
  }
  std::printf("version tuple: %zu elements, every one as in the run\n", recorded.size());
  if (o.tuple_only) return 0;

  // the rerun, into a fresh directory, with the run's own options
  const std::string out = o.out_dir.empty() ? receipt_dir + "/verify" : o.out_dir;
  std::error_code ec;
  fs::remove_all(out, ec);
  std::vector<std::string> args = {SelfExe(), "run", in.suite, "--out", out, "--cell", in.cell, "--manifest", in.manifest,
                                   "--approver", in.approver, "--case-timeout", std::to_string(in.case_timeout_s)};
  if (!in.qos_file.empty()) args.insert(args.end(), {"--qos", in.qos_file});
  if (!in.services.empty()) {
    std::string s;
    for (const std::string& x : in.services) s += (s.empty() ? "" : ",") + x;
    args.insert(args.end(), {"--services", s});
  }
  if (in.insecure) args.push_back("--insecure");
  if (o.domain >= 0) args.insert(args.end(), {"--domain", std::to_string(o.domain)});
  std::string line;
  for (const std::string& a : args) line += (line.empty() ? "" : " ") + a;
  std::printf("rerun: %s\n", line.c_str());
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  nlohmann::json again;
  {
    std::ifstream rin(out + "/" + kReceiptFile);
    again = nlohmann::json::parse(rin, nullptr, false);
  }
  if (again.is_discarded() || !again.contains("cases")) {
    std::printf("groundcell verify: the rerun wrote no receipt (exit status %d); see %s\n", WEXITSTATUS(status), out.c_str());
    return 1;
  }
  std::map<std::string, std::string> hash_now;
  for (const auto& c : again.at("cases")) hash_now[c.at("id")] = c.at("replay_hash");
  int differ = 0;
  for (const auto& c : r.at("cases")) {
    const std::string id = c.at("id");
    const std::string then = c.at("replay_hash");
    const auto it = hash_now.find(id);
    if (it == hash_now.end()) {
      std::printf("differs: case %s: not in the rerun\n", id.c_str());
      ++differ;
    } else if (it->second != then) {
      std::printf("differs: case %s: replay hash %s in the run, %s in the rerun\n", id.c_str(), then.substr(0, 16).c_str(),
                  it->second.substr(0, 16).c_str());
      ++differ;
    }
  }
  const std::string suite_then = r.at("suite_replay_hash"), suite_now = again.value("suite_replay_hash", "");
  std::printf("suite replay hash: %s in the run, %s in the rerun\n", suite_then.substr(0, 16).c_str(), suite_now.substr(0, 16).c_str());
  if (differ != 0 || suite_then != suite_now) {
    std::printf("groundcell verify: %d of %zu cases give another replay hash\n", differ, r.at("cases").size());
    return 1;
  }
  std::printf("groundcell verify: restored: every one of %zu cases gives its replay hash again\n", r.at("cases").size());
  return 0;
}

}  // namespace groundcell::cli
