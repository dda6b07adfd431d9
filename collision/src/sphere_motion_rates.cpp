#include "sphere_motion_rates.h"

#include <algorithm>
#include <cmath>

namespace lesplan::spheres {
namespace {

double length3(const float* v) {
  return std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
}

/// The bodies from `body` up to the root, `body` first.
std::vector<int> ancestors(const RobotView& robot, int body) {
  std::vector<int> out;
  for (int b = body; b >= 0; b = robot.bodyParent[b]) out.push_back(b);
  return out;
}

int commonAncestor(const RobotView& robot, int a, int b) {
  const std::vector<int> up = ancestors(robot, a);
  for (int c = b; c >= 0; c = robot.bodyParent[c]) {
    if (std::find(up.begin(), up.end(), c) != up.end()) return c;
  }
  return 0;
}

}  // namespace

SphereMotionRates::SphereMotionRates(const RobotView& robot, int dof,
                                     const std::vector<double>& travel)
    : dof_(dof), numLinks_(robot.numLinks), numPairs_(robot.numPairs) {
  const int n = numLinks_ + numPairs_;
  std::vector<double> rate(static_cast<std::size_t>(n * dof), 0.0);  // item-major
  for (int l = 0; l < robot.numLinks; ++l) {
    const float* bound = robot.bound + 4 * l;
    addChain(robot, robot.linkBody[l], 0, bound, bound[3], travel, rate.data() + l * dof);
  }
  for (int p = 0; p < robot.numPairs; ++p) {
    const int a = robot.pairs[2 * p], b = robot.pairs[2 * p + 1];
    const int c = commonAncestor(robot, robot.linkBody[a], robot.linkBody[b]);
    double* r = rate.data() + (numLinks_ + p) * dof;
    addChain(robot, robot.linkBody[a], c, robot.bound + 4 * a, robot.bound[4 * a + 3], travel, r);
    addChain(robot, robot.linkBody[b], c, robot.bound + 4 * b, robot.bound[4 * b + 3], travel, r);
  }
  rate_.resize(rate.size());
  for (int i = 0; i < n; ++i) {
    for (int v = 0; v < dof; ++v) {
      // An unbounded prismatic travel makes a rate infinite: keep it finite, so that a variable
      // that does not move (|delta| = 0) adds 0, and huge, so that nothing it moves is certified.
      rate_[static_cast<std::size_t>(v * n + i)] =
          std::min(rate[static_cast<std::size_t>(i * dof + v)], 1e30);
    }
  }
  sum_.assign(static_cast<std::size_t>(n), 0.0);
}

void SphereMotionRates::addChain(const RobotView& robot, int body, int stop, const float* centre,
                                 float radius, const std::vector<double>& travel, double* rate) {
  // Two bounds on where the ball's points are in body b's frame, over every value of the joints
  // between b and the ball's body; each bounds a point's distance from b's joint axis (z), and
  // the smaller counts:
  // - d, their largest distance from the frame's origin, which the axis passes through;
  // - a ball (x, rho) holding them: a point of it is at most hypot(x_x, x_y) + rho from the axis.
  //   Turning it about z sweeps it into the ball at (0, 0, x_z) of that radius; sliding it along
  //   z by up to the travel grows it by the travel.
  double d = length3(centre) + radius;
  double x[3] = {centre[0], centre[1], centre[2]};
  double rho = radius;
  int b = body;
  for (; b > 0 && b != stop; b = robot.bodyParent[b]) {
    const int v = robot.bodyVariable[b];
    const bool prismatic = robot.bodyPrismatic[b] != 0;
    const double fromAxis = std::hypot(x[0], x[1]) + rho;
    rate[v] += prismatic ? 1.0 : std::min(d, fromAxis);
    const double slide = prismatic ? travel[static_cast<std::size_t>(v)] : 0.0;
    if (prismatic) {
      rho += slide;
    } else {
      x[0] = x[1] = 0.0;
      rho = fromAxis;
    }
    const float* o = robot.bodyOrigin + 12 * b;  // into the parent's frame: o's rotation, offset
    double y[3];
    for (int i = 0; i < 3; ++i)
      y[i] = o[3 * i] * x[0] + o[3 * i + 1] * x[1] + o[3 * i + 2] * x[2] + o[9 + i];
    std::copy(y, y + 3, x);
    d = std::min(d + length3(o + 9) + slide, std::hypot(x[0], x[1], x[2]) + rho);
  }
  if (b == 0) reach_ = std::max(reach_, d + length3(robot.bodyOrigin + 9));
}

void SphereMotionRates::speeds(const double* absDelta, float* speed) {
  const std::size_t n = sum_.size();
  std::fill(sum_.begin(), sum_.end(), 0.0);
  for (int v = 0; v < dof_; ++v) {
    const double dv = absDelta[v];
    const double* rate = rate_.data() + static_cast<std::size_t>(v) * n;
    for (std::size_t i = 0; i < n; ++i) sum_[i] += dv * rate[i];
  }
  // Rounded up by 1e-6 of each: more than float rounding of the sum and of the products the
  // kernel forms with it.
  for (std::size_t i = 0; i < n; ++i) speed[i] = static_cast<float>(sum_[i] * (1.0 + 1e-6));
}

}  // namespace lesplan::spheres
