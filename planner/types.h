#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "common/joints.h"
#include "planner/jet1.h"
#include "planner/hessian_tape.h"
#include "planner/jet2.h"
#include "planner/reverse_ad.h"

namespace spatula::planner {

/// The arm has six revolute joints (paper, Section II-A: n = m = 6).
using spatula::kNumJoints;

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
/// One value per joint (q in rad, qd in rad/s, qdd in rad/s^2, u in N m).
using spatula::JointVec;

/// Forward-mode automatic differentiation with N directional derivatives,
/// fixed size so that nothing is allocated on the heap.
template <int N>
using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// The scalar the planner differentiates its node functions with: derivatives
/// with respect to (q, qd, qdd) of one node, 18 directions.
using NodeAutoDiff = AutoDiff<3 * kNumJoints>;

/// First-order jet over one node's (q, qd, qdd): exact Jacobian rows.
using NodeFwd = Jet1<3 * kNumJoints>;
/// Taped scalar over one node's (q, qd, qdd): exact Jacobian rows and
/// forward-over-reverse exact Hessians of lambda-weighted node functions
/// (what Ipopt's eval_jac_g and eval_h need), from a tape of plain numbers.
using NodeRev = Taped<3 * kNumJoints>;
/// The same forward-over-reverse with the jets carried through every
/// operation (Rev over NodeFwd): the reference NodeRev is tested against.
using NodeRevJet = Rev<NodeFwd>;
/// Dense second-order jet over one node's (q, qd, qdd): the slow, simple
/// reference the tape is tested against.
using NodeJet = Jet2<3 * kNumJoints>;

/// Value of a scalar, for double, Jet2 or AutoDiff.
template <int N>
double ValueOf(const Jet2<N>& x) { return x.v; }
template <int N>
double ValueOf(const Jet1<N>& x) { return x.v; }
template <typename V>
double ValueOf(const Rev<V>& x) { return ValueOf(x.v); }
template <int N>
double ValueOf(const Taped<N>& x) { return x.v; }
inline double ValueOf(double x) { return x; }
template <typename D>
double ValueOf(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

}  // namespace spatula::planner
