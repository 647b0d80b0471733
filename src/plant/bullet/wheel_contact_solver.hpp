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
/// - FrictionSolve::kCoulomb: each point's two friction rows are solved as one
///   2x2 block with their full effective-mass matrix W (the rows' Delassus block), and the
///   block's unconstrained impulse is projected onto the friction disc in W's metric. At the
///   fixed point the velocity a sliding point keeps is then opposite its friction, as Coulomb
///   says. Bullet 3.24 solves each row with its own effective mass and scales the pair back onto
///   the disc, so that friction opposes (m_1 s_1, m_2 s_2) instead of the slip s: on a sphere
///   wheel the rolling row's effective mass is 0.226 kg and the axle row's 1.450 kg, and a
///   spinning robot's yaw rate came out 13-32 % low (docs/physics-bullet-contacts.md).
///
/// ContactFrame::kWorld without warm starting is Bullet's own conversion, and
/// FrictionSolve::kRows its own friction update, unchanged.
class WheelContactSolver final : public btMultiBodyConstraintSolver {
 public:
  WheelContactSolver(ContactFrame frame, FrictionSolve friction, bool warm_start);

 protected:
  void convertContacts(btPersistentManifold** manifolds, int manifold_count,
                       const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int body_count,
                                btPersistentManifold** manifolds, int manifold_count,
                                btTypedConstraint** constraints, int constraint_count,
                                const btContactSolverInfo& info, btIDebugDraw* debug) override;

 private:
  // The symmetric 2x2 effective-inverse-mass block of one point's two friction rows [1/kg].
  struct FrictionBlock {
    btScalar aa = 0, ab = 0, bb = 0;
  };
  // Whether this step's friction rows are solved as Coulomb blocks.
  bool coulomb_blocks(const btContactSolverInfo& info) const;
  FrictionBlock friction_block(const btMultiBodySolverConstraint& a,
                               const btMultiBodySolverConstraint& b) const;
  // One Gauss-Seidel update of a point's friction pair; the squared velocity change [m^2/s^2].
  btScalar solve_friction_pair(btMultiBodySolverConstraint& a, btMultiBodySolverConstraint& b,
                               const FrictionBlock& block);
  // J dv of `row`: the velocity the impulses so far add along it [m/s].
  btScalar row_velocity_change(const btMultiBodySolverConstraint& row);
  // Adds `delta` to `row`'s impulse and applies it, as Bullet's own row update does.
  void apply_row_delta(btMultiBodySolverConstraint& row, btScalar delta);

  // This step's rows, as ContactFrame and warm starting ask.
  void convert_all(btPersistentManifold** manifolds, int manifold_count,
                   const btContactSolverInfo& info);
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
  FrictionSolve friction_;
  bool warm_start_;
  std::vector<btPersistentManifold*> ordered_;  // this step's manifolds in link order
  std::vector<FrictionBlock> blocks_;           // per friction pair (rows 2k, 2k + 1) this step
  btMultiBodyConstraintArray parked_friction_;  // the friction rows while Bullet's loop runs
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
