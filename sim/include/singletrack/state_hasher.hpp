// FNV-1a over the bits of a state value, field by field (never over a struct's raw bytes: its
// padding is indeterminate). A state struct lists its fields once, in `fields()` returning a
// std::tie of them; hash_fields walks that list, and into any field that is a state struct
// itself. Simulation::state_hash and the replays' per-second checks are built on it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "singletrack/heightmap.hpp"

namespace singletrack {

class StateHasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

template <class T>
concept HasStateFields = requires(const T& t) {
  t.fields();
};

namespace state_detail {
template <class T>
struct is_std_array : std::false_type {};
template <class E, std::size_t N>
struct is_std_array<std::array<E, N>> : std::true_type {};
// The bytes a state struct's listed fields take. A struct whose fields() forgets a member of 8
// bytes or more, or two smaller ones, fails the static_assert in hash_fields (which also asks
// that flags sit together, so that padding stays under one alignment unit).
template <class Tuple, std::size_t... I>
constexpr std::size_t listed_size(std::index_sequence<I...>) {
  return (sizeof(std::remove_cvref_t<std::tuple_element_t<I, Tuple>>) + ... + 0);
}
template <class T>
constexpr std::size_t listed_size() {
  using Tuple = decltype(std::declval<const T&>().fields());
  return listed_size<Tuple>(std::make_index_sequence<std::tuple_size_v<Tuple>>{});
}
}  // namespace state_detail

template <class T>
void hash_fields(StateHasher& h, const T& value) {
  if constexpr (HasStateFields<T>) {
    static_assert(sizeof(T) - state_detail::listed_size<T>() < alignof(T),
                  "fields() must list every member of a state struct (flags kept together)");
    std::apply([&h](const auto&... field) { (hash_fields(h, field), ...); }, value.fields());
  } else if constexpr (std::is_same_v<T, Vec3d>) {
    h.bytes(&value.x, sizeof(double));
    h.bytes(&value.y, sizeof(double));
    h.bytes(&value.z, sizeof(double));
  } else if constexpr (state_detail::is_std_array<T>::value) {
    for (const auto& e : value) hash_fields(h, e);
  } else {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    h.bytes(&value, sizeof value);
  }
}

}  // namespace singletrack
