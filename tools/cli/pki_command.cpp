// `groundcell pki init | regen NAME | revoke NAME | list`: the cell's DDS Security PKI
// (tools/pki, docs/security.md).
#include <cstdio>

#include "commands.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "groundcell/qos.hpp"
#include "manifest.hpp"
#include "pki_core.hpp"

namespace groundcell::cli {

std::string DefaultPkiDir(const std::string& cell_id) { return SourceRoot() + "/.groundcell/pki/" + cell_id; }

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
  const std::vector<pki::IdentitySpec> specs = pki::MeshIdentities(services, cell.approvers);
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
  }
}

}  // namespace groundcell::cli
