# tools/campaign/: the ctvsim.campaign/1 reader: parsing, validation, resolution, fingerprint (issue 2).
add_library(ctvsim_campaign STATIC
  campaign_reader.cpp
  case_memory.cpp
  file_source.cpp
  fingerprint.cpp
  hydro_database_check.cpp
  json_document.cpp
  landing_reader.cpp
  object_reader.cpp
  sea_state_reader.cpp
  validation_error.cpp
  vessel_reader.cpp
  vessel_file.cpp
)
target_link_libraries(ctvsim_campaign PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen ctvsim_waves ctvsim_hydro ctvsim_contact)
