#include "plant/bullet/wheel_contact_solver.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <array>
#include <cmath>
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

// One side (A or B) of a solver row: the multibody it acts on, with the row's slots in the
// solver's Jacobian and delta-velocity buffers, or else the solver body it acts on, with the
// row's linear and angular terms for that body.
struct RowSide {
  btMultiBody* multibody;
  int jacobian_index;
  int delta_velocity_index;
  int solver_body_id;
  const btVector3& contact_normal;
  const btVector3& relpos_cross_normal;
  const btVector3& angular_component;
};

// A row's side A and side B, in that order.
std::array<RowSide, 2> sides_of(const btMultiBodySolverConstraint& row) {
  return {{{row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, row.m_solverBodyIdA,
            row.m_contactNormal1, row.m_relpos1CrossNormal, row.m_angularComponentA},
           {row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex, row.m_solverBodyIdB,
            row.m_contactNormal2, row.m_relpos2CrossNormal, row.m_angularComponentB}}};
}

// The impulse in the disc |lambda| <= radius nearest to `target` in the metric of the SPD block
// K = [aa ab; ab bb]: the minimiser of (lambda - target)' K (lambda - target) / 2. On the rim,
// K (target - lambda) is parallel to lambda: the velocity the point keeps opposes its friction.
// Outside the disc lambda = (K + kappa I)^-1 K target for the kappa >= 0 that puts it on the rim,
// found by Newton's method on 1/radius - 1/|lambda(kappa)| (nearly linear in kappa), kept in a
// bracket by bisection.
std::array<btScalar, 2> nearest_in_disc(btScalar aa, btScalar ab, btScalar bb,
                                        std::array<btScalar, 2> target, btScalar radius) {
  const btScalar target_norm = std::hypot(target[0], target[1]);
  if (target_norm <= radius) return target;
  if (!(radius > 0)) return {0, 0};
  // K's eigenvalues k and unit eigenvectors q, and the target's coordinates c along them.
  const btScalar mean = 0.5 * (aa + bb);
  const btScalar spread = std::hypot(0.5 * (aa - bb), ab);
  const std::array<btScalar, 2> k = {mean + spread, mean - spread};
  std::array<btScalar, 2> q0 = {1, 0};
  if (spread > 0) {
    q0 = aa >= bb ? std::array<btScalar, 2>{k[0] - bb, ab} : std::array<btScalar, 2>{ab, k[0] - aa};
    const btScalar n = std::hypot(q0[0], q0[1]);
    q0 = {q0[0] / n, q0[1] / n};
  }
  const std::array<btScalar, 2> q1 = {-q0[1], q0[0]};
  if (!(k[1] > 0)) {
    // Not positive definite (a degenerate point): Bullet's own scaling onto the rim.
    return {target[0] * radius / target_norm, target[1] * radius / target_norm};
  }
  const std::array<btScalar, 2> c = {q0[0] * target[0] + q0[1] * target[1],
                                     q1[0] * target[0] + q1[1] * target[1]};
  const auto norm_at = [&](btScalar kappa) {
    return std::hypot(c[0] * k[0] / (k[0] + kappa), c[1] * k[1] / (k[1] + kappa));
  };
  constexpr int kMaxIterations = 60;
  constexpr btScalar kRelativeTolerance = 1e-12;
  btScalar low = 0;
  btScalar high = k[0] * target_norm / radius;  // |lambda(high)| <= radius
  btScalar kappa = 0;
  for (int i = 0; i < kMaxIterations; ++i) {
    const btScalar norm = norm_at(kappa);
    if (std::abs(norm - radius) <= kRelativeTolerance * radius) break;
    (norm > radius ? low : high) = kappa;
    const btScalar slope_of_norm2 = -2 * (c[0] * c[0] * k[0] * k[0] / std::pow(k[0] + kappa, 3) +
                                          c[1] * c[1] * k[1] * k[1] / std::pow(k[1] + kappa, 3));
    const btScalar value = 1 / radius - 1 / norm;
    const btScalar slope = 0.5 * slope_of_norm2 / (norm * norm * norm);
    btScalar next = slope < 0 ? kappa - value / slope : 0.5 * (low + high);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    kappa = next;
  }
  const btScalar along0 = c[0] * k[0] / (k[0] + kappa);
  const btScalar along1 = c[1] * k[1] / (k[1] + kappa);
  std::array<btScalar, 2> lambda = {along0 * q0[0] + along1 * q1[0],
                                    along0 * q0[1] + along1 * q1[1]};
  const btScalar scale = radius / std::hypot(lambda[0], lambda[1]);
  return {lambda[0] * scale, lambda[1] * scale};
}

}  // namespace

