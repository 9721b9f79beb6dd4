// polyview core: an enum's names come from one table next to the enum (yocto-gl's
// scene_material_names style), in the enum's order, found by argument lookup:
//   enum class Fruit { Apple, Pear };
//   inline constexpr const char* kFruitNames[] = {"apple", "pear"};
//   constexpr const auto& enum_names(Fruit) { return kFruitNames; }
// Readers parse them with JsonFields::choice<Fruit>(); writers print them with enum_name().
#pragma once

#include <cstddef>
#include <iterator>
#include <string>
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

}  // namespace pv
