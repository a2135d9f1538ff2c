#include "eval/kitti/tracking_file.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "eval/kitti/parse_error.hpp"
#include "eval/kitti/plausibility.hpp"

namespace slammot::eval {
namespace {

constexpr const char* kFieldNames[18] = {
    "frame",     "track_id", "type",       "truncated",   "occluded",   "alpha",
    "bbox_left", "bbox_top", "bbox_right", "bbox_bottom", "height",     "width",
    "length",    "x",        "y",          "z",           "rotation_y", "score"};

struct Field {
  std::string text;
  int column = 1;  ///< 1-based character column where the field starts.
};

// Field `index` (0-based) of a line; column 0 means the line as a whole.
[[noreturn]] void fail(const std::string& source, long line, const std::vector<Field>& fields,
                       int index, const std::string& what) {
  if (index < 0) throw KittiParseError(source, static_cast<int>(line), 1, what);
  throw KittiParseError(
      source, static_cast<int>(line), fields[index].column,
      "field " + std::to_string(index + 1) + " (" + kFieldNames[index] + "): " + what);
}

std::vector<Field> splitFields(const std::string& line) {
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

double toDouble(const std::string& source, long line, const std::vector<Field>& f, int index) {
  const std::string& tok = f[index].text;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    fail(source, line, f, index, "cannot parse '" + tok + "' as a finite number");
  return v;
}

// Integer fields may be written as floats ("0.000000"); like the devkit, int(float(x)).
int toInt(const std::string& source, long line, const std::vector<Field>& f, int index) {
  const double v = toDouble(source, line, f, index);
  if (std::abs(v) > 1e9)
    fail(source, line, f, index, "integer '" + f[index].text + "' out of range");
  return static_cast<int>(v);
}

using plausibility::Quantity;

double plausible(const std::string& source, long line, const std::vector<Field>& f, int index,
                 Quantity q) {
  const double v = toDouble(source, line, f, index);
  if (const auto why = plausibility::violation(q, v)) fail(source, line, f, index, *why);
  return v;
}

// The same plausibility table as the detection reader: labels and results that break it would
// quietly corrupt the scores. DontCare rows carry sentinels (-1 sizes, -1000 m, -10 rad) in their
// 3D fields, which the devkit never reads, so only their frame, id and 2D box are checked.
KittiTrackingRow parseRow(const std::string& source, long line, const std::vector<Field>& f) {
  KittiTrackingRow r;
  r.frame = toInt(source, line, f, 0);
  if (r.frame < 0) fail(source, line, f, 0, "negative frame " + f[0].text);
  plausible(source, line, f, 0, Quantity::kFrame);
  r.track_id = toInt(source, line, f, 1);
  plausible(source, line, f, 1, Quantity::kTrackId);
  r.type = f[2].text;
  r.truncated = toInt(source, line, f, 3);
  r.occluded = toInt(source, line, f, 4);
  for (int k = 0; k < 4; ++k)
    r.bbox_2d[k] = plausible(source, line, f, 6 + k, Quantity::kImageCoordinate);
  if (r.type == "DontCare") {
    r.alpha = toDouble(source, line, f, 5);
    r.h = toDouble(source, line, f, 10);
    r.w = toDouble(source, line, f, 11);
    r.l = toDouble(source, line, f, 12);
    for (int k = 0; k < 3; ++k) r.location[k] = toDouble(source, line, f, 13 + k);
    r.rotation_y = toDouble(source, line, f, 16);
  } else {
    r.alpha = plausible(source, line, f, 5, Quantity::kAngle);
    r.h = plausible(source, line, f, 10, Quantity::kBoxSize);
    r.w = plausible(source, line, f, 11, Quantity::kBoxSize);
    r.l = plausible(source, line, f, 12, Quantity::kBoxSize);
    for (int k = 0; k < 3; ++k)
      r.location[k] = plausible(source, line, f, 13 + k, Quantity::kPosition);
    r.rotation_y = plausible(source, line, f, 16, Quantity::kAngle);
  }
  if (f.size() == 18) {
    r.score = plausible(source, line, f, 17, Quantity::kScore);
    r.has_score = true;
  }
  return r;
}

}  // namespace

KittiTrackingSequence parseKittiTracking(std::istream& in, const std::string& source,
                                         KittiTrackingKind kind, int num_frames) {
  KittiTrackingSequence rows;
  std::set<std::pair<int, int>> seen;
  std::string text;
  long line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto f = splitFields(text);
    if (f.empty()) continue;
    if (f.size() != 17 && f.size() != 18)
      fail(source, line_no, f, -1,
           "expected 17 or 18 space-separated columns, got " + std::to_string(f.size()) +
               (f.size() < 17 ? " (truncated line?)" : ""));
    KittiTrackingRow r = parseRow(source, line_no, f);
    if (num_frames > 0 && r.frame >= num_frames)
      fail(source, line_no, f, 0,
           "frame " + f[0].text + " beyond the sequence's " + std::to_string(num_frames) +
               " frames");
    if (kind == KittiTrackingKind::kResults && r.track_id >= 0 &&
        !seen.emplace(r.frame, r.track_id).second)
      fail(source, line_no, f, 1,
           "track id " + std::to_string(r.track_id) + " appears twice in frame " +
               std::to_string(r.frame));
    rows.push_back(std::move(r));
  }
  if (in.bad())
    throw std::runtime_error(source + ": read error after line " + std::to_string(line_no));
  return rows;
}

std::optional<std::string> unsafeSequenceName(const std::string& name) {
  // The name becomes <seq>.txt under label_02/ and under --out: it must stay a plain file name.
  if (name.empty()) return std::string("is empty");
  if (name == "." || name.find("..") != std::string::npos) return std::string("contains '..'");
  for (const char c : name) {
    if (c == '/' || c == '\\') return std::string("contains a path separator");
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return std::string("contains a control character");
  }
  return std::nullopt;
}

KittiTrackingSequence readKittiTrackingFile(const std::filesystem::path& path,
                                            KittiTrackingKind kind, int num_frames) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open KITTI tracking file");
  return parseKittiTracking(in, path.string(), kind, num_frames);
}

