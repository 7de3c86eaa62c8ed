// Which DDS Security identity a command-line participant joins the mesh with (docs/security.md).
#include <filesystem>

#include "commands.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "mesh_state.hpp"

namespace groundcell::cli {

DdsIdentity ClientIdentity(const MeshLocation& where, const std::string& who) {
  if (where.insecure) return {};
  if (!where.pki_dir.empty()) return {std::filesystem::absolute(where.pki_dir).string(), who};
  std::optional<launcher::MeshState> st;
  try {
    st = launcher::ReadMeshState(where.run_dir);
  } catch (const Error&) {
    st.reset();  // being rewritten, or not a mesh's: decided as if absent
  }
  if (st && launcher::ProcessAlive(st->supervisor_pid)) return st->pki_dir.empty() ? DdsIdentity{} : DdsIdentity{st->pki_dir, who};
  // no mesh here (its services run on other hosts): the default cell's PKI, when there is one
  try {
    const std::string dir = DefaultPkiDir(LoadCell(DefaultCellFile()).id);
    if (std::filesystem::exists(dir + "/ca.pem")) return {dir, who};
  } catch (const Error&) {
    // no default cell: plain DDS
  }
  return {};
}

}  // namespace groundcell::cli
