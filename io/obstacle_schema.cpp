#include "io/obstacle_schema.hpp"

#include <utility>
#include <variant>

namespace girdle::schema {

namespace {

template <std::size_t... I>
std::vector<std::string_view> kindsOf(std::index_sequence<I...>) {
  std::vector<std::string_view> out;
  (..., [&] {
    const auto& kinds = PathElementSchema<std::variant_alternative_t<I, PathElement>>::kinds;
    out.insert(out.end(), kinds.begin(), kinds.end());
  }());
  return out;
}

template <std::size_t... I>
std::optional<PathElement> elementOf(std::string_view kind, std::index_sequence<I...>) {
  std::optional<PathElement> out;
  (..., [&] {
    for (std::string_view k : PathElementSchema<std::variant_alternative_t<I, PathElement>>::kinds)
      if (k == kind && !out) out.emplace(std::in_place_index<I>);
  }());
  return out;
}

constexpr auto kAlternatives = std::make_index_sequence<std::variant_size_v<PathElement>>{};

}  // namespace

std::vector<std::string_view> pathElementKinds() { return kindsOf(kAlternatives); }

std::optional<PathElement> pathElementOfKind(std::string_view kind) { return elementOf(kind, kAlternatives); }

}  // namespace girdle::schema
