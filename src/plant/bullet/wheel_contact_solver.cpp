#include "plant/bullet/wheel_contact_solver.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace wmr {

namespace {

// Bullet adds rolling and spinning friction rows for at most this many points of a manifold.
constexpr int kTorsionalPointsPerManifold = 4;

// Below this |axle x normal|^2 the axle stands on the contact plane (a wheel lying flat) and
// gives no rolling direction.
constexpr btScalar kMinAxleCrossNormal2 = 1e-12;

const btMultiBodyLinkCollider* multibody_side(const btPersistentManifold& manifold, int side) {
  return btMultiBodyLinkCollider::upcast(side == 0 ? manifold.getBody0() : manifold.getBody1());
}

// The multibody link a manifold touches, as its sort key: links in index order, the base (-1)
// first, manifolds without a multibody last.
int link_order(const btPersistentManifold* manifold) {
  const btMultiBodyLinkCollider* a = multibody_side(*manifold, 0);
  const btMultiBodyLinkCollider* b = multibody_side(*manifold, 1);
  if (a && b) return std::min(a->m_link, b->m_link);
  if (a) return a->m_link;
  if (b) return b->m_link;
  return std::numeric_limits<int>::max();
}

// The world axle of the manifold's multibody link, when it turns about a revolute joint.
std::optional<btVector3> wheel_axle(const btPersistentManifold& manifold) {
  for (int side = 0; side < 2; ++side) {
    const btMultiBodyLinkCollider* collider = multibody_side(manifold, side);
    if (!collider || collider->m_link < 0) continue;
    const btMultibodyLink& link = collider->m_multiBody->getLink(collider->m_link);
    if (link.m_jointType != btMultibodyLink::eRevolute) continue;
    return quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_topVec);
  }
  return std::nullopt;
}

}  // namespace

WheelContactSolver::WheelContactSolver(ContactFrame frame, bool warm_start)
    : frame_(frame), warm_start_(warm_start) {}

void WheelContactSolver::convertContacts(btPersistentManifold** manifolds, int manifold_count,
                                         const btContactSolverInfo& info) {
  if (frame_ == ContactFrame::kWorld && !warm_start_) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, manifold_count, info);
    return;
  }
  ordered_.assign(manifolds, manifolds + manifold_count);
  if (frame_ == ContactFrame::kWheel) {
    // The broadphase's order follows the robot's place in the world (left and right wheel swap
    // with the heading); an unconverged solver's result depends on the order of its rows.
    std::stable_sort(ordered_.begin(), ordered_.end(),
                     [](const btPersistentManifold* a, const btPersistentManifold* b) {
                       return link_order(a) < link_order(b);
                     });
  }
  for (btPersistentManifold* manifold : ordered_) {
    if (multibody_side(*manifold, 0) || multibody_side(*manifold, 1)) {
      convert_multibody_manifold(*manifold, info);
    } else {
      convertContact(manifold, info);
    }
  }
  add_joint_rows(info);
}

void WheelContactSolver::convert_multibody_manifold(btPersistentManifold& manifold,
                                                    const btContactSolverInfo& info) {
  int torsional_points_left = kTorsionalPointsPerManifold;
  for (int j = 0; j < manifold.getNumContacts(); ++j) {
    btManifoldPoint& point = manifold.getContactPoint(j);
    if (point.getDistance() > manifold.getContactProcessingThreshold()) {
      // Not solved this step: when it touches again it starts from nothing.
      point.m_appliedImpulse = 0;
      point.m_prevRHS = 0;
      point.m_appliedImpulseLateral1 = 0;
      point.m_appliedImpulseLateral2 = 0;
      continue;
    }
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btScalar relaxation = 0;
    add_normal_row(manifold, point, info, relaxation);
    m_multiBodyNormalContactConstraints[normal_index].m_frictionIndex =
        m_multiBodyFrictionContactConstraints.size();
    set_friction_directions(manifold, point);
    if (torsional_points_left > 0) {
      add_torsional_rows(manifold, point, normal_index, relaxation, info);
      --torsional_points_left;
    }
    add_friction_rows(manifold, point, normal_index, relaxation, info);
  }
}

