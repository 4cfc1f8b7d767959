#include "shard/preprocessor/ply_file_check.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace shard {

namespace {

/// The size in bytes of a PLY scalar type, 0 for a name that is none.
std::size_t ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

/// A property of an ASCII file's element: a scalar, or a list whose length is of `size` bytes.
struct AsciiProperty {
  bool list = false;
  std::size_t size = 0;  ///< of the list's length type
  bool is_signed = false;
  std::string name;
};

/// An element of the header of an ASCII file.
struct AsciiElement {
  std::string name;
  std::size_t count = 0;
  int line = 0;  ///< its header line
  std::vector<AsciiProperty> properties;
};

/// Whether the word is a number strtod reads whole.
bool is_number(const std::string& word) {
  char* end = nullptr;
  (void)std::strtod(word.c_str(), &end);
  return !word.empty() && end == word.c_str() + word.size();
}

/// The word as a whole number ("12", "+12", "-3"), false when it is none or out of int64's range.
bool whole_number(const std::string& word, long long& value) {
  std::size_t k = word[0] == '+' || word[0] == '-' ? 1 : 0;
  if (k == word.size() || word.size() - k > 18) return false;
  for (std::size_t j = k; j < word.size(); ++j)
    if (word[j] < '0' || word[j] > '9') return false;
  value = std::stoll(word);
  return true;
}

/// The words of the line (separated by blanks), into words (its strings reused).
void split_words(const std::string& line, std::vector<std::string>& words) {
  words.clear();
  const auto blank = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  };
  for (std::size_t k = 0; k < line.size();) {
    while (k < line.size() && blank(line[k]))
      ++k;
    const std::size_t start = k;
    while (k < line.size() && !blank(line[k]))
      ++k;
    if (k > start) words.emplace_back(line, start, k - start);
  }
}

/// The body of an ASCII file (after end_header, whose next line is `first_line`): each element
/// on a line of its own (blank lines skipped), with exactly the numbers its properties take.
/// CGAL reads the numbers one after the other and resizes each list to the length it reads, so
/// a damaged length made it allocate by it (a negative one turned into 2^64 - 1) or read the next
/// elements' numbers as the list's, and an index out of range or negative named no line.
std::string ascii_body_problem(std::istream& in, int first_line,
                               const std::vector<AsciiElement>& elements) {
  std::size_t vertices = 0;
  for (const AsciiElement& element : elements)
    if (element.name == "vertex") vertices = element.count;
  std::string line;
  std::vector<std::string> words;
  int number = first_line - 1;
  for (const AsciiElement& element : elements) {
    const bool face = element.name == "face";
    for (std::size_t k = 0; k < element.count; ++k) {
      const auto item = [&] {
        return " (" + element.name + " " + std::to_string(k) + " of header line " +
               std::to_string(element.line) + ")";
      };
      words.clear();
      while (words.empty()) {
        if (!std::getline(in, line)) return "PLY ends before" + item() + " (truncated)";
        ++number;
        split_words(line, words);
      }
      const auto at = [&] { return "PLY line " + std::to_string(number) + item(); };
      std::size_t w = 0;
      for (const AsciiProperty& property : element.properties) {
        if (w == words.size()) return at() + " ends before its property " + property.name;
        if (!property.list) {
          if (!is_number(words[w]))
            return at() + " has '" + words[w] + "' for its property " + property.name +
                   ", not a number";
          ++w;
          continue;
        }
        long long length = 0;
        if (!whole_number(words[w], length))
          return at() + " has '" + words[w] + "' for the length of its list " + property.name +
                 ", not a whole number";
        if (length < 0)
          return at() + " has a list " + property.name + " of negative length " + words[w];
        const int bits = 8 * static_cast<int>(property.size) - (property.is_signed ? 1 : 0);
        if (bits < 63 && length >= (1LL << bits))
          return at() + " has a list " + property.name + " of " + words[w] +
                 " items, more than its length type holds";
        ++w;
        const std::size_t left = words.size() - w;
        if (static_cast<unsigned long long>(length) > left)
          return at() + " has a list " + property.name + " of " + words[w - 1] + " items, but " +
                 std::to_string(left) + " numbers follow it";
        const bool indices =
            face && (property.name == "vertex_indices" || property.name == "vertex_index");
        for (long long j = 0; j < length; ++j, ++w) {
          long long index = 0;
          if (indices) {
            if (!whole_number(words[w], index) || index < 0 ||
                static_cast<unsigned long long>(index) >= vertices)
              return at() + " has vertex index '" + words[w] + "', not one of the " +
                     std::to_string(vertices) + " vertices (0 to " +
                     std::to_string(vertices == 0 ? 0 : vertices - 1) + ")";
          } else if (!is_number(words[w])) {
            return at() + " has '" + words[w] + "' in its list " + property.name + ", not a number";
          }
        }
      }
      if (w != words.size())
        return at() + " has " + std::to_string(words.size()) + " numbers, " +
               std::to_string(words.size() - w) + " more than its properties take";
    }
  }
  return {};
}

}  // namespace

