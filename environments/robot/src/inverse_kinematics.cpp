#include "lesplan/robot/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

namespace lesplan {
namespace {

/// Applies joint `s` at value v to the frame t (as RobotModel::forwardKinematics does).
template <class Step>
void applyJoint(const Step& s, double v, Eigen::Isometry3d& t) {
  if (s.type == JointType::kRevolute) {
    if (s.principal >= 0) {
      // About a unit coordinate axis k (the usual URDF joint): only the two other columns of
      // the rotation change.
      const double a = s.axis[s.principal] * v;
      const double c = std::cos(a), sn = std::sin(a);
      const int i = (s.principal + 1) % 3, j = (s.principal + 2) % 3;
      const Eigen::Vector3d ci = t.linear().col(i), cj = t.linear().col(j);
      t.linear().col(i) = c * ci + sn * cj;
      t.linear().col(j) = c * cj - sn * ci;
      return;
    }
    t.linear() *= Eigen::AngleAxisd(v, s.axis).toRotationMatrix();
  } else {
    t.translation() += t.linear() * (s.axis * v);
  }
}

void requirePositive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) {
    throw Error(std::string("inverse kinematics: ") + name + " must be finite and > 0");
  }
}

}  // namespace

KinematicChain::KinematicChain(const RobotModel& model, const std::string& link,
                               const Eigen::Isometry3d& tipOffset)
    : linkName_(link), tipOffset_(tipOffset), lower_(model.lower()), upper_(model.upper()) {
  const auto& links = model.links();
  std::vector<int> path;
  for (int i = model.linkIndex(link); i >= 0; i = links[static_cast<std::size_t>(i)].parent) {
    path.push_back(i);
  }
  std::reverse(path.begin(), path.end());
  for (const int i : path) {
    const RobotLink& l = links[static_cast<std::size_t>(i)];
    Step s{l.jointOrigin,
           l.axis,
           l.parent < 0 ? JointType::kFixed : l.jointType,
           l.parent < 0 ? -1 : l.variable,
           l.parent < 0 ? 0.0 : l.heldPosition,
           -1};
    for (int k = 0; k < 3; ++k) {
      if (std::abs(s.axis[k]) == 1.0) s.principal = k;
    }
    steps_.push_back(s);
  }
  // Reach from each step's joint origin to the tip, accumulated from the tip backwards.
  double reach = tipOffset.translation().norm();
  double sumSquares = 0.0;
  for (auto s = steps_.rbegin(); s != steps_.rend(); ++s) {
    if (s->variable >= 0) {
      ++chainJoints_;
      if (s->type == JointType::kRevolute) {
        ++revoluteJoints_;
        sumSquares += reach * reach;
      } else {
        sumSquares += 1.0;
        reach += std::max(std::abs(lower_[s->variable]), std::abs(upper_[s->variable]));
      }
    } else if (s->type == JointType::kPrismatic) {
      reach += std::abs(s->held);
    }
    reach += s->origin.translation().norm();
  }
  positionLipschitz_ = std::sqrt(sumSquares);
}

Eigen::Isometry3d KinematicChain::pose(ConstStateRef q) const {
  Eigen::Isometry3d t = steps_.front().origin;
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    const Step& s = steps_[k];
    t = t * s.origin;
    if (s.variable >= 0 || s.held != 0.0)
      applyJoint(s, s.variable >= 0 ? q[s.variable] : s.held, t);
  }
  return t * tipOffset_;
}

Eigen::Isometry3d KinematicChain::jacobian(ConstStateRef q, Jacobian& jacobian) const {
  jacobian.setZero();
  Eigen::Isometry3d t = steps_.front().origin;
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    const Step& s = steps_[k];
    t = t * s.origin;
    if (s.variable >= 0) {
      // The axis in the root frame is the same before and after the joint's own motion; the
      // column holds (origin, axis) until the tip position is known.
      const Eigen::Vector3d z = t.linear() * s.axis;
      jacobian.col(s.variable) << t.translation(), z;
      applyJoint(s, q[s.variable], t);
    } else if (s.held != 0.0) {
      applyJoint(s, s.held, t);
    }
  }
  const Eigen::Isometry3d tip = t * tipOffset_;
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    const Step& s = steps_[k];
    if (s.variable < 0) continue;
    auto col = jacobian.col(s.variable);
    const Eigen::Vector3d z = col.tail<3>();
    if (s.type == JointType::kRevolute) {
      col.head<3>() = z.cross(tip.translation() - col.head<3>());
    } else {
      col.head<3>() = z;
      col.tail<3>().setZero();
    }
  }
  return tip;
}

void IkSettings::validate() const {
  requirePositive(positionTolerance, "position_tolerance");
  requirePositive(angleTolerance, "angle_tolerance");
  requirePositive(damping, "damping");
  requirePositive(maxStep, "max_step");
  if (maxIterations < 1) throw Error("inverse kinematics: max_iterations must be >= 1");
  if (maxAttempts < 1) throw Error("inverse kinematics: max_attempts must be >= 1");
}