void WheelContactSolver::add_normal_row(btPersistentManifold& manifold, btManifoldPoint& point,
                                        const btContactSolverInfo& info, btScalar& relaxation) {
  btMultiBodySolverConstraint& row = m_multiBodyNormalContactConstraints.expandNonInitializing();
  row.m_orgConstraint = nullptr;
  row.m_orgDofIndex = -1;
  const btMultiBodyLinkCollider* a = multibody_side(manifold, 0);
  const btMultiBodyLinkCollider* b = multibody_side(manifold, 1);
  // Bullet's own conversion casts the constness away the same way: a solver body is created
  // for a non-multibody side on first use.
  auto* object_a = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* object_b = const_cast<btCollisionObject*>(manifold.getBody1());
  row.m_solverBodyIdA = a ? -1 : getOrInitSolverBody(*object_a, info.m_timeStep);
  row.m_solverBodyIdB = b ? -1 : getOrInitSolverBody(*object_b, info.m_timeStep);
  row.m_multiBodyA = a ? a->m_multiBody : nullptr;
  row.m_multiBodyB = b ? b->m_multiBody : nullptr;
  if (a) row.m_linkA = a->m_link;
  if (b) row.m_linkB = b->m_link;
  row.m_originalContactPoint = &point;
  setupMultiBodyContactConstraint(row, point.m_normalWorldOnB, point.m_appliedImpulse, point, info,
                                  relaxation, false);
  if (warm_start_) warm_start_row(row, point.m_appliedImpulse);
}

void WheelContactSolver::add_torsional_rows(btPersistentManifold& manifold, btManifoldPoint& point,
                                            int normal_index, btScalar relaxation,
                                            const btContactSolverInfo& info) {
  auto* object_a = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* object_b = const_cast<btCollisionObject*>(manifold.getBody1());
  if (point.m_combinedSpinningFriction > 0) {
    addMultiBodySpinningFrictionConstraint(point.m_normalWorldOnB, &manifold, normal_index, point,
                                           point.m_combinedSpinningFriction, object_a, object_b,
                                           relaxation, info);
  }
  if (point.m_combinedRollingFriction > 0) {
    for (btVector3* axis : {&point.m_lateralFrictionDir1, &point.m_lateralFrictionDir2}) {
      applyAnisotropicFriction(object_a, *axis, btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
      applyAnisotropicFriction(object_b, *axis, btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
    }
    for (const btVector3* axis : {&point.m_lateralFrictionDir1, &point.m_lateralFrictionDir2}) {
      addMultiBodyTorsionalFrictionConstraint(*axis, &manifold, normal_index, point,
                                              point.m_combinedRollingFriction, object_a, object_b,
                                              relaxation, info);
    }
  }
}

void WheelContactSolver::add_friction_rows(btPersistentManifold& manifold, btManifoldPoint& point,
                                           int normal_index, btScalar relaxation,
                                           const btContactSolverInfo& info) {
  auto* object_a = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* object_b = const_cast<btCollisionObject*>(manifold.getBody1());
  btVector3* directions[] = {&point.m_lateralFrictionDir1, &point.m_lateralFrictionDir2};
  // Read before the rows are set up: the impulses along the last step's pair of directions.
  const btScalar previous[] = {point.m_appliedImpulseLateral1, point.m_appliedImpulseLateral2};
  const int rows = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) ? 2 : 1;
  for (int k = 0; k < rows; ++k) {
    applyAnisotropicFriction(object_a, *directions[k], btCollisionObject::CF_ANISOTROPIC_FRICTION);
    applyAnisotropicFriction(object_b, *directions[k], btCollisionObject::CF_ANISOTROPIC_FRICTION);
    btMultiBodySolverConstraint& row =
        addMultiBodyFrictionConstraint(*directions[k], previous[k], &manifold, normal_index, point,
                                       object_a, object_b, relaxation, info);
    if (warm_start_) warm_start_row(row, previous[k]);
  }
}

void WheelContactSolver::set_friction_directions(const btPersistentManifold& manifold,
                                                 btManifoldPoint& point) const {
  const btVector3& normal = point.m_normalWorldOnB;
  if (frame_ == ContactFrame::kWheel) {
    // The axle comes from the link, not from the point: the point moves over a sphere wheel as
    // it rolls, the axle does not.
    if (const std::optional<btVector3> axle = wheel_axle(manifold)) {
      const btVector3 rolling = axle->cross(normal);
      if (rolling.length2() > kMinAxleCrossNormal2) {
        point.m_lateralFrictionDir1 = rolling.normalized();
        point.m_lateralFrictionDir2 = normal.cross(point.m_lateralFrictionDir1).normalized();
        return;
      }
    }
  }
  btPlaneSpace1(normal, point.m_lateralFrictionDir1, point.m_lateralFrictionDir2);
  point.m_lateralFrictionDir1.normalize();
  point.m_lateralFrictionDir2.normalize();
}

void WheelContactSolver::add_joint_rows(const btContactSolverInfo& info) {
  for (int i = 0; i < m_tmpNumMultiBodyConstraints; ++i) {
    m_data.m_solverBodyPool = &m_tmpSolverBodyPool;
    m_data.m_fixedBodyId = m_fixedBodyId;
    m_tmpMultiBodyConstraints[i]->createConstraintRows(m_multiBodyNonContactConstraints, m_data,
                                                       info);
  }
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[i];
    const bool has_history = warm_start_ && row.m_orgConstraint;
    // A motor's last applied impulse is its row's whole impulse of the last step.
    warm_start_row(
        row, has_history ? row.m_orgConstraint->getAppliedImpulse(row.m_orgDofIndex) : btScalar(0));
  }
}