std::string ply_file_problem(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  // A property before any element line first, whatever else the header breaks.
  bool element_seen = false;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "element") element_seen = true;
    if (keyword == "property" && !element_seen)
      return "PLY header line " + std::to_string(number) + " is a property before any element";
  }
  in.clear();
  in.seekg(0);
  bool binary = false;
  bool big_endian = false;
  /// A property: a scalar of `size` bytes, or a list whose length is a `size`-byte integer
  /// (`is_signed`) followed by that many items of `item` bytes.
  struct Property {
    std::size_t size = 0;
    std::size_t item = 0;  ///< 0 for a scalar
    bool is_signed = false;
    std::string name;
  };
  struct Element {
    std::string name;
    std::size_t count = 0;
    std::size_t bytes = 0;  ///< the fewest bytes one takes in the file
    int line = 0;
    bool properties = false;
    std::vector<Property> layout;
  };
  std::vector<Element> elements;
  const auto at = [](int number) { return "PLY header line " + std::to_string(number) + " "; };
  int number = 1;
  bool ended = false;
  for (; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream stream(line);
    std::vector<std::string> words;
    for (std::string word; stream >> word;)
      words.push_back(word);
    const std::string keyword = words.empty() ? "" : words[0];
    if (number == 1) {
      if (keyword != "ply") return at(number) + "is not 'ply'";
      continue;
    }
    if (keyword == "end_header") {
      ended = true;
      break;
    }
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (words.size() != 3 || (words[1] != "ascii" && words[1] != "binary_little_endian" &&
                                words[1] != "binary_big_endian"))
        return at(number) + "is not 'format ascii|binary_little_endian|binary_big_endian 1.0'";
      binary = words[1] != "ascii";
      big_endian = words[1] == "binary_big_endian";
      continue;
    }
    if (keyword == "element") {
      const std::string count = words.size() == 3 ? words[2] : "";
      if (count.empty() || count.size() > 18 ||
          !std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return at(number) + "is not 'element NAME COUNT' with a whole number COUNT";
      elements.push_back({words[1], std::stoull(count), 0, number, false, {}});
      continue;
    }
    if (keyword == "property") {
      if (elements.empty()) return at(number) + "is a property before any element";
      Element& element = elements.back();
      element.properties = true;
      if (words.size() == 5 && words[1] == "list" && ply_type_size(words[2]) > 0 &&
          ply_type_size(words[3]) > 0) {
        element.bytes += binary ? ply_type_size(words[2]) : 2;  // the list's length, at least
        element.layout.push_back({ply_type_size(words[2]), ply_type_size(words[3]),
                                  words[2].find('u') == std::string::npos, words[4]});
      } else if (words.size() == 3 && ply_type_size(words[1]) > 0) {
        element.bytes += binary ? ply_type_size(words[1]) : 2;  // "0 " in ASCII
        element.layout.push_back({ply_type_size(words[1]), 0, false, words[2]});
      } else {
        return at(number) + "is not 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'";
      }
      continue;
    }
    return at(number) +
           "starts with none of element, property, comment, obj_info, format, end_header";
  }
  if (!ended) return "the PLY header has no end_header line";
  std::error_code error;
  const auto size = std::filesystem::file_size(file, error);
  const std::streamoff start = in.tellg();
  const std::size_t left = error || start < 0 ? 0 : size - static_cast<std::size_t>(start) + 1;
  for (const Element& element : elements) {
    if (element.count == 0) continue;
    if (!element.properties)
      return at(element.line) + "is an element of " + std::to_string(element.count) +
             " with no property";
    if (element.count > left / element.bytes)
      return at(element.line) + "claims " + std::to_string(element.count) +
             " elements, more than the " + std::to_string(left - 1) +
             " bytes after the header can hold (truncated?)";
  }
  if (!binary) {
    std::vector<AsciiElement> ascii;
    for (const Element& element : elements) {
      AsciiElement& e = ascii.emplace_back();
      e.name = element.name;
      e.count = element.count;
      e.line = element.line;
      for (const Property& property : element.layout)
        e.properties.push_back(
            {property.item != 0, property.size, property.is_signed, property.name});
    }
    return ascii_body_problem(in, number + 1, ascii);
  }
  // A binary file's lists: each length read as CGAL will read it, and checked against the bytes
  // left before CGAL allocates or loops by it (a damaged length: out of memory, fuzz_mesh_ply).
  std::vector<unsigned char> body((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  std::size_t at_byte = 0;
  for (const Element& element : elements)
    for (std::size_t k = 0; k < element.count; ++k)
      for (const Property& property : element.layout) {
        if (body.size() - at_byte < property.size)
          return "PLY ends inside element " + std::to_string(k) + " of header line " +
                 std::to_string(element.line) + " (truncated)";
        if (property.item == 0) {
          at_byte += property.size;
          continue;
        }
        std::uint64_t length = 0;
        for (std::size_t b = 0; b < property.size; ++b) {
          const std::size_t byte = big_endian ? b : property.size - 1 - b;
          length = (length << 8) | body[at_byte + byte];
        }
        at_byte += property.size;
        if (property.is_signed && (length >> (8 * property.size - 1)) != 0)
          return "PLY element " + std::to_string(k) + " of header line " +
                 std::to_string(element.line) + " has a list of negative length";
        if (length > (body.size() - at_byte) / property.item)
          return "PLY element " + std::to_string(k) + " of header line " +
                 std::to_string(element.line) + " has a list of " + std::to_string(length) +
                 " items, more than the " + std::to_string(body.size() - at_byte) +
                 " bytes left can hold";
        at_byte += length * property.item;
      }
  return {};
}

}  // namespace shard
