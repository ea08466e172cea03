#pragma once
// Where each particle is now. A particle's id is its identity (creation order, Particles::id);
// its slot is its index in the field arrays, which every cell sort changes. Data kept per id (a
// restore's levels and h, the mDBC ghost offsets, a body's reference positions) is read at
// p.id[slot]; this map goes the other way, from an id to the slot it is in now, rebuilt with
// each sort: for sums that must not depend on the sort's order (the probes loop over the slots
// in id order) and for whatever must find a given particle (a decomposition's send lists).
//
// The particles a simulation owns are its local range, slots [0, local_size()); the mirror
// images of a symmetry plane (sph/core/mirror_halo.hpp) are its halo, held apart with the slot
// of the source each copies. A later domain decomposition keeps that layout: the ids of one
// rank are a subset of the scene's (`contains`), its halo the copies received from neighbours.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wec::sph {

class IdSlotMap {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // From the ids in slot order; throws std::invalid_argument for a negative or repeated id.
  void rebuild(const std::int64_t* id, std::size_t n);

  std::size_t local_size() const { return local_size_; }
  std::size_t id_bound() const { return slot_.size(); }  // one more than the largest id
  bool contains(std::int64_t id) const {
    return id >= 0 && static_cast<std::size_t>(id) < slot_.size() &&
           slot_[static_cast<std::size_t>(id)] != npos;
  }
  // The slot of `id`; npos when no local particle has it.
  std::size_t slot(std::int64_t id) const {
    return contains(id) ? slot_[static_cast<std::size_t>(id)] : npos;
  }
  // The local slots in increasing id: a loop over them visits the particles in the same order
  // whatever the sort did (sums that must not change in their last bits with the sort).
  // (With every id 0..n-1 held, the usual case, that is the by-id table itself.)
  const std::vector<std::size_t>& slots_in_id_order() const {
    return local_size_ == slot_.size() ? slot_ : in_id_order_;
  }

 private:
  std::vector<std::size_t> slot_;         // by id, npos for an id not held here
  std::size_t local_size_ = 0;            // the slots mapped
  std::vector<std::size_t> in_id_order_;  // a subset's local slots by id (empty when dense)
};

}  // namespace wec::sph
