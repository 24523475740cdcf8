// Checks shared by the reader tests (tests/unit/io_test.cpp, tests/shared/io_real_files_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "htloops/core/errors.hpp"
#include "htloops/io/read_mesh.hpp"

namespace htloops::testing_io {

inline Error file_error(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "read without error: " << path;
  return Error(ErrorKind::Internal, "(no error)");
}

inline bool contains(const Error& e, const std::string& part) {
  return std::string(e.what()).find(part) != std::string::npos;
}

#define EXPECT_ERROR(error_expr, expected_kind, part)                                            \
  do {                                                                                           \
    const Error err_ = (error_expr);                                                             \
    EXPECT_EQ(err_.kind(), (expected_kind)) << err_.what();                                      \
    EXPECT_TRUE(contains(err_, (part))) << "message: " << err_.what() << "\nwanted: " << (part); \
  } while (0)

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void expect_consistent(const TriangleMesh& m) {
  ASSERT_EQ(m.source_face.size(), m.triangles.size());
  ASSERT_EQ(m.source_line.size(), m.triangles.size());
  for (const Triangle& t : m.triangles) {
    for (Index v : t) {
      ASSERT_GE(v, 0);
      ASSERT_LT(static_cast<std::size_t>(v), m.vertices.size());
    }
  }
}

}  // namespace htloops::testing_io
