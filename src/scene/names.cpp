#include "scene/names.hpp"

namespace articula::scene {

std::array<std::string_view, animation::allInterpolations.size()> interpolationNames() {
  std::array<std::string_view, animation::allInterpolations.size()> names{};
  for (std::size_t i = 0; i < names.size(); ++i)
    names[i] = animation::name(animation::allInterpolations[i]);
  return names;
}

std::array<std::string_view, animation::allExtrapolations.size()> extrapolationNames() {
  std::array<std::string_view, animation::allExtrapolations.size()> names{};
  for (std::size_t i = 0; i < names.size(); ++i)
    names[i] = animation::name(animation::allExtrapolations[i]);
  return names;
}

}  // namespace articula::scene
