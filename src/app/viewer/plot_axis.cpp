#include "app/viewer/plot_axis.h"

#include <algorithm>

namespace radlab {

std::vector<DecadeLabel> decade_labels(int y_min, int y_max, float height, float pad,
                                       float text_height) {
  std::vector<DecadeLabel> labels;
  if (y_max <= y_min) return labels;
  const float span = height - 2 * pad;
  float free_from = 0.0f;  // the first row below the last label drawn
  for (int decade = y_max; decade >= y_min; --decade) {
    DecadeLabel l;
    l.decade = decade;
    l.line_y = pad + span * static_cast<float>(y_max - decade) / static_cast<float>(y_max - y_min);
    // Centred on its line (the labels sit beside the plot), pushed inside at the ends.
    l.text_y = std::clamp(l.line_y - text_height / 2, 0.0f, height - text_height);
    if (l.text_y < free_from) continue;
    free_from = l.text_y + text_height;
    labels.push_back(l);
  }
  return labels;
}

}  // namespace radlab
