// Refusing an output that is an input.
#include "store/output_file.hpp"

#include <system_error>

#include "store/store_error.hpp"

namespace ctvsim::store {

void refuse_output_that_is_input(const std::filesystem::path& output, std::string_view option,
                                 const std::vector<CommandInput>& inputs) {
  std::error_code ec;
  if (output.empty() || !std::filesystem::exists(output, ec)) {
    return;
  }
  for (const CommandInput& input : inputs) {
    if (input.path.empty() || !std::filesystem::exists(input.path, ec)) {
      continue;
    }
    if (std::filesystem::equivalent(output, input.path, ec)) {
      throw StoreError(StoreErrorKind::bad_input,
                       std::string(option) + " '" + output.string() + "' is " + input.role + " '" +
                           input.path.string() + "', which this command reads; an output never replaces an "
                           "input: choose another file");
    }
  }
}

}  // namespace ctvsim::store
