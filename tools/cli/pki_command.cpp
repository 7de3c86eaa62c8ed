// `groundcell pki init | regen NAME | revoke NAME | list`: the cell's DDS Security PKI
// (tools/pki, docs/security.md).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "commands.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "groundcell/qos.hpp"
#include "manifest.hpp"
#include "pki_core.hpp"

namespace groundcell::cli {

std::string DefaultPkiDir(const std::string& cell_id) { return SourceRoot() + "/.groundcell/pki/" + cell_id; }

namespace {

/** The identities the cell lets speak (speaker_identities). */
std::vector<std::string> SpeakingIdentities(const CellConfig& cell) {
  std::vector<std::string> out;
  for (const auto& [identity, speakers] : cell.speaker_identities) out.push_back(identity);
  return out;
}

std::string EnsurePkiIn(const std::string& dir, const CellConfig& cell, const std::vector<std::string>& services,
                        const std::vector<std::string>& consoles) {
  pki::PkiOptions p;
  p.dir = std::filesystem::absolute(dir).lexically_normal().string();
  p.cell_id = cell.VersionString();
  std::vector<std::string> approvers = cell.approvers;
  for (const auto& c : consoles) {
    if (std::find(approvers.begin(), approvers.end(), c) == approvers.end()) approvers.push_back(c);
  }
  const std::vector<pki::IdentitySpec> specs = pki::MeshIdentities(services, approvers, SpeakingIdentities(cell));
  // meshes started at once (parallel tests, two `run`s) make or complete the PKI one at a time
  std::filesystem::create_directories(p.dir);
  const std::string lock_file = p.dir + "/.lock";
  const int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) throw Error(lock_file + ": cannot lock: " + std::strerror(errno));
  struct Unlock {
    int fd;
    ~Unlock() { ::close(fd); }
  } unlock{fd};
  std::string said;
  if (!std::filesystem::exists(p.dir + "/ca.key")) {
    const auto ids = pki::Init(p, specs);
    return "made the cell's PKI in " + p.dir + ": a CA and " + std::to_string(ids.size()) + " identities";
  }
  const std::vector<std::string> revoked = pki::Revoked(p.dir);
  // the evaluator last: a new identity must not sort below it (its subject is re-chosen then)
  std::vector<const pki::IdentitySpec*> order;
  for (const auto& s : specs) order.push_back(&s);
  std::stable_partition(order.begin(), order.end(), [](const pki::IdentitySpec* s) { return s->name != "evaluator"; });
  for (const pki::IdentitySpec* s : order) {
    if (pki::Grants(p, *s)) continue;
    if (std::find(revoked.begin(), revoked.end(), s->name) != revoked.end()) {
      throw Error(p.dir + ": identity '" + s->name + "' was revoked; issue it a new one with `groundcell pki regen " +
                  s->name + "`");
    }
    pki::Regenerate(p, *s);
    said += (said.empty() ? "issued in " + p.dir + ": " : ", ") + s->name;
  }
  return said;
}

}  // namespace

std::string EnsurePki(const std::string& dir, const CellConfig& cell, const std::vector<std::string>& services,
                      const std::vector<std::string>& consoles) {
  try {
    return EnsurePkiIn(dir, cell, services, consoles);
  } catch (const std::filesystem::filesystem_error& e) {
    throw Error("--pki " + dir + ": " + e.what());  // not a directory, not writable, ...
  }
}

int Pki(const PkiOptions& o) {
  CellConfig cell;
  launcher::Manifest manifest;
  try {
    cell = LoadCell(o.cell.empty() ? DefaultCellFile() : o.cell);
    manifest = launcher::LoadManifest(o.manifest);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell pki: %s\n", e.what());
    return 2;
  }
  pki::PkiOptions p;
  p.dir = o.dir.empty() ? DefaultPkiDir(cell.id) : o.dir;
  p.cell_id = cell.VersionString();
  std::vector<std::string> services;
  for (const auto& s : manifest.services) services.push_back(s.name);
  const std::vector<pki::IdentitySpec> specs = pki::MeshIdentities(services, cell.approvers, SpeakingIdentities(cell));
  try {
    if (o.action == "init") {
      const auto ids = pki::Init(p, specs);
      std::printf("groundcell pki: a CA and %zu identities in %s\n", ids.size(), p.dir.c_str());
      for (const auto& id : ids) std::printf("  %-22s %s\n", id.name.c_str(), id.subject.c_str());
      return 0;
    }
    if (o.action == "list") {
      for (const auto& id : pki::List(p.dir)) {
        const std::string why = pki::CheckIdentity(id.certificate, p.dir);
        std::printf("%-22s %-8s %s  %s\n", id.name.c_str(), id.role.c_str(), id.subject.c_str(),
                    why.empty() ? "valid" : why.c_str());
      }
      return 0;
    }
    if (o.name.empty()) {
      std::fprintf(stderr, "groundcell pki %s: name the identity\n", o.action.c_str());
      return 2;
    }
    if (o.action == "revoke") {
      pki::Revoke(p, o.name);
      std::printf("groundcell pki: revoked %s (its serial is on %s/crl.pem)\n", o.name.c_str(), p.dir.c_str());
      return 0;
    }
    for (const auto& s : specs) {
      if (s.name != o.name) continue;
      const pki::Identity id = pki::Regenerate(p, s);
      std::printf("groundcell pki: a new identity for %s (%s); the old certificate is revoked\n", id.name.c_str(),
                  id.subject.c_str());
      return 0;
    }
    std::string names;
    for (const auto& s : specs) names += (names.empty() ? "" : ", ") + s.name;
    std::fprintf(stderr, "groundcell pki regen: no identity '%s' in this mesh (%s)\n", o.name.c_str(), names.c_str());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell pki %s: %s\n", o.action.c_str(), e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "groundcell pki %s: %s\n", o.action.c_str(), e.what());
    return 1;
  }
}

}  // namespace groundcell::cli
