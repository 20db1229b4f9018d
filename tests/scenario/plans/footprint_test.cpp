// Footprints of objects on the table: a knife fits beside a plate in its seat region.
#include "scenario/plans/footprint.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace autoexp::scenario;
using namespace autoexp::scenario::plans;

namespace {
const KnowledgeBase& kb() {
  static const KnowledgeBase k = KnowledgeBase::load(KnowledgeBase::default_dir());
  return k;
}
}  // namespace

TEST_CASE("footprint: a knife lying along the seat fits in the left region beside a plate",
          "[plans][footprint]") {
  // Seat frame: the plate at the centre, the knife's region y 0.17..0.26 (seat_places.yaml).
  const Footprint plate = footprint_of(kb(), "plate", 0, 0, 0.3);
  CHECK(plate.round);
  const Footprint knife = footprint_of(kb(), "butter_knife", 0, 0.18, 0.0);
  CHECK_FALSE(knife.round);
  CHECK_FALSE(too_close(plate, knife, 0.02));
  // Pointing at the plate it reaches into it.
  CHECK(too_close(plate, footprint_of(kb(), "butter_knife", 0, 0.18, M_PI / 2), 0.02));
  // The margin counts: 0.12 (plate) + 0.013 (half the knife's width) + 0.05 > 0.18.
  CHECK(too_close(plate, knife, 0.05));
}

TEST_CASE("footprint: round objects keep their disc whatever their yaw", "[plans][footprint]") {
  // A cup behind-right of a plate (its region's middle), the plate turned 45 degrees: its
  // bounding square's corner would reach the cup, the plate does not.
  const Footprint plate = footprint_of(kb(), "plate", 0, 0, M_PI / 4);
  const Footprint cup = footprint_of(kb(), "cup", 0.13, -0.2, 0.0);
  CHECK_FALSE(too_close(plate, cup, 0.02));
  // Two bowls side by side: discs of radius 0.072.
  const Footprint a = footprint_of(kb(), "bowl", 0, 0, 0.0);
  CHECK_FALSE(too_close(a, footprint_of(kb(), "bowl", 0.16, 0, 1.0), 0.01));
  CHECK(too_close(a, footprint_of(kb(), "bowl", 0.15, 0, 1.0), 0.01));
  CHECK(too_close(a, footprint_of(kb(), "bowl", 0.1, 0.1, 0.0), 0.0));
}

TEST_CASE("footprint: what is put down on a newspaper stands wholly on it", "[plans][footprint]") {
  CHECK(can_be_stood_upon(kb().object_type("newspaper")));
  CHECK_FALSE(can_be_stood_upon(kb().object_type("plate")));  // flat, but tableware
  CHECK_FALSE(can_be_stood_upon(kb().object_type("vase")));
  // The newspaper (0.3 x 0.22 m) turned a quarter: 0.22 along x, 0.3 along y.
  const Footprint paper = footprint_of(kb(), "newspaper", 0, 0, M_PI / 2);
  // A cup (radius 0.04): its disc inside, or over an edge.
  CHECK(stands_on(footprint_of(kb(), "cup", 0.06, 0.10, 0.0), paper));
  CHECK_FALSE(stands_on(footprint_of(kb(), "cup", 0.08, 0.0, 0.0), paper));
  CHECK_FALSE(stands_on(footprint_of(kb(), "cup", 0.0, 0.12, 0.0), paper));
  // A plate (0.24 m across) never fits on it; a knife (0.19 m) along either side does.
  CHECK_FALSE(stands_on(footprint_of(kb(), "plate", 0.0, 0.0, 0.0), paper));
  CHECK(stands_on(footprint_of(kb(), "butter_knife", 0.0, 0.0, 0.0), paper));
  CHECK(stands_on(footprint_of(kb(), "butter_knife", 0.0, 0.0, M_PI / 2), paper));
  CHECK_FALSE(stands_on(footprint_of(kb(), "butter_knife", 0.05, 0.0, 0.0), paper));
}
