// polyview core: an enum's names come from one table next to the enum (yocto-gl's
// scene_material_names style), in the enum's order, found by argument lookup:
//   enum class Fruit { Apple, Pear };
//   inline constexpr const char* kFruitNames[] = {"apple", "pear"};
//   constexpr const auto& enum_names(Fruit) { return kFruitNames; }
// Readers parse them with JsonFields::choice<Fruit>() or enum_from_name(); writers print them
// with enum_name().
#pragma once

#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pv {

template <typename Enum>
const char* enum_name(Enum value) {
  return enum_names(value)[static_cast<std::size_t>(value)];
}

// The names in order, as strings (for messages and choice lists).
template <typename Enum>
std::vector<std::string> enum_name_list() {
  const auto& table = enum_names(Enum{});
  return std::vector<std::string>(std::begin(table), std::end(table));
}

// The value of `table` (in the enum's order; enum_names() or another spelling, such as PLY's
// sized type names) named `name`, or nullopt.
template <typename Enum, std::size_t N>
std::optional<Enum> enum_from_name(const char* const (&table)[N], std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (name == table[i]) return static_cast<Enum>(i);
  return std::nullopt;
}
template <typename Enum>
std::optional<Enum> enum_from_name(std::string_view name) {
  return enum_from_name<Enum>(enum_names(Enum{}), name);
}

}  // namespace pv
