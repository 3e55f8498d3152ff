// Reading a run's summary.json in end-to-end tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

namespace carena::testing {

/// The value of `key` in the text of a summary.json; a test failure (and NaN) when it is missing.
inline double summary_value(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": \\{\"value\": ([-+0-9.eE]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) {
    ADD_FAILURE() << "summary.json has no " << key;
    return std::nan("");
  }
  return std::stod(m[1].str());
}

}  // namespace carena::testing
