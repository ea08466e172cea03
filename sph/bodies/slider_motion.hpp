#pragma once
// One translation s along a fixed direction d (the free-falling wedge on its guide rods):
//   m s'' = d·(F_fluid + m g).
#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

struct SliderSpec {
  MassProperties mass;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double s0 = 0.0;  // initial displacement from the reference pose, m
  double v0 = 0.0;  // initial velocity along d, m/s
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

class SliderMotion final : public RigidMotion {
 public:
  explicit SliderMotion(const SliderSpec& spec);
  void predict(double t, double dt, const Load& fluid) override;
  void correct(double t, double dt, const Load& fluid) override;
  Kinematics kinematics() const override;
  // position, velocity, accel, force_fluid (along d)
  std::vector<MotionChannel> channels() const override;
  std::vector<double> values() const override;
  std::vector<double> state() const override;
  void restore(const std::vector<double>& s) override;
  double position() const { return s_; }
  double velocity() const { return v_; }

 private:
  double accel(const Load& fluid) const;
  SliderSpec spec_;
  Eigen::Vector3d dir_;
  double s_, v_, stage_s_, stage_v_, accel_ = 0.0, fluid_ = 0.0;
};

}  // namespace wec::sph
