// Reads a vessel file on its own.
#include "tools/campaign/vessel_file.hpp"

#include <cstddef>
#include <optional>
#include <vector>

#include "tools/campaign/file_source.hpp"
#include "tools/campaign/json_document.hpp"
#include "tools/campaign/object_reader.hpp"
#include "tools/campaign/validation_error.hpp"
#include "tools/campaign/vessel_reader.hpp"

namespace ctvsim::campaign {

engine::VesselSpec load_vessel_file(const std::filesystem::path& path, const engine::SiteSpec& site) {
  std::vector<ValidationError> errors;
  const DiskFileSource files;
  const std::string file = path.generic_string();
  const std::optional<Json> document = load_json_document(files, path, file, "", file, errors);
  if (!document) {
    throw ValidationErrors(std::move(errors));
  }
  FileContext context{file, path.parent_path(), path.parent_path(), &errors};
  ObjectReader reader(*document, "", context);
  DatabaseExtent database;
  engine::VesselSpec vessel = read_vessel(reader, true, site, files, database);
  vessel.source_file = path;
  if (!errors.empty()) {
    throw ValidationErrors(std::move(errors));
  }
  return vessel;
}

}  // namespace ctvsim::campaign
