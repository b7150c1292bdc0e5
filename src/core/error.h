#pragma once

#include <stdexcept>
#include <string>

namespace radlab {

// The one exception type of radlab. It is thrown only at I/O boundaries (reading a scene,
// reading or writing an image, creating a GL context) and caught in app, which prints
// "error: SUBJECT: what is wrong" and exits 1. SUBJECT is the file, or the facility that failed
// ("OSMesa", "GLFW"). Computations inside the libraries use assertions instead.
class Error : public std::runtime_error {
 public:
  Error(std::string subject, const std::string& what)
      : std::runtime_error(what), subject_(std::move(subject)) {}

  const std::string& subject() const { return subject_; }

 private:
  std::string subject_;
};

// `text` made safe to print as part of one terminal line: control characters (a newline or a
// terminal escape in a name from a hostile file) become '?'. Applied where messages are printed.
inline std::string printable(std::string text) {
  for (char& c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) c = '?';
  }
  return text;
}

}  // namespace radlab
