# Writes a C++ header that holds a file's bytes, for `htloops view` to inline the viewer:
#   cmake -DINPUT=viewer/dist/viewer.js -DOUTPUT=.../viewer_bundle.inc -DNAME=kViewerJs -P embed.cmake
# The header defines `constexpr unsigned char NAME[]` (the bytes, then a 0) and
# `constexpr std::size_t NAME_size` (without the 0).
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
# 32 bytes a line, so that the header stays readable by tools.
string(REGEX REPLACE "((0x..,){32})" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by viewer/embed.cmake: do not edit.\n"
  "#include <cstddef>\n"
  "constexpr unsigned char ${NAME}[] = {\n${bytes}0x00};\n"
  "constexpr std::size_t ${NAME}_size = ${size};\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
