#pragma once

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

#include "plant/physics_params.hpp"

namespace wmr {

/// Bullet 3.24's multibody solver with two changes to how contacts become constraint rows.
///
/// In 3.24, convertMultiBodyContact overwrites each point's friction directions with
/// btPlaneSpace1 of the normal (the world x and y axes on flat ground) before any user setting
/// is read, so no contact callback can change them. A sliding wheel then behaves differently at
/// every heading: the rolling and axle directions have very different effective masses, and the
/// implicit friction cone clips the two rows together. This solver converts the contacts itself:
///
/// - ContactFrame::kWheel: a point on a link that turns about a revolute joint (a wheel) gets
///   its two friction rows along the wheel's rolling direction and along its axle projected on
///   the contact plane, from the link's axle (btPlaneSpace1 when the axle is along the normal).
///   Manifolds are converted in the order of their multibody link index, not the broadphase's,
///   which depends on where the robot stands.
/// - warm_start: normal, friction and joint-motor rows start from the impulses of the last step
///   (factor 1). Bullet's SOLVER_USE_WARMSTARTING does not reach multibody rows, and its
///   articulated warm start leaves friction rows cold. Because the solver updates velocities
///   during its iterations (DIRECTLY_UPDATE_VELOCITY_DURING_SOLVER_ITERATIONS), a starting
///   impulse goes both into the solver's delta-velocity buffer and onto the body.
///
/// ContactFrame::kWorld without warm starting is Bullet's own conversion, unchanged.
class WheelContactSolver final : public btMultiBodyConstraintSolver {
 public:
  WheelContactSolver(ContactFrame frame, bool warm_start);

 protected:
  void convertContacts(btPersistentManifold** manifolds, int manifold_count,
                       const btContactSolverInfo& info) override;

 private:
  void convert_multibody_manifold(btPersistentManifold& manifold, const btContactSolverInfo& info);
  void add_normal_row(btPersistentManifold& manifold, btManifoldPoint& point,
                      const btContactSolverInfo& info, btScalar& relaxation);
  void add_torsional_rows(btPersistentManifold& manifold, btManifoldPoint& point, int normal_index,
                          btScalar relaxation, const btContactSolverInfo& info);
  void add_friction_rows(btPersistentManifold& manifold, btManifoldPoint& point, int normal_index,
                         btScalar relaxation, const btContactSolverInfo& info);
  void set_friction_directions(const btPersistentManifold& manifold, btManifoldPoint& point) const;
  void add_joint_rows(const btContactSolverInfo& info);
  // Gives `row` the starting impulse `impulse` and applies it, as the solver's iterations do.
  void warm_start_row(btMultiBodySolverConstraint& row, btScalar impulse);

  ContactFrame frame_;
  bool warm_start_;
  std::vector<btPersistentManifold*> ordered_;  // this step's manifolds in link order
};

/// Bullet's collision dispatcher, except that every new contact manifold keeps its points
/// while they move less than `breaking_threshold` [m] between steps.
///
/// A manifold replaces a cached point by a new one within its breaking threshold, which Bullet
/// sets at creation from the shape (0.02 x sqrt(3) x radius for a sphere: 1.4 mm for a 4 cm
/// caster wheel). A rolling sphere's contact moves over it by v dt a step; past the threshold it
/// leaves its old point behind, points pile up, cost grows and warm starting loses its history.
/// The threshold is given per manifold at its creation, not through Bullet's process-wide
/// gContactBreakingThreshold, so that worlds in other threads are not affected.
class ContactDispatcher final : public btCollisionDispatcher {
 public:
  ContactDispatcher(btCollisionConfiguration* configuration, double breaking_threshold);

  btPersistentManifold* getNewManifold(const btCollisionObject* body0,
                                       const btCollisionObject* body1) override;

 private:
  double breaking_threshold_;  // [m], the least threshold of a new manifold
};

}  // namespace wmr
