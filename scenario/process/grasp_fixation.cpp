// Weld-based grasp fixation with a both-fingers-touch condition.
#include "scenario/process/grasp_fixation.h"

#include <stdexcept>

namespace autoexp::scenario {
namespace {
bool below(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == ancestor) return true;
  return false;
}
}  // namespace

FingerContacts finger_contacts(const mjModel* m, const mjData* d, const planner::ArmModel& arm,
                               int body) {
  FingerContacts result;
  result.fingers = static_cast<int>(arm.finger_bodies.size());
  for (int finger : arm.finger_bodies) {
    bool touching = false;
    for (int i = 0; i < d->ncon && !touching; ++i) {
      const mjContact& c = d->contact[i];
      if (c.dist > 0.001) continue;  // within margin but not touching
      const int b1 = m->geom_bodyid[c.geom1];
      const int b2 = m->geom_bodyid[c.geom2];
      touching = (b1 == finger && below(m, b2, body)) || (b2 == finger && below(m, b1, body));
    }
    result.touching += touching ? 1 : 0;
  }
  return result;
}

void weld_to_hand(mjModel* m, const mjData* d, const planner::ArmModel& arm, int body) {
  if (arm.grasp_weld < 0) throw std::logic_error("weld_to_hand: the arm has no grasp weld");
  const int e = arm.grasp_weld;
  const int hand = m->eq_obj1id[e];
  m->eq_obj2id[e] = body;
  // eq_data: anchor(3), relpos(3) = body in hand frame, relquat(4) = q_hand⁻¹·q_body, torquescale.
  mjtNum* data = m->eq_data + e * mjNEQDATA;
  mju_zero3(data);
  mjtNum delta[3];
  mju_sub3(delta, d->xpos + 3 * body, d->xpos + 3 * hand);
  mju_mulMatTVec(data + 3, d->xmat + 9 * hand, delta, 3, 3);
  mjtNum inverse[4];
  mju_negQuat(inverse, d->xquat + 4 * hand);
  mju_mulQuat(data + 6, inverse, d->xquat + 4 * body);
  data[10] = 1.0;
  m->eq_active[e] = 1;
}

void release_weld(mjModel* m, const planner::ArmModel& arm) {
  if (arm.grasp_weld >= 0) m->eq_active[arm.grasp_weld] = 0;
}

bool welded(const mjModel* m, const planner::ArmModel& arm, int body) {
  return arm.grasp_weld >= 0 && m->eq_active[arm.grasp_weld] != 0 &&
         m->eq_obj2id[arm.grasp_weld] == body;
}

}  // namespace autoexp::scenario
