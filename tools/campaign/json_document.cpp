// JSON parsing with duplicate-key detection and file-level error reports.
#include "tools/campaign/json_document.hpp"

#include <set>
#include <utility>

namespace ctvsim::campaign {

namespace {

// One open array or object while parsing: its keys so far, or the index of its current element.
struct ContainerFrame {
  bool is_object = false;
  std::set<std::string> keys;                                    // object: keys seen so far
  std::string key;                                               // object: the key being read
  long index = -1;                                               // array: index of the current element
};

// JSON Pointer of the element being read, from the open containers (the innermost excluded).
std::string pointer_of(const std::vector<ContainerFrame>& frames, std::size_t count) {
  std::string pointer;
  for (std::size_t i = 0; i < count; ++i) {
    pointer += '/';
    pointer += frames[i].is_object ? pointer_token(frames[i].key) : std::to_string(frames[i].index);
  }
  return pointer;
}

// Strips nlohmann's "[json.exception.parse_error.101] " prefix from a parse error message.
std::string without_exception_tag(const std::string& message) {
  const std::size_t end = message.find("] ");
  if (message.rfind("[json.exception", 0) == 0 && end != std::string::npos) return message.substr(end + 2);
  return message;
}

}  // namespace

std::optional<Json> parse_json_document(std::string_view text, const std::string& file,
                                        std::vector<ValidationError>& errors) {
  std::vector<ContainerFrame> frames;
  bool duplicate = false;
  const auto enter_element = [&frames] {
    if (!frames.empty() && !frames.back().is_object) ++frames.back().index;
  };
  const Json::parser_callback_t track = [&](int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
        enter_element();
        frames.push_back({true, {}, {}, -1});
        break;
      case Json::parse_event_t::array_start:
        enter_element();
        frames.push_back({false, {}, {}, -1});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!frames.empty()) frames.pop_back();
        break;
      case Json::parse_event_t::key: {
        ContainerFrame& top = frames.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          duplicate = true;
          errors.push_back({file, pointer_of(frames, frames.size()), "(repeated key)",
                            "each key may appear only once in an object"});
        }
        break;
      }
      case Json::parse_event_t::value:
        enter_element();
        break;
    }
    return true;
  };
  try {
    Json document = Json::parse(text.begin(), text.end(), track);
    if (duplicate) return std::nullopt;
    return document;
  } catch (const Json::parse_error& e) {
    errors.push_back({file, "", "(not valid JSON)", without_exception_tag(e.what())});
    return std::nullopt;
  } catch (const Json::out_of_range& e) {
    // A number beyond the range of a double (e.g. 1E+400): the parser reports it as out_of_range.
    errors.push_back({file, "", "(number out of range)", without_exception_tag(e.what())});
    return std::nullopt;
  }
}

std::optional<Json> load_json_document(const FileSource& files, const std::filesystem::path& path,
                                       const std::string& referrer_file, const std::string& referrer_path,
                                       const std::string& written, std::vector<ValidationError>& errors) {
  const std::optional<std::string> text = files.read(path);
  if (!text) {
    errors.push_back({referrer_file, referrer_path, Json(written).dump(-1, ' ', false, Json::error_handler_t::replace),
                      "must name a readable file; " + path.generic_string() + " is missing or unreadable"});
    return std::nullopt;
  }
  return parse_json_document(*text, path.generic_string(), errors);
}

}  // namespace ctvsim::campaign
