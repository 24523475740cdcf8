// What the CLI prints on stderr: progress, warnings and the error, each one line
// "htloops: ..." with control characters escaped (a file name with a newline stays on its
// line). With -q there is no progress, and warnings are held until the run ends: printed
// when it succeeds, dropped when it fails, whose output is then exactly one line, the error.
#pragma once

#include <string>

namespace cli_messages {

// `message` with \n, \t and other control characters shown escaped (\n, \t, \xHH).
std::string one_line(const std::string& message);

// Set by each subcommand from its -q before it prints anything.
void set_quiet(bool quiet);

// "htloops: <message>" now, unless quiet. Safe from any thread.
void progress(const std::string& message);

// "htloops: warning: <message>" now, or with -q when the run has succeeded. Any thread.
void warning(const std::string& message);

// Prints the warnings held back by -q (main, after a successful run).
void print_held_warnings();

}  // namespace cli_messages
