#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ego {

// The "format" string of a JSON document, or "" when the document is not an
// object or its "format" is missing or not a string. nlohmann's
// json::value("format", "") throws on a "format" of another type (found by
// the labels and trajectory fuzzers): every reader asks here instead.
inline std::string JsonFormat(const nlohmann::json& document) {
  if (!document.is_object()) return "";
  const auto it = document.find("format");
  if (it == document.end() || !it->is_string()) return "";
  return it->get<std::string>();
}

}  // namespace ego