std::string formatKittiTracking(const KittiTrackingSequence& rows, bool with_score) {
  std::string out;
  char buf[512];
  for (const auto& r : rows) {
    int n =
        std::snprintf(buf, sizeof(buf),
                      "%d %d %s %d %d %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f",
                      r.frame, r.track_id, r.type.c_str(), r.truncated, r.occluded, r.alpha,
                      r.bbox_2d[0], r.bbox_2d[1], r.bbox_2d[2], r.bbox_2d[3], r.h, r.w, r.l,
                      r.location[0], r.location[1], r.location[2], r.rotation_y);
    if (n < 0 || n >= static_cast<int>(sizeof(buf)))
      throw std::runtime_error("formatKittiTracking: row too long (type '" + r.type + "')");
    out.append(buf, static_cast<std::size_t>(n));
    if (with_score) {
      n = std::snprintf(buf, sizeof(buf), " %.6f", r.score);
      out.append(buf, static_cast<std::size_t>(n));
    }
    out.push_back('\n');
  }
  return out;
}

std::vector<SeqmapEntry> parseSeqmap(std::istream& in, const std::string& source,
                                     SeqmapLayout layout) {
  std::vector<SeqmapEntry> out;
  std::map<std::string, int> first_line;  // a sequence listed twice would be scored twice
  std::string text;
  long line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    const auto f = splitFields(text);
    if (f.empty()) continue;
    const int line = static_cast<int>(line_no);
    if (f.size() != 4)
      throw KittiParseError(
          source, line, 1,
          "expected 4 columns '<seq> empty <first> <last|count>', got " + std::to_string(f.size()));
    auto num = [&](int col) {
      char* end = nullptr;
      errno = 0;
      const long v = std::strtol(f[col].text.c_str(), &end, 10);
      if (end == f[col].text.c_str() || *end != '\0' || v < 0 || errno == ERANGE)
        throw KittiParseError(source, line, f[col].column,
                              "field " + std::to_string(col + 1) + ": cannot parse '" +
                                  f[col].text + "' as a frame number");
      if (const auto why = plausibility::violation(Quantity::kFrame, static_cast<double>(v)))
        throw KittiParseError(source, line, f[col].column,
                              "field " + std::to_string(col + 1) + " (frame): " + *why);
      return static_cast<int>(v);
    };
    SeqmapEntry e;
    e.sequence = f[0].text;
    if (const auto why = unsafeSequenceName(e.sequence))
      throw KittiParseError(source, line, 1, "field 1 (sequence): '" + e.sequence + "' " + *why);
    const auto [prev, fresh] = first_line.emplace(e.sequence, line);
    if (!fresh)
      throw KittiParseError(source, line, 1,
                            "field 1 (sequence): " + e.sequence + " listed twice (first on line " +
                                std::to_string(prev->second) + ")");
    e.first_frame = num(2);
    const int fourth = num(3);
    e.last_frame = layout == SeqmapLayout::kFrameCount ? e.first_frame + fourth - 1 : fourth;
    if (e.last_frame < e.first_frame)
      throw KittiParseError(source, line, f[3].column, "field 4: empty frame range");
    out.push_back(e);
  }
  if (out.empty()) throw KittiParseError(source, 0, 0, "seqmap lists no sequence");
  return out;
}

std::vector<SeqmapEntry> readSeqmap(const std::filesystem::path& path, SeqmapLayout layout) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open seqmap");
  return parseSeqmap(in, path.string(), layout);
}

SeqmapLayout guessSeqmapLayout(const std::vector<SeqmapEntry>& as_last_index,
                               const std::vector<int>& max_gt_frame) {
  if (as_last_index.empty() || as_last_index.size() != max_gt_frame.size())
    return SeqmapLayout::kLastFrameIndex;
  for (std::size_t i = 0; i < as_last_index.size(); ++i)
    if (max_gt_frame[i] != as_last_index[i].first_frame + as_last_index[i].last_frame - 1)
      return SeqmapLayout::kLastFrameIndex;
  return SeqmapLayout::kFrameCount;
}

}  // namespace slammot::eval
