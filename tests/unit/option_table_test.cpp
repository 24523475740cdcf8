// The option table (api/option_table.hpp): one row per place, defaults that are the
// library's, options spelled as each interface writes them.
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "htloops/algorithms/simplify.hpp"
#include "htloops/api/option_table.hpp"
#include "htloops/api/repair_input.hpp"
#include "htloops/core/errors.hpp"

namespace {

using htloops::Interface;
using htloops::option_spec;
using htloops::option_table;

TEST(OptionTable, EachPlaceHasAtMostOneRowPerKeywordAndFlag) {
  std::set<std::pair<std::string, std::string>> cli, python, flags;
  for (const htloops::OptionSpec& s : option_table()) {
    EXPECT_FALSE(s.keyword.empty());
    EXPECT_FALSE(s.help.empty()) << s.keyword;
    EXPECT_FALSE(s.commands.empty() && s.functions.empty()) << s.keyword << " is taken nowhere";
    EXPECT_EQ(s.flag.empty(), s.commands.empty()) << s.keyword;
    for (const std::string& c : s.commands) {
      EXPECT_TRUE(cli.insert({c, s.keyword}).second) << c << " " << s.keyword;
      EXPECT_TRUE(flags.insert({c, s.flag}).second) << c << " " << s.flag;
    }
    for (const std::string& f : s.functions) EXPECT_TRUE(python.insert({f, s.keyword}).second) << f << " " << s.keyword;
    if (s.negated) {
      EXPECT_EQ(s.flag.rfind("--no-", 0), 0u) << s.flag;
      EXPECT_EQ(s.python_default, "True") << s.keyword;
    }
    // A help that names another option names one the table has.
    for (size_t open = s.help.find('{'); open != std::string::npos; open = s.help.find('{', open + 1)) {
      const std::string named = s.help.substr(open + 1, s.help.find('}', open) - open - 1);
      bool known = false;
      for (const htloops::OptionSpec& t : option_table()) known = known || t.keyword == named;
      EXPECT_TRUE(known) << s.keyword << " names {" << named << "}";
    }
  }
}

TEST(OptionTable, DefaultsAreTheLibrarysOwn) {
  const htloops::LoopsOptions lo;
  EXPECT_EQ(option_spec(Interface::Python, "loops", "threads").python_default, std::to_string(lo.threads));
  EXPECT_EQ(option_spec(Interface::Cli, "loops", "engine").cli_default, htloops::engine_name(lo.engine));
  EXPECT_EQ(option_spec(Interface::Python, "loops", "geodesic_max_radius").python_default, "0.25");
  EXPECT_EQ(option_spec(Interface::Python, "simplify", "offset").python_default, "0.2");
  EXPECT_EQ(option_spec(Interface::Cli, "simplify", "max_rounds").cli_default,
            std::to_string(htloops::SimplifyOptions{}.max_rounds));
  EXPECT_EQ(option_spec(Interface::Python, "repair", "max_hole_edges").python_default,
            std::to_string(htloops::RepairOptions{}.max_hole_edges));
  EXPECT_EQ(option_spec(Interface::Python, "classify", "engine").python_default, "'hantun'");
  // Python floats read back as themselves.
  EXPECT_EQ(option_spec(Interface::Python, "loops", "geodesic_budget").python_default, "100.0");
}

TEST(OptionTable, AnOptionTheTableLacksIsAnErrorOfTheProgram) {
  EXPECT_THROW(option_spec(Interface::Cli, "loops", "ratio"), std::logic_error);  // features'
  EXPECT_THROW(option_spec(Interface::Python, "loops", "no_such_thing"), std::logic_error);
  EXPECT_TRUE(htloops::has_option(Interface::Python, "features", "ratio"));
  EXPECT_FALSE(htloops::has_option(Interface::Python, "loops", "ratio"));
}

TEST(OptionTable, OptionsAreSpelledAsEachInterfaceWritesThem) {
  using htloops::spelled;
  EXPECT_EQ(spelled(Interface::Cli, "max_hole_edges", "4"), "--max-hole-edges 4");
  EXPECT_EQ(spelled(Interface::Python, "max_hole_edges", "4"), "max_hole_edges=4");
  EXPECT_EQ(spelled(Interface::Cpp, "max_hole_edges", "4"), "max_hole_edges = 4");
  EXPECT_EQ(spelled(Interface::Cli, "repair"), "--repair");
  EXPECT_EQ(spelled(Interface::Python, "repair"), "repair=True");
  EXPECT_EQ(spelled(Interface::Cli, "output"), "--output");  // -o,--output: the long name
  EXPECT_EQ(spelled(Interface::Cli, "shorten"), "--no-shorten");
  const htloops::OptionSpec& prefer = option_spec(Interface::Cli, "simplify", "prefer");
  EXPECT_EQ(htloops::help_text(Interface::Cli, prefer).rfind("with --genus0 or --count:", 0), 0u);
  EXPECT_EQ(htloops::help_text(Interface::Python, prefer).rfind("with genus0 or count:", 0), 0u);
  EXPECT_EQ(htloops::help_text(Interface::Cli, option_spec(Interface::Cli, "loops", "shorten")).rfind("turn off", 0), 0u);
}

TEST(OptionTable, ValidateWordsItsRefusalsAsTheCallerSpellsOptions) {
  htloops::SimplifyOptions none;  // no target
  auto message = [&](const htloops::OptionSpeller& speller) {
    try {
      htloops::validate(none, speller);
    } catch (const htloops::Error& e) {
      EXPECT_EQ(e.kind(), htloops::ErrorKind::Usage);
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(htloops::speller(Interface::Cli)),
            "simplify: say what to remove: --genus0, --count K, --max-length L or --max-relative-length F");
  EXPECT_EQ(message(htloops::speller(Interface::Python)),
            "simplify: say what to remove: genus0=True, count=K, max_length=L or max_relative_length=F");
  EXPECT_EQ(message({}), "simplify: say what to remove: genus0, count = K, max_length = L or max_relative_length = F");
}

TEST(OptionTable, RepairHintsNameTheCallersOptions) {
  // An open square: a boundary that repair could close.
  htloops::TriangleMesh open;
  open.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  open.triangles = {{0, 1, 2}, {0, 2, 3}};
  open.source_face = {0, 1};
  for (const auto& [who, hint] : {std::pair{Interface::Cli, "; --repair may fix this"},
                                  std::pair{Interface::Python, "; repair=True may fix this"}}) {
    try {
      htloops::repair_and_validate(open, "square", std::nullopt, who);
      ADD_FAILURE() << "an open mesh was accepted";
    } catch (const htloops::Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.substr(what.size() - std::string(hint).size()), hint) << what;
    }
  }
  htloops::RepairOptions none;
  none.max_hole_edges = 0;
  try {
    htloops::repair_and_validate(open, "square", none, Interface::Python);
    ADD_FAILURE() << "an open mesh was accepted";
  } catch (const htloops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("(more than max_hole_edges=0)"), std::string::npos) << e.what();
  }
}

}  // namespace
