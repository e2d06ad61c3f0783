// Tests of store/output_file.cpp: an output that is an input is refused, whichever way it is spelled.
#include "store/output_file.hpp"

#include <fstream>

#include <doctest/doctest.h>

#include "store/store_error.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::store {

using namespace testing;

TEST_CASE("an output that is an input is refused by identity: same path, another spelling, a link, a hard link") {
  const auto dir = fresh_directory("output-is-input");
  std::ofstream(dir / "campaign.json") << "{}";
  std::ofstream(dir / "vessel.json") << "{}";
  std::filesystem::create_directory(dir / "sub");
  std::filesystem::create_symlink(dir / "campaign.json", dir / "link.json");
  std::filesystem::create_hard_link(dir / "vessel.json", dir / "hard.json");
  const std::vector<CommandInput> inputs{{"the campaign file", dir / "campaign.json"},
                                         {"the vessel file", dir / "vessel.json"}};
  // Hostile: the input's own path, a path through "sub/..", a symbolic link to it, a hard link to it.
  for (const auto& output : {dir / "campaign.json", dir / "sub" / ".." / "campaign.json", dir / "link.json",
                             dir / "hard.json"}) {
    CAPTURE(output);
    CHECK_THROWS_WITH_AS(refuse_output_that_is_input(output, "--out", inputs),
                         doctest::Contains("an output never replaces an input"), StoreError);
  }
  CHECK_THROWS_WITH_AS(refuse_output_that_is_input(dir / "hard.json", "--out", inputs),
                       doctest::Contains("is the vessel file"), StoreError);
  // Allowed: a new file, another existing file, no output at all.
  std::ofstream(dir / "old-output.csv") << "t_s\n";
  CHECK_NOTHROW(refuse_output_that_is_input(dir / "new.csv", "--out", inputs));
  CHECK_NOTHROW(refuse_output_that_is_input(dir / "old-output.csv", "--out", inputs));
  CHECK_NOTHROW(refuse_output_that_is_input("", "--out", inputs));
}

}  // namespace ctvsim::store