WheelContactSolver::WheelContactSolver(ContactFrame frame, FrictionSolve friction, bool warm_start)
    : frame_(frame), friction_(friction), warm_start_(warm_start) {}

void WheelContactSolver::convertContacts(btPersistentManifold** manifolds, int manifold_count,
                                         const btContactSolverInfo& info) {
  convert_all(manifolds, manifold_count, info);
  blocks_.clear();
  if (coulomb_blocks(info)) {
    // The blocks depend on the configuration only, not on the impulses: once a step.
    for (int k = 0; k + 1 < m_multiBodyFrictionContactConstraints.size(); k += 2) {
      blocks_.push_back(friction_block(m_multiBodyFrictionContactConstraints[k],
                                       m_multiBodyFrictionContactConstraints[k + 1]));
    }
  }
}

void WheelContactSolver::convert_all(btPersistentManifold** manifolds, int manifold_count,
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

bool WheelContactSolver::coulomb_blocks(const btContactSolverInfo& info) const {
  return friction_ == FrictionSolve::kCoulomb &&
         (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) &&
         !(info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION);
}

btScalar WheelContactSolver::solveSingleIteration(
    int iteration, btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
    int manifold_count, btTypedConstraint** constraints, int constraint_count,
    const btContactSolverInfo& info, btIDebugDraw* debug) {
  if (!coulomb_blocks(info)) {
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, body_count,
                                                             manifolds, manifold_count, constraints,
                                                             constraint_count, info, debug);
  }
  // Bullet's iteration for every other row, in its order, without the friction rows; then the
  // friction pairs, last, as Bullet solves them.
  parked_friction_.copyFromArray(m_multiBodyFrictionContactConstraints);
  m_multiBodyFrictionContactConstraints.resize(0);
  btScalar residual = btMultiBodyConstraintSolver::solveSingleIteration(
      iteration, bodies, body_count, manifolds, manifold_count, constraints, constraint_count, info,
      debug);
  m_multiBodyFrictionContactConstraints.copyFromArray(parked_friction_);
  if (iteration >= info.m_numIterations) return residual;
  btMultiBodyConstraintArray& rows = m_multiBodyFrictionContactConstraints;
  for (int k = 0; k + 1 < rows.size(); k += 2) {
    residual = std::max(residual, solve_friction_pair(rows[k], rows[k + 1],
                                                      blocks_[static_cast<std::size_t>(k / 2)]));
  }
  return residual;
}

WheelContactSolver::FrictionBlock WheelContactSolver::friction_block(
    const btMultiBodySolverConstraint& a, const btMultiBodySolverConstraint& b) const {
  // a's Jacobian times b's velocity response to a unit impulse, on both sides.
  btScalar coupling = 0;
  const std::array<RowSide, 2> a_sides = sides_of(a);
  const std::array<RowSide, 2> b_sides = sides_of(b);
  for (std::size_t s = 0; s < 2; ++s) {
    const RowSide& from = a_sides[s];
    const RowSide& to = b_sides[s];
    if (from.multibody) {
      for (int i = 0; i < from.multibody->getNumDofs() + 6; ++i) {
        coupling += m_data.m_jacobians[from.jacobian_index + i] *
                    m_data.m_deltaVelocitiesUnitImpulse[to.jacobian_index + i];
      }
    } else if (from.solver_body_id >= 0) {
      const btSolverBody& body = m_tmpSolverBodyPool[from.solver_body_id];
      coupling += from.contact_normal.dot(body.m_invMass * to.contact_normal) +
                  from.relpos_cross_normal.dot(to.angular_component);
    }
  }
  // The diagonal as Bullet's own row update has it: with the row's softness and relaxation (0
  // where Bullet found no effective mass; solve_friction_pair skips such a pair).
  const auto diagonal = [](btScalar inverse) { return inverse > 0 ? 1 / inverse : btScalar(0); };
  return {diagonal(a.m_jacDiagABInv), coupling, diagonal(b.m_jacDiagABInv)};
}

