#pragma once
// Line/column-tracking tokenizer shared by the KITTI text readers (private to eval/src/kitti).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "eval/kitti/plausibility.hpp"

namespace slammot::eval::kitti_detail {

/// Whole file as bytes; throws std::runtime_error naming the path when it cannot be read.
std::string readFileBytes(const std::filesystem::path& path);

struct Token {
  std::string_view text;
  int column = 1;  ///< 1-based character column of the token's first character.
};

/// Walks the non-blank lines of a text. Fields are separated by whitespace, or by `separator`
/// (then surrounding blanks are trimmed and an empty field is an error).
class TextTable {
 public:
  TextTable(std::string_view content, std::string source, char separator = '\0');

  /// Moves to the next non-blank line; false at the end of the text.
  bool next();
  int line() const { return line_; }
  std::size_t size() const { return tokens_.size(); }
  const Token& token(std::size_t i) const { return tokens_.at(i); }
  const std::string& source() const { return source_; }
  /// True when the text holds no non-blank line at all.
  bool blank() const;

  /// Errors unless the line has exactly `n` fields (`what` names the record kind).
  void expectColumns(std::size_t n, const char* what) const;
  /// Field i as a finite double / an integer; errors name the field's column.
  double number(std::size_t i) const;
  int integer(std::size_t i) const;
  /// Field i as a number that satisfies the plausibility rule `q`; the error names `field`.
  double plausible(std::size_t i, plausibility::Quantity q, const char* field) const;
  /// Errors naming `field` and the rule when `value` (already read from field i) breaks it.
  void checkPlausible(std::size_t i, plausibility::Quantity q, const char* field,
                      double value) const;
  [[noreturn]] void fail(int column, const std::string& message) const;
  [[noreturn]] void failAt(std::size_t i, const std::string& message) const;

 private:
  void split(std::string_view line);

  std::string_view content_;
  std::string source_;
  char separator_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::vector<Token> tokens_;
};

/// Parses a whole string as a finite double (no trailing characters); false otherwise.
bool parseFiniteDouble(std::string_view text, double& value);

}  // namespace slammot::eval::kitti_detail
