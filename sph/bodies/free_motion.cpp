#include "sph/bodies/free_motion.hpp"

namespace wec::sph {

namespace {
// exp map of a world-frame rotation vector, applied on the left of q
Eigen::Quaterniond rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return q;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle)) * q).normalized();
}
}  // namespace

FreeMotion::FreeMotion(const FreeSpec& spec)
    : spec_(spec),
      x_(spec.mass.cog),
      v_(spec.velocity0),
      w_(spec.omega0),
      sx_(spec.mass.cog),
      sv_(spec.velocity0),
      sw_(spec.omega0),
      q_(Eigen::Quaterniond::Identity()),
      sq_(Eigen::Quaterniond::Identity()) {
  if (spec.dim != 2 && spec.dim != 3) throw MotionError("free motion: dimension must be 2 or 3");
  if (!(spec.mass.mass > 0.0)) throw MotionError("free motion: mass must be positive");
  inertia_body_ = spec.mass.inertia;
  if (spec.dim == 2) {
    if (!(inertia_body_(1, 1) > 0.0))
      throw MotionError("free motion: inertia I_yy must be positive");
    v_.y() = sv_.y() = 0.0;
    w_ = sw_ = Eigen::Vector3d(0.0, spec.omega0.y(), 0.0);
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(inertia_body_);
    if (!(es.eigenvalues().minCoeff() > 0.0))
      throw MotionError("free motion: the inertia tensor must be positive definite");
    inertia_body_inv_ = inertia_body_.inverse();
  }
}

Eigen::Vector3d FreeMotion::linear_accel(const Load& fluid) const {
  Eigen::Vector3d a = fluid.force / spec_.mass.mass + spec_.gravity;
  if (spec_.dim == 2) a.y() = 0.0;
  return a;
}

Eigen::Vector3d FreeMotion::angular_accel(const Load& fluid, const Eigen::Vector3d& cog,
                                          const Eigen::Quaterniond& q,
                                          const Eigen::Vector3d& omega) const {
  const Eigen::Vector3d m = fluid.moment_about(cog);
  if (spec_.dim == 2) return Eigen::Vector3d(0.0, m.y() / inertia_body_(1, 1), 0.0);
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const Eigen::Vector3d wb = r.transpose() * omega, mb = r.transpose() * m;
  return r * (inertia_body_inv_ * (mb - wb.cross(inertia_body_ * wb)));
}

void FreeMotion::predict(double /*t*/, double dt, const Load& fluid) {
  const double tau = 0.5 * dt;
  sx_ = x_ + tau * v_;
  sv_ = v_ + tau * linear_accel(fluid);
  sq_ = rotate(q_, tau * w_);
  sw_ = w_ + tau * angular_accel(fluid, x_, q_, w_);
}

void FreeMotion::correct(double /*t*/, double dt, const Load& fluid) {
  force_ = fluid.force;
  moment_ = fluid.moment_about(sx_);
  const Eigen::Vector3d v1 = v_ + dt * linear_accel(fluid);
  const Eigen::Vector3d w1 = w_ + dt * angular_accel(fluid, sx_, sq_, sw_);
  x_ = sx_ = x_ + 0.5 * dt * (v_ + v1);
  q_ = sq_ = rotate(q_, 0.5 * dt * (w_ + w1));
  v_ = sv_ = v1;
  w_ = sw_ = w1;
}

Kinematics FreeMotion::kinematics() const {
  Kinematics k;
  k.cog0 = spec_.mass.cog;
  k.cog = sx_;
  k.rotation = sq_.toRotationMatrix();
  k.velocity = sv_;
  k.omega = sw_;
  return k;
}

Eigen::Vector3d FreeMotion::angular_momentum() const {
  const Eigen::Matrix3d r = q_.toRotationMatrix();
  return r * inertia_body_ * r.transpose() * w_;
}

double FreeMotion::kinetic_energy() const {
  const Eigen::Matrix3d r = q_.toRotationMatrix();
  return 0.5 * spec_.mass.mass * v_.squaredNorm() +
         0.5 * w_.dot(r * inertia_body_ * r.transpose() * w_);
}

std::vector<MotionChannel> FreeMotion::channels() const {
  if (spec_.dim == 2)
    return {{"x", "m"},      {"z", "m"},       {"angle", "rad"}, {"vx", "m/s"},      {"vz", "m/s"},
            {"wy", "rad/s"}, {"force_x", "N"}, {"force_z", "N"}, {"moment_y", "N.m"}};
  return {{"x", "m"},      {"y", "m"},       {"z", "m"},       {"vx", "m/s"},
          {"vy", "m/s"},   {"vz", "m/s"},    {"qw", "1"},      {"qx", "1"},
          {"qy", "1"},     {"qz", "1"},      {"wx", "rad/s"},  {"wy", "rad/s"},
          {"wz", "rad/s"}, {"force_x", "N"}, {"force_y", "N"}, {"force_z", "N"}};
}

std::vector<double> FreeMotion::values() const {
  if (spec_.dim == 2) {
    // planar rotation about y: q = (cos a/2, 0, sin a/2, 0)
    const double angle = 2.0 * std::atan2(q_.y(), q_.w());
    return {x_.x(), x_.z(), angle, v_.x(), v_.z(), w_.y(), force_.x(), force_.z(), moment_.y()};
  }
  return {x_.x(), x_.y(), x_.z(), v_.x(), v_.y(), v_.z(),     q_.w(),     q_.x(),
          q_.y(), q_.z(), w_.x(), w_.y(), w_.z(), force_.x(), force_.y(), force_.z()};
}

std::vector<double> FreeMotion::state() const {
  return {x_.x(),     x_.y(),     x_.z(),      v_.x(),      v_.y(),     v_.z(), q_.w(),
          q_.x(),     q_.y(),     q_.z(),      w_.x(),      w_.y(),     w_.z(), force_.x(),
          force_.y(), force_.z(), moment_.x(), moment_.y(), moment_.z()};
}

void FreeMotion::restore(const std::vector<double>& s) {
  check_state_size(s, 19, "free motion");
  x_ = sx_ = Eigen::Vector3d(s[0], s[1], s[2]);
  v_ = sv_ = Eigen::Vector3d(s[3], s[4], s[5]);
  q_ = sq_ = Eigen::Quaterniond(s[6], s[7], s[8], s[9]);
  w_ = sw_ = Eigen::Vector3d(s[10], s[11], s[12]);
  force_ = Eigen::Vector3d(s[13], s[14], s[15]);
  moment_ = Eigen::Vector3d(s[16], s[17], s[18]);
}

}  // namespace wec::sph
