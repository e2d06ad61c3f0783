// Tests of tools/campaign/json_document.cpp: syntax errors, numbers out of range and repeated keys.
#include "tools/campaign/json_document.hpp"

#include <doctest/doctest.h>

namespace ctvsim::campaign {

TEST_CASE("a syntax error names the file and the line") {
  std::vector<ValidationError> errors;
  CHECK_FALSE(parse_json_document("{\n  \"a\": 1,\n}", "c.json", errors).has_value());
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].file == "c.json");
  CHECK(errors[0].value == "(not valid JSON)");
  CHECK(errors[0].allowed.find("line 3") != std::string::npos);
}

TEST_CASE("a number beyond a double's range is an error, not an exception (found by the fuzzer)") {
  std::vector<ValidationError> errors;
  CHECK_FALSE(parse_json_document("{\"hs_m\": 1E+4444}", "c.json", errors).has_value());
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].file == "c.json");
  CHECK(errors[0].value == "(number out of range)");
  CHECK(errors[0].allowed.find("1E+4444") != std::string::npos);
}

TEST_CASE("a repeated key is an error at its JSON path") {
  std::vector<ValidationError> errors;
  const char* text = R"({"a": [1, {"b": 1, "c": {"d": 2, "d": 3}}], "e": 1, "e": 2})";
  CHECK_FALSE(parse_json_document(text, "c.json", errors).has_value());
  REQUIRE(errors.size() == 2);
  CHECK(errors[0].json_path == "/a/1/c/d");
  CHECK(errors[1].json_path == "/e");
}

TEST_CASE("valid JSON parses, keys may repeat in different objects") {
  std::vector<ValidationError> errors;
  const auto document = parse_json_document(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})", "c.json",
                                            errors);
  REQUIRE(document.has_value());
  CHECK(errors.empty());
  CHECK((*document)["b"]["x"] == 2);
}

TEST_CASE("a missing file is reported against the key that names it") {
  std::vector<ValidationError> errors;
  const MemoryFileSource files;
  CHECK_FALSE(load_json_document(files, "dir/v.json", "c.json", "/vessel", "v.json", errors).has_value());
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].file == "c.json");
  CHECK(errors[0].json_path == "/vessel");
  CHECK(errors[0].value == "\"v.json\"");
}

}  // namespace ctvsim::campaign
