#include "shard/preprocessor/off_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <system_error>

#include "shard/preprocessor/geometry_error.hpp"

namespace shard {

namespace {

/// The fewest bytes a vertex line ("0 0 0\n") and a face line ("0\n") take: a count larger than
/// the text can hold is refused before anything is allocated for it.
constexpr std::size_t kVertexBytes = 6;
constexpr std::size_t kFaceBytes = 2;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// The lines of the text, one at a time, with comments removed; blank lines skipped.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  /// The next line that holds a word, split into words; false at the end of the text.
  bool next(std::vector<std::string_view>& words) {
    while (position_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', position_), text_.size());
      std::string_view line = text_.substr(position_, end - position_);
      position_ = end + 1;
      ++number_;
      line = line.substr(0, std::min(line.find('#'), line.size()));
      words.clear();
      std::size_t k = 0;
      while (k < line.size()) {
        while (k < line.size() && is_space(line[k]))
          ++k;
        const std::size_t start = k;
        while (k < line.size() && !is_space(line[k]))
          ++k;
        if (k > start) words.push_back(line.substr(start, k - start));
      }
      if (!words.empty()) return true;
    }
    return false;
  }

  /// The number of the line last read (1-based), or of the last line at the end of the text.
  std::size_t number() const { return std::max<std::size_t>(number_, 1); }

  /// How many bytes are left after the line last read.
  std::size_t bytes_left() const { return position_ < text_.size() ? text_.size() - position_ : 0; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t number_ = 0;
};

[[noreturn]] void refuse(std::size_t line, const std::string& problem) {
  throw OffFormatError("line " + std::to_string(line) + ": " + problem);
}

/// "'abc'" for messages, cut to 20 characters, a byte that is not printable ASCII shown as '?'.
std::string quoted(std::string_view word) {
  std::string text = "'";
  for (const char c : word.substr(0, 20))
    text += c >= ' ' && c <= '~' ? c : '?';
  text += word.size() > 20 ? "...'" : "'";
  return text;
}

/// The word as an integer; what it is called and the line go into the refusal of a word that is
/// not an integer or is negative.
std::size_t whole_number(std::string_view word, const std::string& what, std::size_t line) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error == std::errc::result_out_of_range)
    refuse(line, what + " " + quoted(word) + " is too large");
  if (error != std::errc() || end != word.data() + word.size())
    refuse(line, what + " " + quoted(word) + " is not an integer");
  if (value < 0) refuse(line, what + " " + std::to_string(value) + " is negative");
  return static_cast<std::size_t>(value);
}

/// The word as a finite number.
double real_number(std::string_view word, const std::string& what, std::size_t line) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error == std::errc::result_out_of_range)
    refuse(line, what + " " + quoted(word) + " is out of the range of a double");
  if (error != std::errc() || end != word.data() + word.size())
    refuse(line, what + " " + quoted(word) + " is not a number");
  if (!std::isfinite(value)) refuse(line, what + " " + quoted(word) + " is not finite");
  return value;
}

/// Checks the header keyword ([ST][C][N][4][n]OFF) and what follows it on its line; returns the
/// position of the first count in words (words.size() when the counts are on the next line).
std::size_t check_keyword(const std::vector<std::string_view>& words, std::size_t line) {
  std::string_view keyword = words.front();
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    refuse(line, "the file does not start with the OFF keyword (found " + quoted(keyword) + ")");
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  for (const std::string_view option : {"ST", "C", "N"})
    if (prefix.substr(0, option.size()) == option) prefix.remove_prefix(option.size());
  if (prefix.substr(0, 1) == "4")
    refuse(line, quoted(keyword) +
                     " holds homogeneous coordinates (4OFF), which are not read: convert the "
                     "file to OFF with x y z coordinates");
  if (prefix.substr(0, 1) == "n")
    refuse(line, quoted(keyword) +
                     " gives its own dimension (nOFF), which is not read: convert the file to "
                     "3D OFF");
  if (!prefix.empty()) refuse(line, quoted(keyword) + " is not an OFF header keyword");
  if (words.size() > 1 && words[1] == "BINARY")
    refuse(line, "binary OFF is not read: convert the file to ASCII OFF (or to binary STL or PLY)");
  return 1;
}

}  // namespace

OffPolygons parse_off(std::string_view text) {
  Lines lines(text);
  std::vector<std::string_view> words;
  if (!lines.next(words)) refuse(lines.number(), "the file holds no OFF header");
  std::size_t first = check_keyword(words, lines.number());
  if (first == words.size()) {
    if (!lines.next(words))
      refuse(lines.number(), "the file ends before the vertex and face counts");
    first = 0;
  }
  const std::size_t counts_line = lines.number();
  if (words.size() - first < 2)
    refuse(counts_line, "the vertex and face counts are missing (expected 'vertices faces edges')");
  const std::size_t vertices = whole_number(words[first], "the vertex count", counts_line);
  const std::size_t faces = whole_number(words[first + 1], "the face count", counts_line);
  if (words.size() - first > 2) (void)whole_number(words[first + 2], "the edge count", counts_line);
  const std::size_t bytes = lines.bytes_left() + 1;  // the last line needs no newline
  if (vertices > bytes / kVertexBytes || faces > bytes / kFaceBytes ||
      vertices * kVertexBytes + faces * kFaceBytes > bytes)
    refuse(counts_line, "the header claims " + std::to_string(vertices) + " vertices and " +
                            std::to_string(faces) + " faces, more than the " +
                            std::to_string(bytes - 1) + " bytes after it can hold (truncated?)");

  OffPolygons off;
  off.points.reserve(vertices);
  for (std::size_t k = 0; k < vertices; ++k) {
    if (!lines.next(words))
      refuse(lines.number(), "the file ends after " + std::to_string(k) + " of the " +
                                 std::to_string(vertices) +
                                 " vertices its header claims (truncated)");
    const std::size_t line = lines.number();
    if (words.size() < 3)
      refuse(line, "vertex " + std::to_string(k) + " has " + std::to_string(words.size()) +
                       " numbers, not the three coordinates x y z");
    Vec<3> x;
    for (int d = 0; d < 3; ++d)
      x[d] = real_number(words[d], "vertex " + std::to_string(k) + "'s coordinate", line);
    off.points.push_back(x);
  }
  off.faces.reserve(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    if (!lines.next(words))
      refuse(lines.number(), "the file ends after " + std::to_string(f) + " of the " +
                                 std::to_string(faces) + " faces its header claims (truncated)");
    const std::size_t line = lines.number();
    const std::string name = "face " + std::to_string(f);
    const std::size_t corners = whole_number(words[0], name + "'s corner count", line);
    if (corners > words.size() - 1)
      refuse(line, name + " lists " + std::to_string(corners) + " corners, but its line holds " +
                       std::to_string(words.size() - 1) + " numbers after the count");
    std::vector<std::size_t> face(corners);
    for (std::size_t c = 0; c < corners; ++c) {
      face[c] = whole_number(words[c + 1], name + "'s vertex index", line);
      if (face[c] >= vertices)
        refuse(line, name + " has vertex index " + std::to_string(face[c]) + ", but only " +
                         std::to_string(vertices) + " vertices");
    }
    // What follows the indices is the face's colour (COFF or not): not used.
    off.faces.push_back(std::move(face));
  }
  return off;
}

OffPolygons read_off_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GeometryError(file, "cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw GeometryError(file, "cannot read the file");
  try {
    return parse_off(text);
  } catch (const OffFormatError& error) {
    throw GeometryError(file, std::string("cannot read it as OFF: ") + error.what());
  }
}

}  // namespace shard
