// Palm detector anchors against the SSD anchor maths written out per row: the 24x24 map
// (stride 8) holds rows 0..1151 with 2 anchors per cell, the 12x12 map (the three stride-16
// layers merged) rows 1152..2015 with 6 per cell; every centre is ((x + 0.5) / m, (y + 0.5) / m).

#include "pipeline/hand/palm_anchors.hpp"

#include <CppUTest/TestHarness.h>

using ace::hand::kPalmAnchorCount;
using ace::hand::palm_anchors;

namespace {

struct AnchorExpected {
  double x;
  double y;
};

AnchorExpected expected_centre(std::size_t row) {
  if (row < 24 * 24 * 2) {
    const std::size_t cell = row / 2;
    return {(static_cast<double>(cell % 24) + 0.5) / 24,
            (static_cast<double>(cell / 24) + 0.5) / 24};
  }
  const std::size_t cell = (row - 24 * 24 * 2) / 6;
  return {(static_cast<double>(cell % 12) + 0.5) / 12, (static_cast<double>(cell / 12) + 0.5) / 12};
}

}  // namespace

TEST_GROUP(PalmAnchors){};

TEST(PalmAnchors, CountIs2016) {
  LONGS_EQUAL(2016, kPalmAnchorCount);
  LONGS_EQUAL(24 * 24 * 2 + 12 * 12 * 6, palm_anchors().size());
}

TEST(PalmAnchors, EveryRowMatchesTheGridFormula) {
  const auto& a = palm_anchors();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const AnchorExpected e = expected_centre(i);
    DOUBLES_EQUAL(e.x, a[i].x, 1e-6);
    DOUBLES_EQUAL(e.y, a[i].y, 1e-6);
  }
}

TEST(PalmAnchors, HandPickedRows) {
  const auto& a = palm_anchors();
  // First cell of the 24 map, twice; then the second cell along x.
  DOUBLES_EQUAL(0.5 / 24, a[0].x, 1e-7);
  DOUBLES_EQUAL(0.5 / 24, a[0].y, 1e-7);
  DOUBLES_EQUAL(0.5 / 24, a[1].x, 1e-7);
  DOUBLES_EQUAL(1.5 / 24, a[2].x, 1e-7);
  DOUBLES_EQUAL(0.5 / 24, a[2].y, 1e-7);
  // Row 48 starts the second row of cells.
  DOUBLES_EQUAL(0.5 / 24, a[48].x, 1e-7);
  DOUBLES_EQUAL(1.5 / 24, a[48].y, 1e-7);
  // Last of the 24 map, first and last of the 12 map.
  DOUBLES_EQUAL(23.5 / 24, a[1151].x, 1e-7);
  DOUBLES_EQUAL(23.5 / 24, a[1151].y, 1e-7);
  for (std::size_t i = 1152; i < 1158; ++i) {
    DOUBLES_EQUAL(0.5 / 12, a[i].x, 1e-7);
    DOUBLES_EQUAL(0.5 / 12, a[i].y, 1e-7);
  }
  DOUBLES_EQUAL(1.5 / 12, a[1158].x, 1e-7);
  DOUBLES_EQUAL(11.5 / 12, a[2015].x, 1e-7);
  DOUBLES_EQUAL(11.5 / 12, a[2015].y, 1e-7);
}
