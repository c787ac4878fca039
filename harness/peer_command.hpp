// External planners ("peers") given on the command line as NAME='COMMAND TEMPLATE', e.g.
//   --peer lacam3='lacam3 -m {map} -i {scen} -N {n} -s {seed} -t {time_limit} -o {out}'
// The harness fills the placeholders, runs the command through /bin/sh and reads the plan it
// wrote to {out} (lacam3 text format, SPEC §4).
#pragma once

#include <map>
#include <string>

namespace tracs::harness {

struct PeerSpec {
  std::string name;
  std::string command;  // the template, as given
};

// Parses NAME=COMMAND. Throws std::invalid_argument when the name is empty or not
// [A-Za-z0-9_.-]+ (it becomes part of file names and the CSV), the command is empty, it names
// no {out}, or it uses a placeholder other than {map} {scen} {n} {seed} {time_limit} {out}.
PeerSpec parse_peer(const std::string& arg);

// Fills the placeholders from values (keys without braces). Values made only of characters
// that are safe in a shell word go in as they are; others are single-quoted.
std::string expand_command(const std::string& tmpl, const std::map<std::string, std::string>& values);

}  // namespace tracs::harness
