// Paths of the meshes that the unit tests read: tests/data and examples/, both in the
// repository (tests that read ../shared are in tests/shared and tests/cli).
#pragma once

#include <string>

namespace testing_data {

// A file of tests/data (see its README).
inline std::string data(const std::string& file) {
  return std::string(HTLOOPS_SOURCE_DIR) + "/tests/data/" + file;
}

// A file of examples/ (eight.off, genus 2; casting.off, genus 9).
inline std::string example(const std::string& file) {
  return std::string(HTLOOPS_SOURCE_DIR) + "/examples/" + file;
}

}  // namespace testing_data
