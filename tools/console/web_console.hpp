// The web approval console (issue "Approval, simulated execution and independent evaluation",
// item 2): `groundcell console` serves the page of docs/approval.md with cpp-httplib on one
// address (localhost by default) and joins the mesh as its own DDS participant on the scripted
// console's interface: gc/approval_request and gc/approval_audit in, gc/approval_decision out.
// The queue is live over server-sent events (one event per change, no polling); the logic is
// WebConsoleBook's.
#pragma once

#include <string>
#include <vector>

#include "groundcell/dds_security.hpp"

namespace groundcell::console {

struct WebConsoleOptions {
  int domain = 0;
  std::string qos_file;
  std::string run_dir;      // where the approval gate writes its pictures (approvals/<id>.png)
  std::string bind = "127.0.0.1";
  int port = 8470;          // 0: any free port (the one chosen is printed)
  std::string name;         // this console's name in its decisions ("": web-<port>)
  std::string token_file;   // the cell's approver_tokens
  std::vector<std::string> approvers;  // the cell's approvers
  /** Stop after this many seconds (0: until SIGINT or SIGTERM). */
  double run_for_s = 0;
  /** The DDS Security identity it joins as (console-web of the cell's PKI); none: plain DDS. */
  DdsIdentity security;
};

/** Serves until interrupted; returns the exit code (2 for bad input, 1 when it cannot serve). */
int RunWebConsole(const WebConsoleOptions& o);

/** The page's files, embedded at build time from tools/console/web/ (web_assets.cpp). */
struct WebAsset {
  const char* path;
  const char* content_type;  // text/html, text/javascript, text/css (all UTF-8)
  const char* body;
};
extern const WebAsset kWebAssets[];
extern const int kWebAssetCount;

}  // namespace groundcell::console
