#include "sph/core/body_coupling.hpp"

#include "sph/core/parallel.hpp"
#include "sph/core/world_coordinates.hpp"

namespace wec::sph {

BodyLoad whole_body_load(const BodyLoad& half, const Eigen::Vector3d& about, double y0) {
  const Eigen::Vector3d on_plane(about.x(), y0, about.z());
  const Eigen::Vector3d m_plane = half.moment + (about - on_plane).cross(half.force);
  BodyLoad whole;
  whole.force = Eigen::Vector3d(2.0 * half.force.x(), 0.0, 2.0 * half.force.z());
  const Eigen::Vector3d m_whole_plane(0.0, 2.0 * m_plane.y(), 0.0);
  whole.moment = m_whole_plane + (on_plane - about).cross(whole.force);
  return whole;
}

BodyCoupling::BodyCoupling(std::vector<Body> bodies, const Particles& p,
                           std::vector<double> particle_mass, std::optional<double> symmetry_y)
    : bodies_(std::move(bodies)),
      particle_mass_(std::move(particle_mass)),
      symmetry_y_(symmetry_y) {
  particle_mass_.resize(bodies_.size(), 0.0);  // a body without particles has no load
  const int dim = p.dim;
  loads_.assign(bodies_.size(), BodyLoad{});
  bool any_moves = false;
  for (auto& b : bodies_) {
    if (!b.motion) b.motion = std::make_unique<FixedMotion>();
    any_moves = any_moves || b.motion->moves();
    active_ = active_ || b.motion->needs_load() || b.motion->moves();
  }
  // the reference configuration of the particles of bodies that move (ids equal indices here)
  if (any_moves) reference_position_ = p.position;
  for (auto& b : bodies_) {
    const std::size_t index = static_cast<std::size_t>(&b - bodies_.data());
    BodyInfo info{b.name, dim, b.count, particle_mass_[index], Eigen::Vector3d::Zero()};
    for (std::size_t k = 0; k < b.count; ++k) {
      const std::size_t i = static_cast<std::size_t>(b.first_id) + k;
      info.centroid +=
          dim == 2 ? to_world<2>(&p.position[i * dim]) : to_world<3>(&p.position[i * dim]);
    }
    if (b.count > 0) info.centroid /= static_cast<double>(b.count);
    b.motion->start(info);
  }
  for (const auto& b : bodies_) rotation_.push_back(b.motion->pose().rotation);
}

void BodyCoupling::index(const Particles& p) {
  // in slot order: the order of the load sums
  load_particles_.clear();
  if (!active_) return;
  select_indices(
      p.size(),
      [&p](std::size_t k) {
        return p.body[k] >= 0 && p.kind[k] == static_cast<int>(ParticleKind::body);
      },
      load_particles_);
}

template <int Dim>
void BodyCoupling::advance(Stage stage, double t, double dt, const double* acceleration,
                           Particles& p) {
  if (bodies_.empty() || !active_) return;
  // fluid load on each body (serial: an ordered sum, independent of the thread count)
  for (auto& l : loads_) l = BodyLoad{};
  std::vector<Eigen::Vector3d> about(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    about[b] = bodies_[b].motion->reference_point() + bodies_[b].motion->pose().translation;
  for (const std::uint32_t i : load_particles_) {
    const int b = p.body[i];
    const Eigen::Vector3d f = particle_mass_[b] * to_world<Dim>(&acceleration[i * Dim]);
    loads_[b].force += f;
    loads_[b].moment += (to_world<Dim>(&p.position[i * Dim]) - about[b]).cross(f);
  }
  if (symmetry_y_)
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      loads_[b] = whole_body_load(loads_[b], about[b], *symmetry_y_);
  // advance each body and place its particles rigidly
  std::vector<RigidPose> poses(bodies_.size());
  std::vector<bool> moving(bodies_.size(), false);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    auto& motion = *bodies_[b].motion;
    if (!motion.moves() && !motion.needs_load()) continue;
    poses[b] = motion.advance(stage, t, dt, loads_[b]);
    moving[b] = motion.moves();
    if (moving[b]) rotation_[b] = poses[b].rotation;
  }
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const int b = p.body[i];
    if (b < 0 || !moving[b]) continue;
    const RigidPose& pose = poses[b];
    const Eigen::Vector3d ref = bodies_[b].motion->reference_point();
    const Eigen::Vector3d x0 = to_world<Dim>(&reference_position_[p.id[i] * Dim]);
    const Eigen::Vector3d centre = ref + pose.translation;
    const Eigen::Vector3d x = centre + pose.rotation * (x0 - ref);
    const Eigen::Vector3d v = pose.velocity + pose.angular_velocity.cross(x - centre);
    from_world<Dim>(x, &p.position[i * Dim]);
    from_world<Dim>(v, &p.velocity[i * Dim]);
  }
}

std::vector<std::pair<std::string, std::vector<double>>> BodyCoupling::states() const {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const auto& b : bodies_) out.emplace_back(b.name, b.motion->state());
  return out;
}

void BodyCoupling::restore(
    const std::function<std::vector<double>(const std::string& body)>& state_of) {
  for (auto& b : bodies_) b.motion->restore(state_of(b.name));
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    rotation_[b] = bodies_[b].motion->pose().rotation;
}

template void BodyCoupling::advance<2>(Stage, double, double, const double*, Particles&);
template void BodyCoupling::advance<3>(Stage, double, double, const double*, Particles&);

}  // namespace wec::sph