btScalar WheelContactSolver::solve_friction_pair(btMultiBodySolverConstraint& a,
                                                 btMultiBodySolverConstraint& b,
                                                 const FrictionBlock& block) {
  // A row Bullet found no effective mass for (its inverse left at 0) takes no friction update,
  // as it takes none from Bullet's own rows.
  if (!(a.m_jacDiagABInv > 0) || !(b.m_jacDiagABInv > 0)) return 0;
  const btScalar normal = m_multiBodyNormalContactConstraints[a.m_frictionIndex].m_appliedImpulse;
  const btScalar radius = normal > 0 ? a.m_friction * normal : 0;  // [N s]
  // The velocity each row still has to remove [m/s], as Bullet's row update reads it.
  const btScalar want_a =
      (a.m_rhs - a.m_appliedImpulse * a.m_cfm) / a.m_jacDiagABInv - row_velocity_change(a);
  const btScalar want_b =
      (b.m_rhs - b.m_appliedImpulse * b.m_cfm) / b.m_jacDiagABInv - row_velocity_change(b);
  // The pair's impulse that removes both, K^-1 (want) more than the current one.
  const btScalar det = block.aa * block.bb - block.ab * block.ab;
  std::array<btScalar, 2> target = {a.m_appliedImpulse, b.m_appliedImpulse};
  if (det > 0) {
    target[0] += (block.bb * want_a - block.ab * want_b) / det;
    target[1] += (block.aa * want_b - block.ab * want_a) / det;
  } else {
    target[0] += want_a * a.m_jacDiagABInv;
    target[1] += want_b * b.m_jacDiagABInv;
  }
  const std::array<btScalar, 2> lambda =
      nearest_in_disc(block.aa, block.ab, block.bb, target, radius);
  const btScalar delta_a = lambda[0] - a.m_appliedImpulse;
  const btScalar delta_b = lambda[1] - b.m_appliedImpulse;
  apply_row_delta(a, delta_a);
  apply_row_delta(b, delta_b);
  const btScalar change_a = delta_a / a.m_jacDiagABInv;
  const btScalar change_b = delta_b / b.m_jacDiagABInv;
  return std::max(change_a * change_a, change_b * change_b);
}

btScalar WheelContactSolver::row_velocity_change(const btMultiBodySolverConstraint& row) {
  btScalar velocity = 0;
  for (const RowSide& side : sides_of(row)) {
    if (side.multibody) {
      for (int i = 0; i < side.multibody->getNumDofs() + 6; ++i) {
        velocity += m_data.m_jacobians[side.jacobian_index + i] *
                    m_data.m_deltaVelocities[side.delta_velocity_index + i];
      }
    } else if (side.solver_body_id >= 0) {
      btSolverBody& body = m_tmpSolverBodyPool[side.solver_body_id];
      velocity += side.contact_normal.dot(body.internalGetDeltaLinearVelocity()) +
                  side.relpos_cross_normal.dot(body.internalGetDeltaAngularVelocity());
    }
  }
  return velocity;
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
  row.m_appliedImpulse = 0;
  apply_row_delta(row, impulse);
}

void WheelContactSolver::apply_row_delta(btMultiBodySolverConstraint& row, btScalar delta) {
  row.m_appliedImpulse += delta;
  if (delta == 0) return;
  for (const RowSide& side : sides_of(row)) {
    if (side.multibody) {
      btScalar* unit_response = &m_data.m_deltaVelocitiesUnitImpulse[side.jacobian_index];
      side.multibody->applyDeltaVeeMultiDof2(unit_response, delta);
      applyDeltaVee(unit_response, delta, side.delta_velocity_index,
                    side.multibody->getNumDofs() + 6);
    } else if (side.solver_body_id >= 0) {
      btSolverBody& body = m_tmpSolverBodyPool[side.solver_body_id];
      body.internalApplyImpulse(side.contact_normal * body.internalGetInvMass(),
                                side.angular_component, delta);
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
