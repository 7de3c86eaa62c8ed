// The one error type at groundcell's API edges. Bad input (files, instructions, records,
// arguments) throws an Error whose message names what is wrong and where; internal invariants
// use GC_DEMAND, which aborts.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace groundcell {

/** Bad input or an unavailable resource; what() is a message for the user. */
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** A configuration file problem, located at file:line and a key path. */
class ConfigError : public Error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& message)
      : Error(file + ":" + std::to_string(line) + ": " + (key.empty() ? "" : "'" + key + "': ") + message),
        file_(file), line_(line), key_(key) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace groundcell

/** Internal invariant: a failure is a bug in groundcell, never bad input. */
#define GC_DEMAND(cond)                                                                  \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                      \
    }                                                                                    \
  } while (false)
