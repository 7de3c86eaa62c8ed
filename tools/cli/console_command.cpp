// `groundcell console` (the web approval console) and `groundcell token` (an approver's sign-in
// token for it), docs/approval.md.
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "mesh_state.hpp"
#include "web_console.hpp"
#include "web_console_core.hpp"

namespace groundcell::cli {

namespace {

/** The cell of `--cell`, else of the mesh up in `where`, else the default cell. */
std::string CellFileOf(const std::string& given, const MeshLocation& where) {
  if (!given.empty()) return given;
  std::optional<launcher::MeshState> st;
  try {
    st = launcher::ReadMeshState(where.run_dir);
  } catch (const Error&) {
    st.reset();
  }
  if (st && !st->cell.empty()) return st->cell;
  return DefaultCellFile();
}

}  // namespace

int Console(const ConsoleOptions& o) {
  CellConfig cell;
  const std::string cell_file = CellFileOf(o.cell, o.where);
  try {
    cell = LoadCell(cell_file);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell console: %s\n", e.what());
    return 2;
  }
  if (cell.approvers.empty()) {
    std::fprintf(stderr, "groundcell console: %s lists no approvers: nobody could approve from a console\n",
                 cell_file.c_str());
    return 2;
  }
  console::WebConsoleOptions w;
  w.domain = o.where.domain;
  w.qos_file = o.qos_file;
  w.run_dir = o.where.run_dir;
  w.bind = o.bind;
  w.port = o.port;
  w.name = o.name;
  w.token_file = cell.approver_tokens;
  w.approvers = cell.approvers;
  w.run_for_s = o.run_for_s;
  w.security = ClientIdentity(o.where, "console-web");
  return console::RunWebConsole(w);
}

int Token(const TokenOptions& o) {
  CellConfig cell;
  const std::string cell_file = CellFileOf(o.cell, o.where);
  try {
    cell = LoadCell(cell_file);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell token: %s\n", e.what());
    return 2;
  }
  bool listed = false;
  for (const auto& a : cell.approvers) listed = listed || a == o.name;
  if (!listed) {
    std::string names;
    for (const auto& a : cell.approvers) names += (names.empty() ? "" : ", ") + a;
    std::fprintf(stderr, "groundcell token: '%s' is not one of the approvers of %s (%s)\n", o.name.c_str(),
                 cell_file.c_str(), names.empty() ? "it lists none" : names.c_str());
    return 2;
  }
  // keep every other approver's line; replace (or add) this one's
  std::string kept;
  {
    std::ifstream in(cell.approver_tokens);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string first;
      words >> first;
      if (first != o.name) kept += line + "\n";
    }
  }
  if (kept.empty()) kept = "# groundcell approver tokens: NAME sha256:<SHA-256 of the token>; `groundcell token NAME` adds one\n";
  const std::string token = console::RandomToken();
  try {
    WriteFileAtomic(cell.approver_tokens, kept + console::ApproverTokens::Line(o.name, token) + "\n", 0600);
    console::ApproverTokens::Load(cell.approver_tokens, cell.approvers);  // what the console will read
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell token: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "groundcell token: a new token for %s is in %s (any earlier one no longer signs in)\n",
               o.name.c_str(), cell.approver_tokens.c_str());
  std::printf("%s\n", token.c_str());
  return 0;
}

}  // namespace groundcell::cli
