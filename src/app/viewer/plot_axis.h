#pragma once
// Where the convergence plot's decade labels go: one per grid line where it fits, never one over
// another (ten decades in an 80-pixel plot once drew 1e1 over 1e0). Plain arithmetic, apart from
// ImGui, so that tests can check the layout.

#include <vector>

namespace radlab {

struct DecadeLabel {
  int decade = 0;    // the label reads 1e<decade>
  float line_y = 0;  // the grid line's y, pixels from the plot's top
  float text_y = 0;  // the label's top
};

// Decades y_max down to y_min (y_max > y_min) spread over [pad, height − pad]; each label a line
// of text_height pixels centred on its grid line, moved inside the plot at the top and bottom; a
// label that would overlap the one above it is left out. The top decade always has one.
std::vector<DecadeLabel> decade_labels(int y_min, int y_max, float height, float pad,
                                       float text_height);

}  // namespace radlab