InverseKinematics::InverseKinematics(KinematicChain chain, IkSettings settings)
    : chain_(std::move(chain)),
      settings_(settings),
      target_(Eigen::Isometry3d::Identity()),
      jacobian_(6, chain_.dof()),
      free_(6, chain_.dof()),
      candidateJacobian_(6, chain_.dof()),
      q_(chain_.dof()),
      candidate_(chain_.dof()),
      step_(chain_.dof()) {
  settings_.validate();
  weights_.setOnes();
}

double InverseKinematics::error(const Eigen::Isometry3d& pose) {
  candidateError_.head<3>() = target_.translation() - pose.translation();
  const Eigen::AngleAxisd aa(target_.linear() * pose.linear().transpose());
  candidateError_.tail<3>() = aa.angle() * aa.axis();
  lastPosition_ = weights_[0] > 0 ? candidateError_.head<3>().norm() : 0.0;
  lastAngle_ = weights_[3] > 0 ? std::abs(aa.angle()) : 0.0;
  candidateError_.array() *= weights_.array();
  return candidateError_.squaredNorm();
}

void InverseKinematics::computeStep(double lambda) {
  // Joints at a limit that the step would push beyond it are held (their columns removed) and
  // the step solved again: the clamping loop of Baerlocher & Boulic, 2004.
  free_ = jacobian_;
  for (int pass = 0; pass < 4; ++pass) {
    // Coefficient-based products: no GEMM blocking buffers, so no allocation.
    Eigen::Matrix<double, 6, 6> a = free_.lazyProduct(free_.transpose());
    a.diagonal().array() += lambda;
    const Eigen::Matrix<double, 6, 1> y = a.llt().solve(e_);
    step_.noalias() = free_.transpose().lazyProduct(y);
    bool held = false;
    for (int j = 0; j < step_.size(); ++j) {
      const bool atLower = q_[j] <= chain_.lower()[j] && step_[j] < 0;
      const bool atUpper = q_[j] >= chain_.upper()[j] && step_[j] > 0;
      if ((atLower || atUpper) && !free_.col(j).isZero()) {
        free_.col(j).setZero();
        held = true;
      }
    }
    if (!held) return;
  }
  for (int j = 0; j < step_.size(); ++j) {
    if (free_.col(j).isZero()) step_[j] = 0.0;
  }
}

bool InverseKinematics::attempt(IkResult& result, StateRef best, double& bestError) {
  const auto converged = [&] {
    return lastPosition_ <= settings_.positionTolerance && lastAngle_ <= settings_.angleTolerance;
  };
  double err = error(chain_.jacobian(q_, jacobian_));
  e_ = candidateError_;
  double position = lastPosition_, angle = lastAngle_;
  double lambda = settings_.damping;
  bool ok = converged();
  for (int it = 0; !ok && it < settings_.maxIterations; ++it) {
    ++result.iterations;
    for (int r = 0; r < 6; ++r) {
      if (weights_[r] != 1.0) jacobian_.row(r) *= weights_[r];
    }
    computeStep(lambda);
    const double norm = step_.norm();
    if (norm > settings_.maxStep) step_ *= settings_.maxStep / norm;
    candidate_ = (q_ + step_).cwiseMax(chain_.lower()).cwiseMin(chain_.upper());
    // The Jacobian at the candidate comes with its pose; kept only when the step is accepted.
    const double candidateErr = error(chain_.jacobian(candidate_, candidateJacobian_));
    if (candidateErr < err) {
      q_.swap(candidate_);
      jacobian_.swap(candidateJacobian_);
      err = candidateErr;
      e_ = candidateError_;
      position = lastPosition_;
      angle = lastAngle_;
      lambda = std::max(lambda * 0.3, 1e-9);
      ok = converged();
    } else {
      lastPosition_ = position;
      lastAngle_ = angle;
      lambda *= 10.0;
      if (lambda > 1e6) break;
    }
  }
  if (ok || err < bestError) {
    bestError = err;
    best = q_;
    result.positionError = position;
    result.angleError = angle;
  }
  return ok;
}

IkResult InverseKinematics::solve(const Eigen::Isometry3d& target, ConstStateRef seed, Rng& rng,
                                  StateRef out, IkMode mode) {
  if (seed.size() != chain_.dof() || out.size() != chain_.dof()) {
    throw Error("inverse kinematics: seed and solution must have " + std::to_string(chain_.dof()) +
                " values");
  }
  target_ = target;
  weights_.head<3>().setConstant(mode == IkMode::kOrientation ? 0.0 : 1.0);
  weights_.tail<3>().setConstant(mode == IkMode::kPosition ? 0.0 : 1.0);
  IkResult result;
  double bestError = kInfinity;
  q_ = seed.cwiseMax(chain_.lower()).cwiseMin(chain_.upper());
  out = q_;
  for (result.attempts = 1;; ++result.attempts) {
    if (attempt(result, out, bestError)) {
      result.success = true;
      return result;
    }
    if (result.attempts == settings_.maxAttempts) return result;
    for (int j = 0; j < q_.size(); ++j) q_[j] = rng.uniform(chain_.lower()[j], chain_.upper()[j]);
  }
}

}  // namespace lesplan
