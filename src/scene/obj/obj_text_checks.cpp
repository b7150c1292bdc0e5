// The OBJ loader's checks on raw text, before tinyobjloader sees it.

#include <cctype>
#include <cstddef>
#include <string_view>

#include "scene/obj/obj_model.h"

namespace radlab {
namespace {

// More materials than any real library has, few enough that tinyobjloader's ~1 KiB a material
// stays small.
constexpr std::size_t kMaxMaterials = 16384;

// tinyobjloader accumulates a number's decimal exponent in an int, checking for overflow one
// digit too late: "1e2147483649" overflows it (undefined behaviour). Ten significant digits
// are refused; nine give an infinity, which the finite checks catch.
constexpr std::size_t kMaxExponentDigits = 9;

constexpr std::size_t kMaxCorners = 255;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view first_token(std::string_view line) {
  std::size_t start = 0;
  while (start < line.size() && is_space(line[start])) ++start;
  std::size_t end = start;
  while (end < line.size() && !is_space(line[end])) ++end;
  return line.substr(start, end - start);
}

std::size_t token_count(std::string_view line) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size()) break;
    ++n;
    while (i < line.size() && !is_space(line[i])) ++i;
  }
  return n;
}

// True when the line holds a number like 1e+0000123456789 (leading zeros do not count).
bool has_overlong_exponent(std::string_view line) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    if ((line[i] != 'e' && line[i] != 'E') ||
        !(std::isdigit(static_cast<unsigned char>(line[i - 1])) || line[i - 1] == '.')) {
      continue;
    }
    std::size_t j = i + 1;
    if (j < line.size() && (line[j] == '+' || line[j] == '-')) ++j;
    while (j < line.size() && line[j] == '0') ++j;
    std::size_t digits = 0;
    while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j, ++digits;
    if (digits > kMaxExponentDigits) return true;
  }
  return false;
}

// Where the line that starts at `start` ends, and where the next one begins. tinyobjloader ends
// a line at "\n", "\r\n" or a lone "\r" (its safeGetline), and these checks must see the lines
// it parses: a "vw" or a face of 300 corners after a lone "\r" had passed them unseen (the
// fuzzer's find: a skin weight's joint of 1e38 converted to int).
struct LineSpan {
  std::size_t end, next;
};

LineSpan line_at(std::string_view text, std::size_t start) {
  const std::size_t end = text.find_first_of("\r\n", start);
  if (end == std::string_view::npos) return {text.size(), text.size()};
  std::size_t next = end + 1;
  if (text[end] == '\r' && next < text.size() && text[next] == '\n') ++next;
  return {end, next};
}

// Calls visit(line, line_number) for each line, without its line ending.
template <typename Visit>
void for_each_line(const std::string& text, Visit visit) {
  std::size_t number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const LineSpan span = line_at(text, start);
    visit(std::string_view(text).substr(start, span.end - start), ++number);
    start = span.next;
  }
}

void check_exponent(std::string_view line, std::size_t number, const std::string& what,
                    const ObjReport& report) {
  if (has_overlong_exponent(line)) {
    report.fail(what + " line " + std::to_string(number) + ": a number's exponent has more than " +
                std::to_string(kMaxExponentDigits) + " digits");
  }
}

}  // namespace

void check_obj_text(const std::string& text, const LoadLimits& limits, const ObjReport& report) {
  if (text.empty()) report.fail("file is empty");
  std::size_t vertices = 0, normals = 0, texcoords = 0, faces = 0, triangles = 0;
  // Each vertex costs a few dozen bytes once parsed, and a real file uses its vertices.
  const std::size_t max_vertices = 3 * limits.max_triangles + 3;
  for_each_line(text, [&](std::string_view line, std::size_t number) {
    const std::string_view keyword = first_token(line);
    if (keyword.empty() || keyword[0] == '#') return;
    if (keyword == "v") {
      ++vertices;
    } else if (keyword == "vn") {
      ++normals;
    } else if (keyword == "vt") {
      ++texcoords;
    } else if (keyword == "f") {
      ++faces;
      const std::size_t corners = token_count(line) - 1;
      // tinyobjloader counts a face's corners in a byte.
      if (corners > kMaxCorners) {
        report.fail("the .obj line " + std::to_string(number) + ": a face of " +
                    std::to_string(corners) + " corners (at most " + std::to_string(kMaxCorners) +
                    ")");
      }
      if (corners >= 3) triangles += corners - 2;
      if (triangles > limits.max_triangles) {
        report.fail("more than " + std::to_string(limits.max_triangles) +
                    " triangles, over the limit");
      }
      return;  // indices only, which tinyobjloader reads with atoi
    } else if (keyword == "o" || keyword == "g" || keyword == "usemtl" || keyword == "mtllib") {
      return;  // names, not numbers
    }
    if (vertices > max_vertices || normals > max_vertices || texcoords > max_vertices) {
      report.fail("more than " + std::to_string(max_vertices) +
                  " vertices, normals or texture coordinates, over the limit");
    }
    check_exponent(line, number, "the .obj", report);
  });
  if (vertices == 0 && faces == 0) report.fail("not an OBJ file (no vertices and no faces)");
}

void check_mtl_text(const std::string& text, const std::string& what, const ObjReport& report,
                    std::size_t* materials) {
  for_each_line(text, [&](std::string_view line, std::size_t number) {
    const std::string_view keyword = first_token(line);
    if (keyword.empty() || keyword[0] == '#') return;
    if (keyword == "newmtl") {
      if (++*materials > kMaxMaterials) {
        report.fail(what + ": more than " + std::to_string(kMaxMaterials) +
                    " materials in all, over the limit");
      }
      return;
    }
    check_exponent(line, number, what, report);
  });
}

std::string obj_text_for_parser(const std::string& text) {
  std::string out = text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
  for (std::size_t start = 0; start < out.size();) {
    const LineSpan span = line_at(out, start);
    std::size_t k = start;
    while (k < span.end && is_space(out[k])) ++k;
    if (k + 2 < span.end && out[k] == 'v' && out[k + 1] == 'w' && is_space(out[k + 2]))
      out[k] = '#';
    start = span.next;
  }
  return out;
}

}  // namespace radlab
