// The convergence plot's decade labels: never one over another, each beside its own grid line,
// inside the plot, and as many as fit.

#include "app/viewer/plot_axis.h"

#include <gtest/gtest.h>

namespace radlab {
namespace {

constexpr float kHeight = 80.0f, kPad = 4.0f, kText = 13.0f;

void expect_well_laid_out(const std::vector<DecadeLabel>& labels, int y_min, int y_max) {
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels.front().decade, y_max);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const DecadeLabel& l = labels[i];
    EXPECT_GE(l.decade, y_min);
    EXPECT_GE(l.text_y, 0.0f);
    EXPECT_LE(l.text_y + kText, kHeight);
    // Beside its own line.
    EXPECT_LE(l.text_y, l.line_y) << l.decade;
    EXPECT_GE(l.text_y + kText, l.line_y) << l.decade;
    if (i > 0) {
      EXPECT_LT(l.decade, labels[i - 1].decade);
      EXPECT_GE(l.text_y, labels[i - 1].text_y + kText)
          << "1e" << l.decade << " overlaps 1e" << labels[i - 1].decade;
    }
  }
}

TEST(PlotAxis, TwoDecadesLabelBoth) {
  const auto labels = decade_labels(-1, 1, kHeight, kPad, kText);
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_FLOAT_EQ(labels[0].line_y, kPad);
  EXPECT_FLOAT_EQ(labels[2].line_y, kHeight - kPad);
  EXPECT_FLOAT_EQ(labels[1].text_y, kHeight / 2 - kText / 2);  // centred on its line
  EXPECT_FLOAT_EQ(labels[2].text_y, kHeight - kText);          // the bottom one pushed inside
  expect_well_laid_out(labels, -1, 1);
}

// Ten decades in 80 pixels drew 1e1 over 1e0: now every second or third is labelled, none
// overlapping, for every span a solve's history can have.
TEST(PlotAxis, ManyDecadesNeverOverlap) {
  for (int y_min = -9; y_min <= 0; ++y_min) {
    for (int y_max = y_min + 1; y_max <= 3; ++y_max) {
      SCOPED_TRACE(::testing::Message() << y_min << ".." << y_max);
      const auto labels = decade_labels(y_min, y_max, kHeight, kPad, kText);
      expect_well_laid_out(labels, y_min, y_max);
      // At most one line of text per label, so about height / text rows; at least a third.
      const float rows = (kHeight - 2 * kPad) / kText;
      EXPECT_GE(static_cast<float>(labels.size()), std::min<float>(y_max - y_min + 1, rows / 3));
    }
  }
}

TEST(PlotAxis, AnEmptyRangeHasNoLabels) {
  EXPECT_TRUE(decade_labels(0, 0, kHeight, kPad, kText).empty());
}

}  // namespace
}  // namespace radlab
