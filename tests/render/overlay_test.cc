// Label placement (internal to render/): markers' labels never overlap each
// other or the overlay panels, and stay in the frame.
#include <gtest/gtest.h>

#include "overlay.h"

namespace naobox::render::internal {
namespace {

constexpr int kWidth = 640, kHeight = 480;

LabelRequest At(double x, double y, int width = 60, int height = 14) {
  return LabelRequest{Eigen::Vector2d(x, y), 4.0, width, height};
}

void ExpectDisjointAndInside(const std::vector<std::optional<LabelRect>>& placed,
                             const std::vector<LabelRect>& reserved, int width, int height) {
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i]) continue;
    EXPECT_TRUE(placed[i]->Inside(width, height)) << i;
    for (const LabelRect& r : reserved) EXPECT_FALSE(placed[i]->Overlaps(r)) << i;
    for (std::size_t j = 0; j < i; ++j) {
      if (placed[j]) {
        EXPECT_FALSE(placed[i]->Overlaps(*placed[j])) << i << " " << j;
      }
    }
  }
}

TEST(PlaceLabels, LabelsOfOnePointStackBesideIt) {
  // Five hits at the same contact point: right, left, then stacked on the right.
  const std::vector<LabelRequest> wanted(5, At(300, 200));
  const auto placed = PlaceLabels(wanted, {}, {}, kWidth, kHeight, 1);
  ASSERT_EQ(placed.size(), wanted.size());
  for (const auto& p : placed) ASSERT_TRUE(p.has_value());
  EXPECT_EQ(placed[0]->x, 300 + 4 + 4);            // right of the disc, past the gap
  EXPECT_EQ(placed[0]->y, 200 - 7);                // centred on the marker
  EXPECT_EQ(placed[1]->x + placed[1]->width, 292);  // then on the left
  EXPECT_EQ(placed[2]->x, placed[0]->x);
  EXPECT_EQ(placed[2]->y, placed[0]->y + 14 + 2);  // one label and a spacing below
  EXPECT_EQ(placed[3]->y, placed[0]->y - 14 - 2);  // ... and above
  ExpectDisjointAndInside(placed, {}, kWidth, kHeight);
  for (const auto& p : placed) EXPECT_NEAR(p->y, 200, 3 * 16);  // close to the point
}

TEST(PlaceLabels, LabelsKeepOffThePanelsAndInTheFrame) {
  const std::vector<LabelRect> panels{{0, 0, 200, 40}, {540, 0, 100, 20}};
  const std::vector<LabelRequest> wanted{At(10, 5), At(630, 470), At(639, 0), At(0, 479), At(150, 20)};
  const auto placed = PlaceLabels(wanted, panels, {}, kWidth, kHeight, 1);
  for (const auto& p : placed) ASSERT_TRUE(p.has_value());
  ExpectDisjointAndInside(placed, panels, kWidth, kHeight);
}

TEST(PlaceLabels, LabelsAvoidMarkerDiscsWhereTheyCan) {
  // A second marker sits where the first label would go.
  const std::vector<LabelRect> discs{{295, 195, 11, 11}, {310, 195, 11, 11}};
  const auto placed = PlaceLabels({At(300, 200)}, {}, discs, kWidth, kHeight, 1);
  ASSERT_TRUE(placed[0].has_value());
  EXPECT_FALSE(placed[0]->Overlaps(discs[0]));
  EXPECT_FALSE(placed[0]->Overlaps(discs[1]));
}

TEST(PlaceLabels, AFullImageLeavesLabelsOutRatherThanOverlap) {
  // 40 labels of 60 x 14 in a 128 x 64 image: at most 2 x 4 fit.
  const std::vector<LabelRequest> wanted(40, At(64, 32));
  const auto placed = PlaceLabels(wanted, {}, {}, 128, 64, 1);
  int shown = 0;
  for (const auto& p : placed) shown += p.has_value() ? 1 : 0;
  EXPECT_GE(shown, 4);
  EXPECT_LE(shown, 8);
  ExpectDisjointAndInside(placed, {}, 128, 64);
  // A label wider than the image is left out.
  EXPECT_FALSE(PlaceLabels({At(10, 10, 200)}, {}, {}, 128, 64, 1)[0].has_value());
}

TEST(PlaceLabels, BoxesOverlapOnlyWhenTheyShareArea) {
  const LabelRect a{0, 0, 10, 10};
  EXPECT_TRUE(a.Overlaps({5, 5, 10, 10}));
  EXPECT_FALSE(a.Overlaps({10, 0, 10, 10}));  // touching edges
  EXPECT_FALSE(a.Overlaps({0, 10, 10, 10}));
  EXPECT_TRUE(a.Inside(10, 10));
  EXPECT_FALSE(a.Inside(9, 10));
  EXPECT_FALSE(LabelRect({-1, 0, 5, 5}).Inside(10, 10));
}

}  // namespace
}  // namespace naobox::render::internal
