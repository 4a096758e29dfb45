#pragma once
// Runs the kanegen command line as a user does (tests of exit status and messages).
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

namespace kanegen::test {

struct CliRun {
  int status = -1;  // exit status, -1 if the process did not exit normally
  std::string out;  // stdout and stderr together
};

inline CliRun run_cli(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(KANEGEN_CLI) + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace kanegen::test