void WheelContactSolver::warm_start_row(btMultiBodySolverConstraint& row, btScalar impulse) {
  row.m_appliedImpulse = impulse;
  if (impulse == 0) return;
  if (row.m_multiBodyA) {
    btScalar* unit_response = &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
    row.m_multiBodyA->applyDeltaVeeMultiDof2(unit_response, impulse);
    applyDeltaVee(unit_response, impulse, row.m_deltaVelAindex, row.m_multiBodyA->getNumDofs() + 6);
  } else if (row.m_solverBodyIdA >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdA];
    if (body.m_originalBody) {
      body.internalApplyImpulse(
          row.m_contactNormal1 * body.internalGetInvMass() * body.m_originalBody->getLinearFactor(),
          row.m_angularComponentA, impulse);
    }
  }
  if (row.m_multiBodyB) {
    btScalar* unit_response = &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacBindex];
    row.m_multiBodyB->applyDeltaVeeMultiDof2(unit_response, impulse);
    applyDeltaVee(unit_response, impulse, row.m_deltaVelBindex, row.m_multiBodyB->getNumDofs() + 6);
  } else if (row.m_solverBodyIdB >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdB];
    if (body.m_originalBody) {
      body.internalApplyImpulse(-row.m_contactNormal2 * body.internalGetInvMass() *
                                    body.m_originalBody->getLinearFactor(),
                                -row.m_angularComponentB, -impulse);
    }
  }
}

ContactDispatcher::ContactDispatcher(btCollisionConfiguration* configuration,
                                     double breaking_threshold)
    : btCollisionDispatcher(configuration), breaking_threshold_(breaking_threshold) {}

btPersistentManifold* ContactDispatcher::getNewManifold(const btCollisionObject* body0,
                                                        const btCollisionObject* body1) {
  btPersistentManifold* manifold = btCollisionDispatcher::getNewManifold(body0, body1);
  if (manifold && manifold->getContactBreakingThreshold() < breaking_threshold_) {
    manifold->setContactBreakingThreshold(breaking_threshold_);
  }
  return manifold;
}

}  // namespace wmr
