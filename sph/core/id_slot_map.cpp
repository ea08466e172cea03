#include "sph/core/id_slot_map.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wec::sph {

void IdSlotMap::rebuild(const std::int64_t* id, std::size_t n) {
  local_size_ = 0;
  std::int64_t largest = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (id[i] < 0)
      throw std::invalid_argument("IdSlotMap: slot " + std::to_string(i) + " has the negative id " +
                                  std::to_string(id[i]));
    largest = std::max(largest, id[i]);
  }
  slot_.assign(static_cast<std::size_t>(largest + 1), npos);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t& s = slot_[static_cast<std::size_t>(id[i])];
    if (s != npos)
      throw std::invalid_argument("IdSlotMap: id " + std::to_string(id[i]) + " is in slots " +
                                  std::to_string(s) + " and " + std::to_string(i));
    s = i;
  }
  local_size_ = n;
  in_id_order_.clear();
  if (n == slot_.size()) return;  // dense: slot_ is already the slots in id order
  in_id_order_.reserve(n);
  for (std::size_t s : slot_)
    if (s != npos) in_id_order_.push_back(s);
}

}  // namespace wec::sph
