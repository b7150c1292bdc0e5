#include "raytrace/trace_params.h"

namespace radlab {

const char* diffuse_mode_name(DiffuseMode mode) {
  switch (mode) {
    case DiffuseMode::radiosity:
      return "radiosity";
    case DiffuseMode::gouraud:
      return "gouraud";
    case DiffuseMode::direct:
      return "direct";
    case DiffuseMode::gather:
      return "gather";
  }
  return "?";
}

bool parse_diffuse_mode(const std::string& text, DiffuseMode* mode) {
  if (text == "radiosity")
    *mode = DiffuseMode::radiosity;
  else if (text == "gouraud")
    *mode = DiffuseMode::gouraud;
  else if (text == "direct")
    *mode = DiffuseMode::direct;
  else if (text == "gather")
    *mode = DiffuseMode::gather;
  else
    return false;
  return true;
}

}  // namespace radlab
