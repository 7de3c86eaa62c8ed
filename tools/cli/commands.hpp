// The groundcell subcommands. Each returns the process exit code: 0 success, 1 failure at run
// time, 2 bad input (arguments, files). Errors are printed as "groundcell <cmd>: message".
#pragma once

#include <string>

namespace groundcell::cli {

/** Where a command finds its mesh. */
struct MeshLocation {
  int domain = 0;
  std::string run_dir;
};

struct UpOptions {
  MeshLocation where;
  std::string manifest;
  std::string cell;
  std::string qos_file;
  double timeout_s = 20.0;
};
int Up(const UpOptions& o);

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
  std::string topic;
  std::string qos_file;
  int count = 0;          // 0 = until interrupted / timeout
  double timeout_s = 0;   // 0 = none
  bool canonical = false;
};
int Echo(const EchoOptions& o);

/** Prints every topic with its record type and QoS (Markdown with `markdown`). */
int Topics(const std::string& qos_file, bool markdown);

/** Directory of the running groundcell binary (service binaries live beside it). */
std::string BinDir();

}  // namespace groundcell::cli
