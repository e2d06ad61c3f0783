// The one rule for every file a command writes: it is never one of the command's inputs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ctvsim::store {

// A file a command reads, with what the command calls it (e.g. "the campaign file", "input database").
struct CommandInput {
  std::string role;
  std::filesystem::path path;
};

// Throws StoreError (bad_input) when OUTPUT, given as OPTION (e.g. "--out"), is the same file as one
// of INPUTS. Files are compared by filesystem identity (std::filesystem::equivalent), so a link, a
// hard link or another spelling of an input is that input; an output that does not exist yet is
// none of them.
void refuse_output_that_is_input(const std::filesystem::path& output, std::string_view option,
                                 const std::vector<CommandInput>& inputs);

}  // namespace ctvsim::store
