#pragma once
// The one error type of the KITTI readers: names the file (or buffer), line and column.

#include <stdexcept>
#include <string>

namespace slammot::eval {

/// Thrown for any malformed, truncated or empty KITTI input. what() reads
/// "<source>:<line>:<column>: <message>"; line 0 means the file as a whole (a missing key, a
/// binary size error) and then reads "<source>: <message>". Lines and columns count from 1.
class KittiParseError : public std::runtime_error {
 public:
  KittiParseError(const std::string& source, int line, int column, const std::string& message);

  const std::string& source() const { return source_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::string source_;
  int line_;
  int column_;
};

}  // namespace slammot::eval
