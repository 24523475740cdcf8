// Every option of every task, once: its CLI flag, its Python keyword, its default, its values
// and its help. The CLI registers its options from this table (cli/options.hpp: add), the
// Python binding takes only the keywords it lists (python/module.cpp) and builds its
// signatures, docstrings and type stubs from it, and docs/options.md is generated from it;
// tests check that the three agree (docs/design.md, "One table of options").
//
// The defaults are the library's: each row that has one reads it from the options struct
// (LoopsOptions, SimplifyOptions, RepairOptions, ...), so the table cannot drift from them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "htloops/pipeline/loops_options.hpp"  // OptionSpeller

namespace htloops {

// Who asks: words in messages and help are spelled as that interface spells them.
enum class Interface { Cli, Python, Cpp };

enum class OptionType {
  Flag,     // on or off (Python True/False; a CLI flag, or --no-X for a default that is on)
  Integer,
  Number,
  Choice,   // one of the words of `values`
  Text,
  Triple,   // three numbers
  Path,     // a file to write or read (CLI); Python has a function for it instead
  Callable  // Python only: a function given each line
};

struct OptionSpec {
  std::string keyword;  // the Python keyword, also the C++ field's name where it has one
  std::string flag;     // the CLI's flag ("" : the CLI has none); see `negated`
  bool negated = false;  // the flag is --no-X: it sets keyword=False (the default is True)
  std::vector<std::string> commands;   // CLI subcommands that take the flag
  std::vector<std::string> functions;  // Python functions that take the keyword
  OptionType type = OptionType::Text;
  // The Python default as a Python literal ("2", "None", "'linking'"); "" for a required
  // argument or a row without a keyword.
  std::string python_default;
  // What the CLI's --help shows as the default ("" : nothing shown).
  std::string cli_default;
  std::string values;  // the allowed values: "1..256", "> 0", "hantun|linking", ...
  // One line, with {keyword} where it names another option (spelled per interface).
  std::string help;
  // Where Python has no keyword but another way to the same thing (a function, a
  // parameter of another name), what it is; else "".
  std::string python_instead;
};

// The whole table, in the order of the documentation.
const std::vector<OptionSpec>& option_table();

// The row of `keyword` for the CLI subcommand or Python function `where` (the row's
// commands for Interface::Cli, its functions for Interface::Python); std::logic_error if
// the table has none: an option the code takes must be in the table.
const OptionSpec& option_spec(Interface who, std::string_view where, std::string_view keyword);
// Whether the table has a row of `keyword` for `where`.
bool has_option(Interface who, std::string_view where, std::string_view keyword);

// `keyword` (and a value) as `who` writes it: Cli "--max-hole-edges 4", "--repair";
// Python "max_hole_edges=4", "repair=True"; Cpp "max_hole_edges = 4", "repair". Keywords
// the table does not know are taken as written.
std::string spelled(Interface who, std::string_view keyword, std::string_view value = "");

// spelled() for `who`, as validate() takes it.
OptionSpeller speller(Interface who);

// The row's help with each {keyword} spelled for `who` (without a value).
// A negated row's help, for the CLI, says that its flag turns the default off.
std::string help_text(Interface who, const OptionSpec& spec);

}  // namespace htloops
