#include "text_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "eval/kitti/parse_error.hpp"

namespace slammot::eval {

namespace {
std::string formatMessage(const std::string& source, int line, int column, const std::string& msg) {
  if (line <= 0) return source + ": " + msg;
  return source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + msg;
}
}  // namespace

KittiParseError::KittiParseError(const std::string& source, int line, int column,
                                 const std::string& message)
    : std::runtime_error(formatMessage(source, line, column, message)),
      source_(source),
      line_(line),
      column_(column) {}

namespace kitti_detail {

std::string readFileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("read failed for " + path.string());
  return bytes;
}

namespace {
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

bool parseFiniteDouble(std::string_view text, double& value) {
  if (text.empty()) return false;
  // from_chars rejects a leading '+', which some writers emit for exponents only; allow it in
  // front.
  if (text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

TextTable::TextTable(std::string_view content, std::string source, char separator)
    : content_(content), source_(std::move(source)), separator_(separator) {}

bool TextTable::blank() const {
  for (const char c : content_)
    if (!isBlank(c) && c != '\n') return false;
  return true;
}

bool TextTable::next() {
  while (pos_ < content_.size()) {
    const std::size_t end = content_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? content_.size() : end;
    const std::string_view line = content_.substr(pos_, stop - pos_);
    pos_ = stop + 1;
    ++line_;
    split(line);
    if (!tokens_.empty()) return true;
  }
  return false;
}

void TextTable::split(std::string_view line) {
  tokens_.clear();
  bool any = false;
  for (const char c : line) any = any || !isBlank(c);
  if (!any) return;
  if (line.find('\0') != std::string_view::npos) {
    fail(static_cast<int>(line.find('\0')) + 1, "NUL byte in a text file");
  }
  if (separator_ == '\0') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && isBlank(line[i])) ++i;
      if (i >= line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && !isBlank(line[i])) ++i;
      tokens_.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t sep = line.find(separator_, start);
    const std::size_t stop = sep == std::string_view::npos ? line.size() : sep;
    std::size_t a = start, b = stop;
    while (a < b && isBlank(line[a])) ++a;
    while (b > a && isBlank(line[b - 1])) --b;
    if (a == b) fail(static_cast<int>(start) + 1, "empty field");
    tokens_.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (sep == std::string_view::npos) break;
    start = sep + 1;
  }
}

void TextTable::expectColumns(std::size_t n, const char* what) const {
  if (tokens_.size() == n) return;
  const int column = tokens_.size() > n ? tokens_[n].column : 1;
  fail(column, std::string(what) + ": expected " + std::to_string(n) + " columns, found " +
                   std::to_string(tokens_.size()) + (tokens_.size() < n ? " (cut line?)" : ""));
}

double TextTable::number(std::size_t i) const {
  double value = 0.0;
  if (!parseFiniteDouble(token(i).text, value))
    failAt(i, "expected a finite number, found '" + std::string(token(i).text) + "'");
  return value;
}

int TextTable::integer(std::size_t i) const {
  const std::string_view text = token(i).text;
  int value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end)
    failAt(i, "expected an integer, found '" + std::string(text) + "'");
  return value;
}

double TextTable::plausible(std::size_t i, plausibility::Quantity q, const char* field) const {
  const double value = number(i);
  checkPlausible(i, q, field, value);
  return value;
}

void TextTable::checkPlausible(std::size_t i, plausibility::Quantity q, const char* field,
                               double value) const {
  if (const auto why = plausibility::violation(q, value))
    failAt(i, std::string(field) + ": " + *why);
}

void TextTable::fail(int column, const std::string& message) const {
  throw KittiParseError(source_, line_, column, message);
}

void TextTable::failAt(std::size_t i, const std::string& message) const {
  fail(token(i).column, message);
}

}  // namespace kitti_detail
}  // namespace slammot::eval
